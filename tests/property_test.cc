// Property-based cross-validation of the checkers and the numeric stage
// (issue 5, docs/validation.md), with RapidCheck under GoogleTest.
//
// Settings are drawn as mtmr::validation::SettingSpec values (robot and
// target counts, typed and raw tasks by entity index), which shrink to
// minimal counterexamples: tasks are dropped, counts and indices decrease.
// BuildSetting turns them into valid scenarios (over-specified tasks are
// filtered with ParseScenario).
//
// Replay a failure:  RC_PARAMS="reproduce=..." (printed on failure), or
//   RC_PARAMS="seed=123" build/tests/property_test --gtest_filter='Property.X'
// Long run:          RC_PARAMS="max_success=20000" build/tests/property_test
// CTest runs a bounded number of cases (tests/property_tests.cmake).
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "mtmr/check.h"
#include "mtmr/incremental.h"
#include "mtmr/realize.h"
#include "mtmr/scenario.h"
#include "test_util.h"
#include "validation/setting.h"

namespace rc {

template <>
struct Arbitrary<mtmr::validation::ConstraintSpec> {
  static Gen<mtmr::validation::ConstraintSpec> arbitrary() {
    return gen::build<mtmr::validation::ConstraintSpec>(
        gen::set(&mtmr::validation::ConstraintSpec::type,
                 gen::element(std::string("G"), std::string("R"), std::string("C2"),
                              std::string("C3"), std::string("M"))),
        gen::set(&mtmr::validation::ConstraintSpec::referents,
                 gen::container<std::vector<int>>(3, gen::inRange(0, 10))));
  }
};

template <>
struct Arbitrary<mtmr::validation::TaskSpec> {
  static Gen<mtmr::validation::TaskSpec> arbitrary() {
    using mtmr::validation::TaskKind;
    return gen::build<mtmr::validation::TaskSpec>(
        gen::set(&mtmr::validation::TaskSpec::kind,
                 gen::element(TaskKind::kRaw, TaskKind::kMonitor, TaskKind::kCentroid,
                              TaskKind::kRelay)),
        gen::set(&mtmr::validation::TaskSpec::entities,
                 gen::resize(3, gen::container<std::vector<int>>(gen::inRange(0, 10)))),
        gen::set(&mtmr::validation::TaskSpec::constraints,
                 gen::resize(3, gen::nonEmpty(
                                    gen::container<std::vector<mtmr::validation::ConstraintSpec>>(
                                        gen::arbitrary<mtmr::validation::ConstraintSpec>())))));
  }
};

template <>
struct Arbitrary<mtmr::validation::SettingSpec> {
  static Gen<mtmr::validation::SettingSpec> arbitrary() {
    return gen::build<mtmr::validation::SettingSpec>(
        gen::set(&mtmr::validation::SettingSpec::robots, gen::inRange(1, 7)),  // <= 6
        gen::set(&mtmr::validation::SettingSpec::targets, gen::inRange(0, 4)),
        gen::set(&mtmr::validation::SettingSpec::tasks,
                 gen::scale(0.1, gen::container<std::vector<mtmr::validation::TaskSpec>>(
                                      gen::arbitrary<mtmr::validation::TaskSpec>()))));
  }
};

}  // namespace rc

namespace mtmr {
namespace validation {

// How RapidCheck prints a counterexample's spec (the YAML is logged too).
void showValue(const SettingSpec& spec, std::ostream& os) {
  static const char* const kKinds[] = {"monitor", "centroid", "relay", "raw"};
  os << "{robots: " << spec.robots << ", targets: " << spec.targets << ", tasks: [";
  for (size_t i = 0; i < spec.tasks.size(); ++i) {
    const TaskSpec& t = spec.tasks[i];
    os << (i ? ", " : "") << kKinds[static_cast<int>(t.kind)] << "(";
    if (t.kind == TaskKind::kRaw) {
      for (size_t c = 0; c < t.constraints.size(); ++c) {
        os << (c ? " " : "") << t.constraints[c].type;
        for (int r : t.constraints[c].referents) os << "," << r;
      }
    } else {
      for (size_t e = 0; e < t.entities.size(); ++e) os << (e ? "," : "") << t.entities[e];
    }
    os << ")";
  }
  os << "]}";
}
void showValue(const TaskSpec& task, std::ostream& os) {
  SettingSpec spec;
  spec.tasks = {task};
  showValue(spec, os);
}

}  // namespace validation
}  // namespace mtmr

namespace mtmr {
namespace {

using validation::BuildSetting;
using validation::Reparse;
using validation::SettingSpec;
using validation::TaskSpec;

constexpr int kGraphNodeLimit = 200000;

Verdict Exact(const Scenario& s) {
  CheckOptions options;
  options.method = CheckMethod::kExact;
  return Check(s, options).verdict;
}

CheckResult Graph(const Scenario& s) {
  CheckOptions options;
  options.method = CheckMethod::kGraph;
  options.max_graph_nodes = kGraphNodeLimit;
  return Check(s, options);
}

// Both verdicts; the graph one only when it decided.
struct Verdicts {
  Verdict exact;
  Verdict graph;
};
Verdicts Judge(const Scenario& s) { return {Exact(s), Graph(s).verdict}; }

// Settings whose built scenario satisfies `predicate` (RapidCheck retries
// with growing sizes and shrinks within the predicate), rather than RC_PRE,
// which would discard most small settings.
template <typename Predicate>
rc::Gen<SettingSpec> SettingsWhere(Predicate predicate) {
  return rc::gen::suchThat(rc::gen::arbitrary<SettingSpec>(), [predicate](const SettingSpec& spec) {
    return predicate(BuildSetting(spec));
  });
}
rc::Gen<SettingSpec> IncompatibleSettings() {
  return SettingsWhere([](const Scenario& s) { return Exact(s) == Verdict::kIncompatible; });
}
rc::Gen<SettingSpec> CompatibleSettings() {
  return SettingsWhere(
      [](const Scenario& s) { return !s.tasks.empty() && Exact(s) == Verdict::kCompatible; });
}

void LogSetting(const Scenario& s, const char* what = "setting") {
  RC_LOG() << what << ":\n" << ScenarioToYaml(s);
}

// The same setting with every task written as a raw task of its instances.
Scenario ToRaw(const Scenario& s) {
  Scenario out = s;
  for (Task& t : out.tasks) {
    t.type = TaskType::kRaw;
    t.robots.clear();
    t.target.clear();
    t.between.clear();
    t.at_point.reset();
    t.at_entity.clear();
    t.range.reset();
    t.tolerance.reset();
    t.line_of_sight = true;
  }
  return Reparse(out);
}

// Renames entities through `names` (old id -> new id) everywhere.
Scenario Rename(const Scenario& s, const std::map<std::string, std::string>& names) {
  auto rename = [&](std::string& id) {
    auto it = names.find(id);
    if (it != names.end()) id = it->second;
  };
  Scenario out = s;
  for (Robot& r : out.robots) rename(r.id);
  for (Target& t : out.targets) rename(t.id);
  for (Task& t : out.tasks) {
    for (Constraint& c : t.constraints)
      for (std::string& r : c.instance.referents) rename(r);
    for (std::string& r : t.robots) rename(r);
    for (std::string& r : t.between) rename(r);
    if (!t.target.empty()) rename(t.target);
    if (!t.at_entity.empty()) rename(t.at_entity);
  }
  return Reparse(out);
}

// Row rank of every robot-referring constraint (test_util's independent rows).
int RobotRank(const Scenario& s) {
  std::vector<std::map<std::string, mpq_class>> rows;
  for (const Task& t : s.tasks)
    for (const Constraint& c : t.constraints) rows.push_back(testing::Row(s, c.instance));
  return testing::RankOf(rows);
}

// The linear value of an instance at `positions` (robots) and the targets'
// positions, from the domain's coefficients: recomputed here, independently
// of realize/.
Vec2 LinearValue(const Scenario& s, const Instance& instance,
                 const std::map<std::string, Vec2>& positions) {
  const InfoType& type = s.domain.types[s.domain.FindType(instance.type)];
  double x = 0, y = 0;
  for (int i = 0; i < type.arity(); ++i) {
    const std::string& id = instance.referents[i];
    Vec2 p;
    if (s.FindRobot(id) >= 0) {
      p = positions.at(id);
    } else {
      p = *s.targets[s.FindTarget(id)].position;
    }
    const double c = type.coefficients[i].ToDouble();
    x += c * p.x;
    y += c * p.y;
  }
  return Vec2{x, y};
}

double Distance(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

// Largest |linear value - value| over the raw constraints with a value.
double MaxValueResidual(const Scenario& s, const std::map<std::string, Vec2>& positions) {
  double worst = 0.0;
  for (const Task& t : s.tasks)
    for (const Constraint& c : t.constraints)
      if (c.value) worst = std::max(worst, Distance(LinearValue(s, c.instance, positions), *c.value));
  return worst;
}

// The extent of docs/realize.md, recomputed: the bounding-box diagonal of
// every given position (no workspace and no obstacles here); 1 when zero.
double Extent(const Scenario& s) {
  double lx = 1e300, ly = 1e300, hx = -1e300, hy = -1e300;
  auto add = [&](Vec2 p) {
    lx = std::min(lx, p.x), ly = std::min(ly, p.y), hx = std::max(hx, p.x), hy = std::max(hy, p.y);
  };
  for (const Robot& r : s.robots)
    if (r.start) add(*r.start);
  for (const Target& t : s.targets)
    if (t.position) add(*t.position);
  for (const Task& t : s.tasks)
    if (t.at_point) add(*t.at_point);
  if (lx > hx) return 1.0;
  const double d = std::hypot(hx - lx, hy - ly);
  return d > 0 ? d : 1.0;
}

Realization RealizeNumeric(const Scenario& s) {
  return Realize(s, validation::NumericJudgeOptions(), nullptr);
}

// ---------------------------------------------------------------------------
// Symbolic properties.

RC_GTEST_PROP(Property, GraphAndExactCheckersAgree, (const SettingSpec& spec)) {
  const Scenario s = BuildSetting(spec);
  const Verdicts v = Judge(s);
  RC_PRE(v.graph != Verdict::kLimitReached);
  RC_TAG(VerdictName(v.exact));
  LogSetting(s);
  RC_ASSERT(v.exact == v.graph);
}

RC_GTEST_PROP(Property, ExactWitnessVerifiesIndependently, ()) {
  const Scenario s = BuildSetting(*IncompatibleSettings());
  CheckOptions options;
  const CheckResult r = Check(s, options);
  RC_PRE(!r.compatible());
  LogSetting(s);
  RC_ASSERT(r.exact_witness.has_value());
  const ::testing::AssertionResult holds = testing::ExactWitnessHolds(s, *r.exact_witness);
  RC_LOG() << "witness: " << *r.exact_witness << "\n" << holds.message() << "\n";
  RC_ASSERT(static_cast<bool>(holds));
  RC_ASSERT(!r.conflicting_tasks.empty());
}

RC_GTEST_PROP(Property, GraphWitnessVerifiesIndependently, ()) {
  const Scenario s = BuildSetting(*IncompatibleSettings());
  const CheckResult r = Graph(s);
  RC_PRE(r.verdict == Verdict::kIncompatible);
  LogSetting(s);
  RC_ASSERT(r.graph_witness.has_value());
  const ::testing::AssertionResult holds = testing::GraphWitnessHolds(s, *r.graph_witness);
  RC_LOG() << "witness: " << *r.graph_witness << "\n" << holds.message() << "\n";
  RC_ASSERT(static_cast<bool>(holds));
}

RC_GTEST_PROP(Property, VerdictIgnoresRobotNames, (const SettingSpec& spec, uint64_t seed)) {
  const Scenario s = BuildSetting(spec);
  std::vector<std::string> fresh;
  for (size_t i = 0; i < s.robots.size(); ++i) fresh.push_back("robot_" + std::to_string(i));
  std::shuffle(fresh.begin(), fresh.end(), std::mt19937_64(seed));
  std::map<std::string, std::string> names;
  for (size_t i = 0; i < s.robots.size(); ++i) names[s.robots[i].id] = fresh[i];
  const Scenario renamed = Rename(s, names);
  LogSetting(s);
  LogSetting(renamed, "renamed");
  const Verdicts a = Judge(s), b = Judge(renamed);
  RC_ASSERT(a.exact == b.exact);
  if (a.graph != Verdict::kLimitReached && b.graph != Verdict::kLimitReached) {
    RC_ASSERT(a.graph == b.graph);
  }
}

RC_GTEST_PROP(Property, VerdictIgnoresTaskOrder, (const SettingSpec& spec, uint64_t seed)) {
  const Scenario s = BuildSetting(spec);
  Scenario shuffled = s;
  std::shuffle(shuffled.tasks.begin(), shuffled.tasks.end(), std::mt19937_64(seed));
  shuffled = Reparse(shuffled);
  LogSetting(s);
  LogSetting(shuffled, "reordered");
  const Verdicts a = Judge(s), b = Judge(shuffled);
  RC_ASSERT(a.exact == b.exact);
  if (a.graph != Verdict::kLimitReached && b.graph != Verdict::kLimitReached) {
    RC_ASSERT(a.graph == b.graph);
  }
}

// The graph checker keeps every minimal derivation of each instance, so its
// verdict does not depend on the order in which tasks, their constraints and
// the domain's rules are enumerated, even with a rule set that is not
// complete (the two-premise rules of data/domains/uav-p2.yaml), where
// keeping only the first derivation made it depend on that order.
RC_GTEST_PROP(Property, GraphVerdictIgnoresOrderOfTasksConstraintsAndRules,
              (const SettingSpec& spec, uint64_t seed)) {
  static const Domain two_premise = [] {
    Error error;
    std::optional<Domain> d = LoadDomain(MTMR_SOURCE_DIR "/data/domains/uav-p2.yaml", &error);
    if (!d) std::abort();
    return *d;
  }();
  const Scenario raw = ToRaw(BuildSetting(spec));
  std::mt19937_64 engine(seed);
  Scenario shuffled = raw;
  std::shuffle(shuffled.tasks.begin(), shuffled.tasks.end(), engine);
  for (Task& t : shuffled.tasks) std::shuffle(t.constraints.begin(), t.constraints.end(), engine);
  shuffled = Reparse(shuffled);
  LogSetting(raw);
  LogSetting(shuffled, "reordered");
  for (const Domain* domain : {&raw.domain, &two_premise}) {
    Scenario a = raw, b = shuffled;
    a.domain = *domain;
    std::vector<Rule> rules = domain->rules.rules();
    std::shuffle(rules.begin(), rules.end(), engine);
    b.domain = *domain;
    b.domain.rules = RuleList(std::move(rules));
    const CheckResult ra = Graph(a), rb = Graph(b);
    const Verdict va = ra.verdict, vb = rb.verdict;
    RC_TAG(domain == &two_premise ? "two-premise rules" : "shipped rules");
    if (va != Verdict::kLimitReached && vb != Verdict::kLimitReached) {
      RC_ASSERT(va == vb);
    }
    // Run to its fixed point, the graph holds the same minimal (instance,
    // footprint) pairs in any order, so as many nodes.  (Not always as many
    // levels: a pair keeps the level of the derivation that made it first.)
    if (va == Verdict::kCompatible && vb == Verdict::kCompatible) {
      RC_ASSERT(ra.graph_nodes == rb.graph_nodes);
    }
  }
}

RC_GTEST_PROP(Property, TypedAndRawFormsAgree, (const SettingSpec& spec)) {
  const Scenario s = BuildSetting(spec);
  const Scenario raw = ToRaw(s);
  LogSetting(s);
  const Verdicts a = Judge(s), b = Judge(raw);
  RC_ASSERT(a.exact == b.exact);
  if (a.graph != Verdict::kLimitReached && b.graph != Verdict::kLimitReached) {
    RC_ASSERT(a.graph == b.graph);
  }
}

RC_GTEST_PROP(Property, VerdictIgnoresConstraintOrder, (const SettingSpec& spec, uint64_t seed)) {
  const Scenario raw = ToRaw(BuildSetting(spec));
  Scenario shuffled = raw;
  std::mt19937_64 engine(seed);
  for (Task& t : shuffled.tasks) std::shuffle(t.constraints.begin(), t.constraints.end(), engine);
  shuffled = Reparse(shuffled);
  LogSetting(raw);
  LogSetting(shuffled, "reordered");
  const Verdicts a = Judge(raw), b = Judge(shuffled);
  RC_ASSERT(a.exact == b.exact);
  if (a.graph != Verdict::kLimitReached && b.graph != Verdict::kLimitReached) {
    RC_ASSERT(a.graph == b.graph);
  }
}

RC_GTEST_PROP(Property, VerdictIgnoresDirectionOfR, (uint64_t seed)) {
  const Scenario raw = ToRaw(BuildSetting(*SettingsWhere([](const Scenario& s) {
    for (const Task& t : s.tasks)
      for (const Constraint& c : t.constraints)
        if (c.instance.type == "R") return true;
    return false;
  })));
  std::vector<std::pair<int, int>> relative;
  for (size_t t = 0; t < raw.tasks.size(); ++t)
    for (size_t c = 0; c < raw.tasks[t].constraints.size(); ++c)
      if (raw.tasks[t].constraints[c].instance.type == "R") relative.emplace_back(t, c);
  RC_PRE(!relative.empty());
  // Swap one R(a, b) into R(b, a), or every R of one task.
  const auto [task, constraint] = relative[seed % relative.size()];
  Scenario swapped = raw;
  for (size_t c = 0; c < swapped.tasks[task].constraints.size(); ++c) {
    Instance& instance = swapped.tasks[task].constraints[c].instance;
    if (instance.type == "R" && (static_cast<int>(c) == constraint || (seed >> 32) % 2 == 1))
      std::swap(instance.referents[0], instance.referents[1]);
  }
  swapped = Reparse(swapped);
  LogSetting(raw);
  LogSetting(swapped, "swapped");
  const Verdicts a = Judge(raw), b = Judge(swapped);
  RC_ASSERT(a.exact == b.exact);
  if (a.graph != Verdict::kLimitReached && b.graph != Verdict::kLimitReached) {
    RC_ASSERT(a.graph == b.graph);
  }
}

RC_GTEST_PROP(Property, AddingATaskKeepsIncompatibility, (const TaskSpec& extra)) {
  const SettingSpec spec = *IncompatibleSettings();
  const Scenario s = BuildSetting(spec);
  const Verdicts before = Judge(s);
  RC_PRE(before.exact == Verdict::kIncompatible);
  SettingSpec more = spec;
  more.tasks.push_back(extra);
  const Scenario bigger = BuildSetting(more);
  LogSetting(bigger, "with the added task");
  const Verdicts after = Judge(bigger);
  RC_ASSERT(after.exact == Verdict::kIncompatible);
  if (before.graph != Verdict::kLimitReached && after.graph != Verdict::kLimitReached) {
    RC_ASSERT(after.graph == Verdict::kIncompatible);
  }
}

RC_GTEST_PROP(Property, RemovingATaskKeepsCompatibility, (uint64_t pick)) {
  const Scenario s = BuildSetting(*CompatibleSettings());
  const Verdicts before = Judge(s);
  RC_PRE(before.exact == Verdict::kCompatible);
  Scenario smaller = s;
  smaller.tasks.erase(smaller.tasks.begin() + pick % smaller.tasks.size());
  smaller = Reparse(smaller);
  LogSetting(s);
  const Verdicts after = Judge(smaller);
  RC_ASSERT(after.exact == Verdict::kCompatible);
  if (before.graph != Verdict::kLimitReached && after.graph != Verdict::kLimitReached) {
    RC_ASSERT(after.graph == Verdict::kCompatible);
  }
}

// One step of an incremental session: add task `index` of the setting, or
// remove the `index`-th held task.
struct Step {
  bool add = true;
  int index = 0;
};

RC_GTEST_PROP(Property, IncrementalCheckerAgreesWithCheckFromScratch, ()) {
  const Scenario s =
      BuildSetting(*SettingsWhere([](const Scenario& s) { return !s.tasks.empty(); }));
  const auto steps = *rc::gen::container<std::vector<Step>>(rc::gen::build<Step>(
      rc::gen::set(&Step::add, rc::gen::weightedElement<bool>({{2, true}, {1, false}})),
      rc::gen::set(&Step::index, rc::gen::inRange(0, 16))));
  LogSetting(s);
  IncrementalChecker checker(s);
  std::vector<std::pair<int, int>> held;  // (handle, task index)
  auto scratch = [&](const std::vector<int>& tasks) {
    Scenario part = s;
    part.tasks.clear();
    for (int t : tasks) part.tasks.push_back(s.tasks[t]);
    return Exact(part) == Verdict::kCompatible;
  };
  auto held_tasks = [&] {
    std::vector<int> tasks;
    for (const auto& [handle, task] : held) tasks.push_back(task);
    return tasks;
  };
  for (const Step& step : steps) {
    if (step.add || held.empty()) {
      const int task = step.index % static_cast<int>(s.tasks.size());
      std::vector<int> with = held_tasks();
      with.push_back(task);
      const bool expected = scratch(with);
      RC_LOG() << "add " << s.tasks[task].id << "\n";
      RC_ASSERT(checker.CanAdd(s.tasks[task]) == expected);
      held.emplace_back(checker.Add(s.tasks[task]), task);
    } else {
      const size_t which = step.index % held.size();
      RC_LOG() << "remove " << s.tasks[held[which].second].id << "\n";
      checker.Remove(held[which].first);
      held.erase(held.begin() + which);
    }
    RC_ASSERT(checker.size() == static_cast<int>(held.size()));
    RC_ASSERT(checker.compatible() == scratch(held_tasks()));
  }
}

// ---------------------------------------------------------------------------
// Numeric properties: raw versions with random values (WithRandomValues:
// positions given, no obstacles, radius 0).

RC_GTEST_PROP(Property, NumericJudgeMatchesSymbolicVerdict, (const SettingSpec& spec, uint64_t seed)) {
  const Scenario numeric = validation::WithRandomValues(BuildSetting(spec), seed);
  const bool compatible = Exact(numeric) == Verdict::kCompatible;
  RC_TAG(compatible ? "compatible" : "incompatible");
  LogSetting(numeric);
  const Realization r = RealizeNumeric(numeric);
  RC_LOG() << r << "\n";
  RC_ASSERT(r.status != RealizeStatus::kInvalidInput);
  RC_ASSERT(r.realized() == compatible);
  if (r.realized()) {
    const double residual = MaxValueResidual(numeric, r.positions);
    RC_LOG() << "largest value residual " << residual << "\n";
    RC_ASSERT(residual <= 1e-9);
  }
}

// A typed setting with physical slack: ranges, centroid points and
// tolerances, robot radii; no obstacles.  Whatever Realize answers, a
// realized answer must pass the re-check done here from the positions.
Scenario WithRanges(const Scenario& s, uint64_t seed) {
  validation::Random random(validation::Mix64(seed));
  auto coordinate = [&] { return static_cast<double>(random.UniformInt(-3000, 3000)) / 100.0; };
  auto point = [&] {
    const double x = coordinate();
    return Vec2{x, coordinate()};
  };
  Scenario out = validation::WithRandomValues(s, seed);  // positions, starts, raw values
  for (Robot& r : out.robots) r.radius = static_cast<double>(random.UniformInt(0, 10)) / 10.0;
  // Restore the typed tasks with slack.
  for (size_t i = 0; i < s.tasks.size(); ++i) {
    Task t = s.tasks[i];
    if (t.type == TaskType::kRaw) continue;
    if (t.type == TaskType::kMonitor || t.type == TaskType::kRelay)
      t.range = 1.0 + static_cast<double>(random.UniformInt(0, 4000)) / 100.0;
    if (t.type == TaskType::kMonitor || t.type == TaskType::kRelay) t.line_of_sight = true;
    if (t.type == TaskType::kCentroid) {
      t.at_point = point();
      t.tolerance = 0.1 + static_cast<double>(random.UniformInt(0, 200)) / 100.0;
    }
    out.tasks[i] = t;
  }
  return Reparse(out);
}

RC_GTEST_PROP(Property, RealizedAnswersPassAnIndependentRecheck, (const SettingSpec& spec, uint64_t seed)) {
  const Scenario s = WithRanges(BuildSetting(spec), seed);
  LogSetting(s);
  const Realization r = RealizeNumeric(s);
  RC_ASSERT(r.status != RealizeStatus::kInvalidInput);
  RC_TAG(RealizeStatusName(r.status));
  if (!r.realized()) return;
  RC_LOG() << r << "\n";
  const double tolerance = 1e-9 * Extent(s);
  const auto& p = r.positions;
  auto at = [&](const std::string& id) {
    return s.FindRobot(id) >= 0 ? p.at(id) : *s.targets[s.FindTarget(id)].position;
  };
  RC_ASSERT(p.size() == s.robots.size());
  for (const Task& t : s.tasks) {
    switch (t.type) {
      case TaskType::kMonitor:
        RC_ASSERT(Distance(at(t.robots[0]), at(t.target)) <= *t.range + tolerance);
        break;
      case TaskType::kRelay:
        for (const std::string& end : t.between)
          RC_ASSERT(Distance(at(t.robots[0]), at(end)) <= *t.range + tolerance);
        break;
      case TaskType::kCentroid: {
        double x = 0, y = 0;
        for (const std::string& id : t.robots) x += at(id).x, y += at(id).y;
        const Vec2 mean{x / t.robots.size(), y / t.robots.size()};
        RC_ASSERT(Distance(mean, *t.at_point) <= *t.tolerance + tolerance);
        break;
      }
      case TaskType::kRaw:
        for (const Constraint& c : t.constraints)
          if (c.value) RC_ASSERT(Distance(LinearValue(s, c.instance, p), *c.value) <= tolerance);
        break;
    }
  }
  for (size_t i = 0; i < s.robots.size(); ++i)
    for (size_t j = i + 1; j < s.robots.size(); ++j)
      RC_ASSERT(Distance(p.at(s.robots[i].id), p.at(s.robots[j].id)) >=
                s.robots[i].radius + s.robots[j].radius - tolerance);
}

// Completes a compatible raw setting with G(v) tasks until every robot's
// position is determined (rank == robots): the solution is then unique.
Scenario FullyDetermined(const Scenario& numeric, uint64_t seed) {
  validation::Random random(seed);
  Scenario out = numeric;
  int rank = RobotRank(out);
  for (const Robot& robot : numeric.robots) {
    if (rank == static_cast<int>(numeric.robots.size())) break;
    Task task;
    task.id = "fix_" + robot.id;
    task.type = TaskType::kRaw;
    Constraint c;
    c.instance = Instance{"G", {robot.id}};
    c.value = Vec2{static_cast<double>(random.UniformInt(-4000, 4000)) / 100.0,
                   static_cast<double>(random.UniformInt(-4000, 4000)) / 100.0};
    task.constraints.push_back(c);
    out.tasks.push_back(task);
    const int next = RobotRank(out);
    if (next == rank) {
      out.tasks.pop_back();
    } else {
      rank = next;
    }
  }
  return Reparse(out);
}

// The rigid motion p -> R(angle) p + shift of a whole raw setting: targets,
// starts, and every value (sum_i c_i p_i moves to R value + (sum_i c_i) shift).
Scenario Moved(const Scenario& s, double angle, Vec2 shift) {
  const double c = std::cos(angle), n = std::sin(angle);
  auto rotate = [&](Vec2 p) { return Vec2{c * p.x - n * p.y, n * p.x + c * p.y}; };
  auto move = [&](Vec2 p) {
    const Vec2 q = rotate(p);
    return Vec2{q.x + shift.x, q.y + shift.y};
  };
  Scenario out = s;
  for (Robot& r : out.robots)
    if (r.start) r.start = move(*r.start);
  for (Target& t : out.targets)
    if (t.position) t.position = move(*t.position);
  for (Task& t : out.tasks)
    for (Constraint& k : t.constraints) {
      if (!k.value) continue;
      const InfoType& type = s.domain.types[s.domain.FindType(k.instance.type)];
      double sum = 0;
      for (const Fraction& f : type.coefficients) sum += f.ToDouble();
      const Vec2 q = rotate(*k.value);
      k.value = Vec2{q.x + sum * shift.x, q.y + sum * shift.y};
    }
  return Reparse(out);
}

RC_GTEST_PROP(Property, RigidMotionMovesTheUniqueAnswer, (uint64_t seed)) {
  const Scenario numeric = validation::WithRandomValues(BuildSetting(*CompatibleSettings()), seed);
  RC_ASSERT(Exact(numeric) == Verdict::kCompatible);
  const Scenario fixed = FullyDetermined(numeric, seed);
  RC_ASSERT(Exact(fixed) == Verdict::kCompatible);
  RC_ASSERT(RobotRank(fixed) == static_cast<int>(fixed.robots.size()));
  const double angle = *rc::gen::inRange(0, 628) / 100.0;
  const Vec2 shift{*rc::gen::inRange(-100, 101) * 1.0, *rc::gen::inRange(-100, 101) * 1.0};
  const Scenario moved = Moved(fixed, angle, shift);
  LogSetting(fixed);
  LogSetting(moved, "moved");
  const Realization a = RealizeNumeric(fixed), b = RealizeNumeric(moved);
  RC_ASSERT(a.realized());
  RC_ASSERT(b.realized());
  const double c = std::cos(angle), n = std::sin(angle);
  const double tolerance = 1e-6 * (1.0 + Extent(fixed) + Extent(moved));
  for (const Robot& robot : fixed.robots) {
    const Vec2 p = a.positions.at(robot.id);
    const Vec2 expected{c * p.x - n * p.y + shift.x, n * p.x + c * p.y + shift.y};
    RC_LOG() << robot.id << ": " << p << " moved to " << b.positions.at(robot.id)
             << ", expected " << expected << "\n";
    RC_ASSERT(Distance(b.positions.at(robot.id), expected) <= tolerance);
  }
}

// Deterministic sanity checks of the generator itself.
TEST(Generator, BuildsValidSettingsOfEveryKind) {
  validation::Random random(3);
  std::set<TaskType> kinds;
  std::set<std::string> raw_types;
  for (int i = 0; i < 300; ++i) {
    const Scenario s = BuildSetting(validation::DrawSetting(random, {}));
    EXPECT_GE(s.robots.size(), 1u);
    EXPECT_LE(s.robots.size(), 6u);
    for (const Task& t : s.tasks) {
      kinds.insert(t.type);
      if (t.type == TaskType::kRaw)
        for (const Constraint& c : t.constraints) raw_types.insert(c.instance.type);
    }
  }
  EXPECT_EQ(kinds.size(), 4u);
  EXPECT_EQ(raw_types, (std::set<std::string>{"C2", "C3", "G", "M", "R"}));
}

TEST(Generator, DropsOverSpecifiedTasks) {
  SettingSpec spec;
  spec.robots = 2;
  spec.targets = 0;
  TaskSpec task;
  task.kind = validation::TaskKind::kRaw;
  task.constraints = {{"C2", {0, 1}}, {"G", {0}}, {"G", {1}}};  // the third is implied
  spec.tasks = {task};
  std::vector<int> kept;
  const Scenario s = BuildSetting(spec, &kept);
  ASSERT_EQ(s.tasks.size(), 1u);
  EXPECT_EQ(s.tasks[0].constraints.size(), 2u);
  EXPECT_EQ(kept, std::vector<int>{0});
}

}  // namespace
}  // namespace mtmr
