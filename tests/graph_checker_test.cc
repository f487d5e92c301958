// The paper's Solution Method on settings where the route to the verdict is
// known: levels, duplicates and footprints.
#include <gtest/gtest.h>

#include "test_util.h"

namespace mtmr {
namespace {

CheckResult Graph(const Scenario& s) {
  CheckOptions options;
  options.method = CheckMethod::kGraph;
  return Check(s, options);
}

TEST(GraphChecker, ReportsDuplicateCentroidFromTwoDerivations) {
  // C2(a, b) is given by one task and derived from G(a) + G(b) of two others.
  const Scenario s = testing::RawScenario({"a", "b"}, {}, {{"C2(a, b)"}, {"G(a)"}, {"G(b)"}});
  const CheckResult r = Graph(s);
  ASSERT_EQ(r.verdict, Verdict::kIncompatible);
  ASSERT_TRUE(r.graph_witness);
  EXPECT_TRUE(testing::GraphWitnessHolds(s, *r.graph_witness));
  EXPECT_EQ(r.graph_witness->level, 1);
  // The two footprints are disjoint: nothing in common infers the duplicate.
  for (const ConstraintRef& a : r.graph_witness->first_footprint)
    for (const ConstraintRef& b : r.graph_witness->second_footprint) EXPECT_FALSE(a == b);
}

TEST(GraphChecker, SharedLeafWhoseFootprintsOverlapIsNotAConflict) {
  // G(b) is derived from {C2(a, b), G(a)} and again through R(b, a): both
  // footprints lie in one task, so their intersection infers it.
  const Scenario s = testing::RawScenario({"a", "b"}, {"t"}, {{"C2(a, b)", "G(a)"}, {"R(t, a)"}});
  EXPECT_EQ(Graph(s).verdict, Verdict::kIncompatible);  // G(a) twice, via t
  const Scenario ok = testing::RawScenario({"a", "b"}, {}, {{"C2(a, b)", "G(a)"}});
  EXPECT_EQ(Graph(ok).verdict, Verdict::kCompatible);
}

TEST(GraphChecker, StopsWhenNoNewNodeAppears) {
  const Scenario s = testing::RawScenario({"a"}, {"t"}, {{"G(t)", "R(a, t)"}});
  const CheckResult r = Graph(s);
  EXPECT_EQ(r.verdict, Verdict::kCompatible);
  EXPECT_GT(r.graph_nodes, 2);
  EXPECT_LT(r.graph_levels, 10);
}

TEST(GraphChecker, EnvironmentLeafIsCommonToEveryFootprint) {
  // Both monitors derive nothing in conflict: G(t) is the world's.
  const Scenario s = testing::RawScenario({"a", "b"}, {"t"}, {{"R(a, t)"}, {"R(b, t)"}, {"R(a, b)"}});
  const CheckResult graph = Graph(s);
  const CheckResult exact = Check(s, CheckOptions{});
  EXPECT_EQ(graph.verdict, exact.verdict);
  EXPECT_EQ(graph.verdict, Verdict::kIncompatible);  // R(a, b) is implied by the two monitors
}

TEST(GraphChecker, WitnessDerivationsUseOnlyDomainRules) {
  const Scenario s = testing::RawScenario({"a", "b", "c", "d"}, {},
                                          {{"C3(a, b, c)"}, {"C3(a, b, d)"}, {"R(c, d)"}});
  const CheckResult r = Graph(s);
  ASSERT_EQ(r.verdict, Verdict::kIncompatible);
  EXPECT_TRUE(testing::GraphWitnessHolds(s, *r.graph_witness));
}

}  // namespace
}  // namespace mtmr
