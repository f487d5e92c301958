// Every setting of tests/data/symbolic.jsonl (copied from
// ../shared/cases/symbolic.jsonl) by both checkers, with witnesses verified.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

#include "test_util.h"

namespace mtmr {
namespace {

struct Case {
  int line;
  Scenario scenario;
  bool compatible;
};

std::vector<Case> LoadCases() {
  std::ifstream in(std::string(MTMR_TEST_DATA) + "/symbolic.jsonl");
  std::vector<Case> cases;
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    const nlohmann::json j = nlohmann::json::parse(text);
    cases.push_back({line,
                     testing::RawScenario(j["robots"], j["targets"], j["tasks"]),
                     j["compatible"].get<bool>()});
  }
  return cases;
}

const std::vector<Case>& Cases() {
  static const std::vector<Case> cases = LoadCases();
  return cases;
}

TEST(SymbolicCases, FileHoldsTwoHundredSettings) { EXPECT_EQ(Cases().size(), 200u); }

TEST(SymbolicCases, ExactCheckerMatchesEveryKnownVerdict) {
  for (const Case& c : Cases()) {
    const CheckResult r = Check(c.scenario, CheckOptions{});
    EXPECT_EQ(r.compatible(), c.compatible) << "line " << c.line;
    if (!r.compatible()) {
      ASSERT_TRUE(r.exact_witness.has_value()) << "line " << c.line;
      EXPECT_TRUE(testing::ExactWitnessHolds(c.scenario, *r.exact_witness)) << "line " << c.line;
    }
  }
}

TEST(SymbolicCases, GraphCheckerMatchesEveryKnownVerdict) {
  CheckOptions options;
  options.method = CheckMethod::kGraph;
  for (const Case& c : Cases()) {
    const CheckResult r = Check(c.scenario, options);
    EXPECT_EQ(r.verdict, c.compatible ? Verdict::kCompatible : Verdict::kIncompatible)
        << "line " << c.line;
    if (r.verdict == Verdict::kIncompatible) {
      ASSERT_TRUE(r.graph_witness.has_value());
      EXPECT_TRUE(testing::GraphWitnessHolds(c.scenario, *r.graph_witness)) << "line " << c.line;
    }
  }
}

// The shared cases are decided alike by the variants of the graph checker
// (the cross-validation run shows where the variants differ).  Not built
// environment facts with the rule-closure test is left out: the rule basis
// reaches many instances only through environment facts such as R(t1, t2),
// so that closure under-infers and the variant reports false
// incompatibilities (docs/checkers.md, "Options").
TEST(SymbolicCases, GraphCheckerVariantsGiveTheSameVerdicts) {
  using Test = CheckOptions::InferenceTest;
  for (const auto& [environment_nodes, test] :
       {std::pair{true, Test::kSemantic}, std::pair{true, Test::kRuleClosure},
        std::pair{false, Test::kSemantic}}) {
    CheckOptions options;
    options.method = CheckMethod::kGraph;
    options.graph_environment_nodes = environment_nodes;
    options.graph_inference_test = test;
    for (const Case& c : Cases()) {
      const CheckResult r = Check(c.scenario, options);
      EXPECT_EQ(r.compatible(), c.compatible)
          << "line " << c.line << " environment_nodes " << environment_nodes << " test "
          << static_cast<int>(test);
    }
  }
}

// A rule basis keeps the verdicts of the rules it was reduced from: the 268
// two-premise rules and their 30-rule basis (data/domains/uav-p2.yaml) decide
// every shared case alike (docs/domains.md, "Rule bases").
TEST(SymbolicCases, RuleBasisGivesTheVerdictsOfTheFullRuleSet) {
  CheckOptions options;
  options.method = CheckMethod::kGraph;
  Domain full = BuiltinUavDomain();
  full.rules = RuleList(DeriveRules(full.types, DeriveRulesOptions{}));
  Domain basis = full;
  basis.rules = RuleList(ReduceRules(full.types, full.rules.rules()));
  ASSERT_LT(basis.rules.size(), full.rules.size());
  for (const Case& c : Cases()) {
    Scenario a = c.scenario, b = c.scenario;
    a.domain = full;
    b.domain = basis;
    EXPECT_EQ(Check(a, options).verdict, Check(b, options).verdict) << "line " << c.line;
  }
}

TEST(SymbolicCases, BothMethodsNeverDisagree) {
  CheckOptions options;
  options.method = CheckMethod::kBoth;
  for (const Case& c : Cases()) EXPECT_FALSE(Check(c.scenario, options).disagreement) << c.line;
}

}  // namespace
}  // namespace mtmr
