// Check(): verdicts, witnesses and reports on hand-built settings.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_util.h"

namespace mtmr {
namespace {

CheckOptions With(CheckMethod method) {
  CheckOptions options;
  options.method = method;
  return options;
}

class BothMethods : public ::testing::TestWithParam<CheckMethod> {};
INSTANTIATE_TEST_SUITE_P(Check, BothMethods,
                         ::testing::Values(CheckMethod::kExact, CheckMethod::kGraph),
                         [](const auto& info) { return std::string(CheckMethodName(info.param)); });

TEST_P(BothMethods, PapersFigureOneSettingIsCompatible) {
  // A centroid task and a monitoring task sharing robot v1.
  const Scenario s = testing::MustParse(
      "robots: [v1, v2, v3]\ntargets: [base, t1]\ntasks:\n"
      "  - {id: c, type: centroid, robots: [v1, v2, v3], at: base}\n"
      "  - {id: m, type: monitor, robot: v1, target: t1}\n");
  const CheckResult r = Check(s, With(GetParam()));
  EXPECT_EQ(r.verdict, Verdict::kCompatible);
  EXPECT_TRUE(static_cast<bool>(r));
  EXPECT_TRUE(r.conflicting_tasks.empty());
}

TEST_P(BothMethods, OneRobotMonitoringTwoTargetsIsIncompatible) {
  // NOTES.md: {R(v, t1)} and {R(v, t2)} conflict even without G(t1), G(t2).
  const Scenario s = testing::RawScenario({"v"}, {"t1", "t2"}, {{"R(v, t1)"}, {"R(v, t2)"}});
  const CheckResult r = Check(s, With(GetParam()));
  EXPECT_EQ(r.verdict, Verdict::kIncompatible);
  EXPECT_EQ(r.conflicting_tasks, (std::vector<std::string>{"task1", "task2"}));
  if (r.exact_witness) {
    EXPECT_TRUE(testing::ExactWitnessHolds(s, *r.exact_witness));
  }
  if (r.graph_witness) {
    EXPECT_TRUE(testing::GraphWitnessHolds(s, *r.graph_witness));
  }
}

TEST_P(BothMethods, TwoRobotsMayMonitorOneTarget) {
  const Scenario s = testing::MustParse(
      "robots: [a, b]\ntargets: [t]\ntasks:\n"
      "  - {type: monitor, robot: a, target: t}\n  - {type: monitor, robot: b, target: t}\n");
  EXPECT_EQ(Check(s, With(GetParam())).verdict, Verdict::kCompatible);
}

TEST_P(BothMethods, SameTaskChosenInstanceInTwoTasksIsIncompatible) {
  const Scenario s = testing::RawScenario({"a", "b"}, {}, {{"C2(a, b)"}, {"C2(a, b)"}});
  const CheckResult r = Check(s, With(GetParam()));
  EXPECT_EQ(r.verdict, Verdict::kIncompatible);
  if (r.graph_witness) {
    EXPECT_EQ(r.graph_witness->level, 0);
    EXPECT_TRUE(testing::GraphWitnessHolds(s, *r.graph_witness));
  }
}

TEST_P(BothMethods, ReversedRelativePositionInAnotherTaskIsIncompatible) {
  const Scenario s = testing::RawScenario({"a", "b"}, {}, {{"R(a, b)"}, {"R(b, a)"}});
  EXPECT_EQ(Check(s, With(GetParam())).verdict, Verdict::kIncompatible);
}

TEST_P(BothMethods, RelayBetweenTwoFixedRobotsIsIncompatibleWithFixingTheRelay) {
  const Scenario s = testing::RawScenario({"a", "b", "c"}, {},
                                          {{"M(a, b, c)"}, {"G(a)"}, {"G(b)"}, {"G(c)"}});
  const CheckResult r = Check(s, With(GetParam()));
  EXPECT_EQ(r.verdict, Verdict::kIncompatible);
  EXPECT_EQ(r.conflicting_tasks.size(), 4u);
}

TEST_P(BothMethods, TriangleOfRelativePositionsIsIncompatible) {
  const Scenario s = testing::RawScenario({"a", "b", "c"}, {},
                                          {{"R(a, b)"}, {"R(b, c)"}, {"R(a, c)"}});
  EXPECT_EQ(Check(s, With(GetParam())).verdict, Verdict::kIncompatible);
}

TEST_P(BothMethods, ChainOfRelativePositionsIsCompatible) {
  const Scenario s = testing::RawScenario({"a", "b", "c", "d"}, {"t"},
                                          {{"R(a, b)"}, {"R(b, c)"}, {"R(c, d)"}, {"R(d, t)"}});
  EXPECT_EQ(Check(s, With(GetParam())).verdict, Verdict::kCompatible);
}

TEST_P(BothMethods, EnvironmentFactsNeverConflict) {
  const Scenario s = testing::RawScenario({"v"}, {"t1", "t2"},
                                          {{"G(t1)", "R(t1, t2)"}, {"R(t2, t1)", "G(t2)"}, {"G(v)"}});
  EXPECT_EQ(Check(s, With(GetParam())).verdict, Verdict::kCompatible);
}

TEST(Check, ExactWitnessIsAMinimalRelationWithCoefficients) {
  const Scenario s = testing::RawScenario({"a", "b", "c"}, {"t"},
                                          {{"C3(a, b, c)"}, {"C2(a, b)"}, {"R(c, t)"}});
  const CheckResult r = Check(s, CheckOptions{});
  ASSERT_EQ(r.verdict, Verdict::kIncompatible);
  ASSERT_TRUE(r.exact_witness);
  // 3 C3(a, b, c) - 2 C2(a, b) - R(c, t) vanishes on the robots.
  EXPECT_EQ(r.exact_witness->coefficients, (std::vector<std::string>{"-3", "2", "1"}));
  EXPECT_TRUE(testing::ExactWitnessHolds(s, *r.exact_witness));
}

TEST(Check, BothReportsNoDisagreementAndKeepsBothVerdicts) {
  const Scenario s = testing::RawScenario({"a", "b"}, {}, {{"R(a, b)"}, {"G(a)"}, {"G(b)"}});
  const CheckResult r = Check(s, With(CheckMethod::kBoth));
  EXPECT_FALSE(r.disagreement);
  EXPECT_EQ(*r.exact_verdict, Verdict::kIncompatible);
  EXPECT_EQ(*r.graph_verdict, Verdict::kIncompatible);
  EXPECT_TRUE(r.exact_witness && r.graph_witness);
}

TEST(Check, BriefReportNamesTasksAndTheWitnessInThePapersNotation) {
  const Scenario s = testing::MustParse(
      "robots: [v]\ntargets: [t1, t2]\ntasks:\n"
      "  - {id: watch1, type: monitor, robot: v, target: t1}\n"
      "  - {id: watch2, type: monitor, robot: v, target: t2}\n");
  const CheckResult r = Check(s, With(CheckMethod::kBoth));
  const std::string report = r.BriefReport(s);
  EXPECT_NE(report.find("incompatible"), std::string::npos) << report;
  EXPECT_NE(report.find("conflicting tasks: watch1 watch2"), std::string::npos) << report;
  EXPECT_NE(report.find("watch1: R(v, t1)"), std::string::npos) << report;
  ASSERT_TRUE(r.graph_witness.has_value());
  EXPECT_TRUE(testing::GraphWitnessHolds(s, *r.graph_witness));
  // The duplicate instance, in the paper's notation.
  EXPECT_NE(report.find(r.graph_witness->instance.ToString() + " is derived twice"),
            std::string::npos)
      << report;
}

TEST(Check, JsonHasTheVerdictAndBothWitnesses) {
  const Scenario s = testing::RawScenario({"v"}, {"t1", "t2"}, {{"R(v, t1)"}, {"R(v, t2)"}});
  const CheckResult r = Check(s, With(CheckMethod::kBoth));
  const nlohmann::json j = nlohmann::json::parse(r.ToJson(s));
  EXPECT_EQ(j["compatible"], false);
  EXPECT_EQ(j["exact_witness"].size(), 2u);
  ASSERT_TRUE(r.graph_witness.has_value());
  EXPECT_EQ(j["graph_witness"]["instance"], r.graph_witness->instance.ToString());
  EXPECT_EQ(j["graph_witness"]["first_footprint"].size(), 1u);
  EXPECT_EQ(j["graph_witness"]["second_footprint"].size(), 1u);
  EXPECT_EQ(j["conflicting_tasks"], nlohmann::json({"task1", "task2"}));
}

TEST(CheckOptions, RejectsNonPositiveLimits) {
  CheckOptions options;
  std::string error;
  EXPECT_TRUE(options.IsValid(&error));
  options.max_graph_levels = 0;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_NE(error.find("max_graph_levels"), std::string::npos);
}

TEST(Check, GraphLimitIsReportedNotGuessed) {
  const Scenario s = testing::RawScenario({"a", "b", "c"}, {}, {{"R(a, b)"}, {"R(b, c)"}});
  CheckOptions options = With(CheckMethod::kGraph);
  options.max_graph_levels = 1;
  EXPECT_EQ(Check(s, options).verdict, Verdict::kLimitReached);
}

}  // namespace
}  // namespace mtmr
