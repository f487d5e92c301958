// The cross-validation run (validation/crossval.h, `mtmr crossval`), and the
// replay of every setting it ever found in disagreement
// (tests/data/crossval/*.yaml, docs/validation.md).
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "apps/commands.h"
#include "mtmr/check.h"
#include "mtmr/realize.h"
#include "mtmr/scenario.h"
#include "test_util.h"
#include "validation/crossval.h"

namespace mtmr {
namespace {

std::string TempDir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/mtmr_crossval_" + name;
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(Crossval, SmallRunAgreesAndIsDeterministic) {
  validation::CrossvalOptions options;
  options.cases = 300;
  options.seed = 11;
  options.out_dir = TempDir("small");
  const validation::CrossvalReport a = validation::RunCrossval(options, nullptr);
  EXPECT_EQ(a.cases, 300);
  EXPECT_EQ(a.disagreements, 0) << a.Markdown();
  EXPECT_EQ(a.numeric.runs, 300);
  EXPECT_TRUE(std::filesystem::exists(options.out_dir + "/agreement.csv"));
  EXPECT_TRUE(std::filesystem::exists(options.out_dir + "/agreement.md"));
  options.out_dir.clear();
  const validation::CrossvalReport b = validation::RunCrossval(options, nullptr);
  EXPECT_EQ(a.combinations, b.combinations);
  int64_t total = 0;
  for (const auto& [combination, count] : a.combinations) total += count;
  EXPECT_EQ(total, 300);
  // Both verdicts occur (the generator is not degenerate).
  EXPECT_GT(a.combinations.count("compatible/compatible/realized"), 0u);
  EXPECT_GT(a.combinations.count("incompatible/incompatible/proven_infeasible") +
                a.combinations.count("incompatible/incompatible/not_found"),
            0u);
}

TEST(Crossval, NumericSubsampleRunsEveryKthSetting) {
  validation::CrossvalOptions options;
  options.cases = 40;
  options.numeric_every = 10;
  const validation::CrossvalReport r = validation::RunCrossval(options, nullptr);
  EXPECT_EQ(r.numeric.runs, 4);
  EXPECT_NE(r.Markdown().find("every 10th setting"), std::string::npos);
}

TEST(Crossval, CommandWritesTheTables) {
  CLI::App app;
  int status = -1;
  AddRegisteredCommands(app, &status);
  const std::string dir = TempDir("command");
  app.parse("crossval --cases 30 --robots 2:4 --out " + dir, false);
  EXPECT_EQ(status, 0);
  std::ifstream csv(dir + "/agreement.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "exact,graph,numeric,count");
}

TEST(Crossval, CommandRejectsABadRobotRange) {
  CLI::App app;
  int status = -1;
  AddRegisteredCommands(app, &status);
  app.parse(std::string("crossval --robots 5:2"), false);
  EXPECT_EQ(status, 2);
}

TEST(Crossval, CommandRejectsADomainOfOtherTypes) {
  const std::string dir = TempDir("domain");
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/other.yaml";
  std::ofstream(path) << "name: other\ntypes:\n  - {name: G, coefficients: [1]}\n";
  Error error;
  EXPECT_FALSE(validation::LoadGraphDomain(path, &error));
  EXPECT_EQ(error.location.file, path);
  EXPECT_EQ(error.message, "the domain's types must be the uav domain's");
  EXPECT_TRUE(validation::LoadGraphDomain(MTMR_SOURCE_DIR "/data/domains/uav-p2.yaml", &error));
  CLI::App app;
  int status = -1;
  AddRegisteredCommands(app, &status);
  app.parse("crossval --cases 3 --domain " + path, false);
  EXPECT_EQ(status, 2);
}

// Every regression case: the setting the run wrote, replayed by all judges
// that apply (the numeric judge when the file gives values).  The file's
// first line says what the run saw; the judges must now agree, with either
// intersection test.
TEST(Crossval, RegressionCasesReplay) {
  int replayed = 0;
  for (const auto& entry : std::filesystem::directory_iterator(MTMR_CROSSVAL_DATA)) {
    if (entry.path().extension() != ".yaml") continue;
    ++replayed;
    const std::string path = entry.path().string();
    Error error;
    const std::optional<Scenario> s = LoadScenario(path, &error);
    ASSERT_TRUE(s.has_value()) << error;
    CheckOptions exact, graph, rules;
    graph.method = CheckMethod::kGraph;
    rules.method = CheckMethod::kGraph;
    rules.graph_inference_test = CheckOptions::InferenceTest::kRuleClosure;
    const CheckResult e = Check(*s, exact), g = Check(*s, graph), r = Check(*s, rules);
    EXPECT_EQ(e.verdict, g.verdict) << path;
    EXPECT_EQ(e.verdict, r.verdict) << path << " (rule-closure intersection test)";
    bool values = false;
    for (const Task& t : s->tasks)
      for (const Constraint& c : t.constraints) values = values || c.value.has_value();
    if (values) {
      const Realization realization = Realize(*s, validation::NumericJudgeOptions(), nullptr);
      EXPECT_EQ(realization.realized(), e.compatible()) << path << "\n" << realization;
    }
  }
  // Every committed case (tests/data/crossval/README.md) was found and replayed.
  EXPECT_EQ(replayed, 17);
  RecordProperty("replayed", replayed);
}

// The cases that needed a deeper rule: with bounded rule sets
// (data/domains/uav-p2.yaml, two premises; uav-p3.yaml, three premises over
// five variables) the graph checker still misses each dependency, which is
// why the shipped basis has three- and four-premise rules.
TEST(GraphChecker, BoundedRuleSetsMissWhatTheShippedRulesCatch) {
  Error error;
  const std::optional<Domain> two = LoadDomain(MTMR_SOURCE_DIR "/data/domains/uav-p2.yaml", &error);
  ASSERT_TRUE(two.has_value()) << error;
  const std::optional<Domain> three =
      LoadDomain(MTMR_SOURCE_DIR "/data/domains/uav-p3.yaml", &error);
  ASSERT_TRUE(three.has_value()) << error;
  int three_premise = 0, four_premise = 0;
  for (const auto& entry : std::filesystem::directory_iterator(MTMR_CROSSVAL_DATA)) {
    const std::string name = entry.path().filename().string();
    const bool needs_three = name.rfind("three-premise-rule-", 0) == 0;
    const bool needs_four = name.rfind("four-premise-rule-", 0) == 0;
    if (!needs_three && !needs_four) continue;
    three_premise += needs_three;
    four_premise += needs_four;
    std::optional<Scenario> s = LoadScenario(entry.path().string(), &error);
    ASSERT_TRUE(s.has_value()) << error;
    CheckOptions graph;
    graph.method = CheckMethod::kGraph;
    EXPECT_EQ(Check(*s, CheckOptions{}).verdict, Verdict::kIncompatible) << name;
    EXPECT_EQ(Check(*s, graph).verdict, Verdict::kIncompatible) << name;
    s->domain = *two;
    EXPECT_EQ(Check(*s, graph).verdict, Verdict::kCompatible) << name << " (two premises)";
    s->domain = *three;
    EXPECT_EQ(Check(*s, graph).verdict,
              needs_four ? Verdict::kCompatible : Verdict::kIncompatible)
        << name << " (three premises)";
  }
  EXPECT_EQ(three_premise, 10);
  EXPECT_EQ(four_premise, 1);
}

// The settings of data/open-cases/, by file name, in name order.
std::vector<std::pair<std::string, Scenario>> OpenCases() {
  std::vector<std::pair<std::string, Scenario>> cases;
  for (const auto& entry :
       std::filesystem::directory_iterator(MTMR_SOURCE_DIR "/data/open-cases")) {
    if (entry.path().extension() != ".yaml") continue;
    Error error;
    std::optional<Scenario> s = LoadScenario(entry.path().string(), &error);
    EXPECT_TRUE(s.has_value()) << error;
    if (s) cases.emplace_back(entry.path().filename().string(), std::move(*s));
  }
  std::sort(cases.begin(), cases.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  return cases;
}

// The open cases the 267-rule basis of 4 premises over 6 variables
// (data/domains/uav-p4v6.yaml, the builtin rules until 2026-12-19) does not
// close: they span 7 variables.
const std::set<std::string>& OpenForFourPremisesOverSix() {
  static const std::set<std::string> open{
      "seed-13-case-166191.yaml", "seed-13-case-207270.yaml", "seed-71-case-36357.yaml"};
  return open;
}

// With `domain`, the open cases the graph checker (with `graph`'s options)
// closes, each with the exact checker's verdict and a witness that verifies;
// nothing is asserted of the verdict on the cases in `skip` (a test that
// pinned it would pin a wrong answer).
int ClosedWith(const Domain& domain, const CheckOptions& graph,
               const std::set<std::string>& skip) {
  CheckOptions exact;
  exact.method = CheckMethod::kExact;
  int closed = 0;
  for (auto [name, s] : OpenCases()) {
    if (skip.count(name)) continue;
    s.domain = domain;
    const CheckResult result = Check(s, graph);
    EXPECT_EQ(Check(s, exact).verdict, Verdict::kIncompatible) << name;
    EXPECT_EQ(result.verdict, Verdict::kIncompatible) << name;
    if (!result.graph_witness) {
      ADD_FAILURE() << name << ": no graph witness";
      continue;
    }
    EXPECT_TRUE(testing::GraphWitnessHolds(s, *result.graph_witness)) << name;
    closed += result.verdict == Verdict::kIncompatible;
  }
  return closed;
}

// The same with the shipped domain file `file` and the default options.
int ClosedWithDomain(const std::string& file, const std::set<std::string>& skip) {
  Error error;
  const std::optional<Domain> domain =
      LoadDomain(std::string(MTMR_SOURCE_DIR "/data/domains/") + file, &error);
  EXPECT_TRUE(domain.has_value()) << error;
  if (!domain) return 0;
  CheckOptions graph;
  graph.method = CheckMethod::kGraph;
  return ClosedWith(*domain, graph, skip);
}

// data/open-cases/: dependencies the former builtin 58-rule basis
// (data/domains/uav-s8.yaml) misses, found in long crossval runs.  The
// builtin basis of every rule of at most 5 premises over at most 7 variables
// catches every one of them, with a witness that verifies, as the exact
// checker does: with its deep rules over single-constraint nodes (the
// default) and over every node.  seed-13-case-207270 falls to G(X) +
// C3(Y, Z, W) + M(X, Y, V) + M(X, Z, U) + M(X, W, S) => C3(V, U, S).
TEST(GraphChecker, BuiltinBasisClosesEveryOpenCase) {
  CheckOptions graph;
  graph.method = CheckMethod::kGraph;
  EXPECT_EQ(ClosedWith(BuiltinUavDomain(), graph, {}), 37);
  graph.graph_deep_rules = CheckOptions::DeepRules::kAllNodes;
  EXPECT_EQ(ClosedWith(BuiltinUavDomain(), graph, {}), 37);
}

// The basis of every rule of at most 4 premises over at most 6 variables
// catches all but three of the open cases; the three span 7 variables.
TEST(GraphChecker, FourPremiseSixVariableBasisClosesAllButThreeOpenCases) {
  EXPECT_EQ(ClosedWithDomain("uav-p4v6.yaml", OpenForFourPremisesOverSix()), 34);
}

// The basis of every rule of at most 4 premises over at most 7 variables
// (data/domains/uav-v7.yaml) closes two of those three, seed-13-case-166191
// and seed-71-case-36357, and every case the 267-rule basis closes (it
// derives every rule that basis does).  seed-13-case-207270 needs a rule of
// 5 premises over 7 variables (BuiltinBasisClosesEveryOpenCase).
TEST(GraphChecker, SevenVariableBasisClosesAllButOneOpenCase) {
  EXPECT_EQ(ClosedWithDomain("uav-v7.yaml", {"seed-13-case-207270.yaml"}), 36);
}

// The leaves of a derivation tree that are task constraints.
int TaskLeaves(const Derivation& d) {
  if (d.rule < 0) return d.environment ? 0 : 1;
  int leaves = 0;
  for (const Derivation& p : d.premises) leaves += TaskLeaves(p);
  return leaves;
}

// Whether every application of a deep rule (more than 4 premises or more
// than 6 variables) in `d` has premises of at most one task constraint each;
// counts the deep applications into *deep.
bool DeepRulesOverSingleConstraints(const Domain& domain, const Derivation& d, int* deep) {
  if (d.rule < 0) return true;
  const Rule& rule = domain.rules[d.rule];
  std::set<std::string> variables;
  for (const Instance& p : rule.premises) variables.insert(p.referents.begin(), p.referents.end());
  bool ok = true;
  if (rule.premises.size() > 4 || variables.size() > 6) {
    ++*deep;
    for (const Derivation& p : d.premises) ok = ok && TaskLeaves(p) <= 1;
  }
  for (const Derivation& p : d.premises) ok = ok && DeepRulesOverSingleConstraints(domain, p, deep);
  return ok;
}

// By default the deep rules join only single-constraint nodes: in every
// open case's witness, each premise of a deep rule's application rests on at
// most one task constraint; and seed-13-case-207270's witness uses a deep
// rule.
TEST(GraphChecker, DeepRulesJoinOnlySingleConstraintNodesByDefault) {
  CheckOptions graph;
  graph.method = CheckMethod::kGraph;
  int deep_total = 0;
  for (const auto& [name, s] : OpenCases()) {
    const CheckResult result = Check(s, graph);
    ASSERT_TRUE(result.graph_witness.has_value()) << name;
    int deep = 0;
    EXPECT_TRUE(DeepRulesOverSingleConstraints(s.domain, result.graph_witness->first, &deep))
        << name << "\n" << *result.graph_witness;
    EXPECT_TRUE(DeepRulesOverSingleConstraints(s.domain, result.graph_witness->second, &deep))
        << name << "\n" << *result.graph_witness;
    if (name == "seed-13-case-207270.yaml") {
      EXPECT_GT(deep, 0) << *result.graph_witness;
    }
    deep_total += deep;
  }
  EXPECT_GT(deep_total, 0);
}

// The graph checker's index has dense tables by entity tuple and a set of
// entities per node only while there are few entities.  With 120 robots more
// (more than 64 entities: no entity sets; more than 100: the tuples of the
// three-referent types are hashed), every open case and each of them with one
// task removed gets the same verdict and the same graph as without them, and
// the exact checker's verdict.
TEST(GraphChecker, ManyEntitiesLeaveVerdictAndGraphUnchanged) {
  CheckOptions graph;
  graph.method = CheckMethod::kGraph;
  int settings = 0;
  for (const auto& [name, s] : OpenCases()) {
    for (size_t removed = 0; removed <= s.tasks.size(); ++removed) {
      Scenario few = s;
      if (removed < s.tasks.size()) few.tasks.erase(few.tasks.begin() + removed);
      Scenario many = few;
      for (int i = 0; i < 120; ++i) {
        Robot pad;
        pad.id = "pad" + std::to_string(i);
        many.robots.push_back(pad);
      }
      const CheckResult a = Check(few, graph);
      const CheckResult b = Check(many, graph);
      const std::string label = name + " without task " + std::to_string(removed);
      EXPECT_EQ(a.verdict, b.verdict) << label;
      EXPECT_EQ(a.graph_nodes, b.graph_nodes) << label;
      EXPECT_EQ(a.graph_levels, b.graph_levels) << label;
      EXPECT_EQ(b.verdict, Check(many, CheckOptions{}).verdict) << label;
      ++settings;
    }
  }
  EXPECT_GT(settings, 32 * 2);
}

}  // namespace
}  // namespace mtmr
