// Realize against solutions it did not write: planted-feasible scenarios
// (realize/planted.h), and the infeasibility certificates (realize/proofs.h)
// against problems whose answer is known.  A proven_infeasible on a planted
// scenario is a false proof, the worst bug realize can have.
#include <gtest/gtest.h>

#include <iostream>
#include <string>
#include <vector>

#include "geometry/geometry.h"
#include "mtmr/realize.h"
#include "mtmr/scenario.h"
#include "realize/model.h"
#include "realize/planted.h"
#include "realize/proofs.h"
#include "realize/recheck.h"
#include "realize/solve.h"

namespace mtmr {
namespace {

using realize_internal::ConvexRow;
using realize_internal::FarkasCertificate;

// The CTest share: 200 scenarios of up to 20 robots and 8 obstacles, in four
// tests of 50 (ctest -j runs them side by side).  The documented run of
// 2,000 up to 30 robots is build/benchmarks/realize_planted.
constexpr int kPerShard = 50;
PlantedOptions Scenario(int index) { return PlantedMix(12, index, 20, 8); }

TEST(Planted, PlantedPositionsPassTheExactRecheck) {
  for (int i = 0; i < 4 * kPerShard; ++i) {
    const PlantedScenario p = GeneratePlanted(Scenario(i));
    realize_internal::Model model;
    Error error;
    ASSERT_TRUE(realize_internal::BuildModel(p.scenario, RealizeOptions{}, &model, &error))
        << error.ToString();
    std::vector<Vec2> positions;
    for (const std::string& id : model.ids) positions.push_back(p.positions.at(id));
    const geometry::ObstacleMap map(model.polygons);
    for (const auto& c : realize_internal::Recheck(model, map, positions)) {
      EXPECT_TRUE(c.report.satisfied) << "scenario " << i << ": " << c.report << "\n" << p.yaml;
    }
  }
}

TEST(Planted, SameOptionsGiveTheSameScenario) {
  EXPECT_EQ(GeneratePlanted(Scenario(3)).yaml, GeneratePlanted(Scenario(3)).yaml);
  EXPECT_NE(GeneratePlanted(Scenario(3)).yaml, GeneratePlanted(Scenario(4)).yaml);
}

TEST(Planted, ScenariosShareRobotsBetweenTasksAndHaveObstacles) {
  int shared = 0, with_obstacles = 0;
  for (int i = 0; i < kPerShard; ++i) {
    const PlantedScenario p = GeneratePlanted(Scenario(i));
    std::map<std::string, int> tasks_of;
    for (const Task& t : p.scenario.tasks) {
      for (const std::string& r : t.robots) ++tasks_of[r];
    }
    for (const auto& [robot, count] : tasks_of) shared += count >= 2;
    with_obstacles += !p.scenario.obstacles.empty();
  }
  EXPECT_GT(shared, kPerShard);
  EXPECT_GT(with_obstacles, kPerShard / 2);
}

// Shard k of the 200: none ever proven infeasible (a solution exists), and
// at least 49 of 50 realized (the documented run of 2,000 asks 99.5 %; the
// search is a heuristic, so one miss in 50 is allowed here, none proven).
void RealizeShard(int shard) {
  int realized = 0;
  for (int i = shard * kPerShard; i < (shard + 1) * kPerShard; ++i) {
    const PlantedScenario p = GeneratePlanted(Scenario(i));
    const Realization r = Realize(p.scenario, RealizeOptions{}, nullptr);
    EXPECT_NE(r.status, RealizeStatus::kProvenInfeasible)
        << "false proof on planted scenario " << i << ": " << r.certificate << ": " << r.reason
        << "\n" << p.yaml;
    EXPECT_EQ(r.certificate, "");
    realized += r.realized();
    if (!r.realized()) std::cerr << "scenario " << i << " not realized: " << r.reason << "\n";
  }
  EXPECT_GE(realized, kPerShard - 1);
}
TEST(Planted, Shard0IsRealizedAndNeverProvenInfeasible) { RealizeShard(0); }
TEST(Planted, Shard1IsRealizedAndNeverProvenInfeasible) { RealizeShard(1); }
TEST(Planted, Shard2IsRealizedAndNeverProvenInfeasible) { RealizeShard(2); }
TEST(Planted, Shard3IsRealizedAndNeverProvenInfeasible) { RealizeShard(3); }

// A scenario file in the test's own words.
mtmr::Scenario Parse(const std::string& yaml) {
  Error error;
  std::optional<mtmr::Scenario> s = ParseScenario(yaml, "<test>", &error);
  EXPECT_TRUE(s) << error.ToString();
  return *s;
}

// v1 within 1 of t1, v2 within 1 of t2 (10 apart), and their centroid within
// 0.5 of a point 3 off the middle: every pair of these disks meets, yet the
// three together cannot hold (the centroid is within 1 of the middle).
constexpr char kConvexInfeasible[] = R"(
robots: [{id: v1, start: [0, 0]}, {id: v2, start: [10, 0]}]
targets: [{id: t1, position: [0, 0]}, {id: t2, position: [10, 0]}]
tasks:
  - {id: m1, type: monitor, robot: v1, target: t1, range: 1, line_of_sight: false}
  - {id: m2, type: monitor, robot: v2, target: t2, range: 1, line_of_sight: false}
  - {id: c1, type: centroid, robots: [v1, v2], at: [5, 3], tolerance: 0.5}
)";

TEST(Certificates, ConvexInfeasibilityGetsAReverifiedFarkasCertificate) {
  const Realization r = Realize(Parse(kConvexInfeasible), RealizeOptions{}, nullptr);
  EXPECT_EQ(r.status, RealizeStatus::kProvenInfeasible) << r;
  EXPECT_EQ(r.certificate, "convex_farkas");
  for (const char* row : {"m1/range", "m2/range", "c1/centroid"}) {
    EXPECT_NE(r.reason.find(row), std::string::npos) << r.reason;
  }
  // C2(v1, v2) is fixed by the two monitors: symbolically incompatible too.
  EXPECT_EQ(r.cross_check, CrossCheck::kIncompatibleNotRealized);
}

// v3 relays between v1 and v2 within 1 of each, while they monitor targets
// 10 apart: symbolically compatible, physically impossible, and no single
// robot has two disjoint disks around fixed points.
TEST(Certificates, CompatibleButConvexInfeasibleIsBlockedByTheEnvironment) {
  const Realization r = Realize(Parse(R"(
robots: [{id: v1, start: [0, 0]}, {id: v2, start: [10, 0]}, {id: v3, start: [5, 5]}]
targets: [{id: t1, position: [0, 0]}, {id: t2, position: [10, 0]}]
tasks:
  - {id: m1, type: monitor, robot: v1, target: t1, range: 1, line_of_sight: false}
  - {id: m2, type: monitor, robot: v2, target: t2, range: 1, line_of_sight: false}
  - {id: r1, type: relay, robot: v3, between: [v1, v2], range: 1, line_of_sight: false}
)"), RealizeOptions{}, nullptr);
  EXPECT_EQ(r.status, RealizeStatus::kProvenInfeasible) << r;
  EXPECT_EQ(r.certificate, "convex_farkas");
  EXPECT_EQ(r.symbolic, Verdict::kCompatible);
  EXPECT_EQ(r.cross_check, CrossCheck::kEnvironmentBlocks);
  EXPECT_NE(r.cross_check_detail.find("convex_farkas"), std::string::npos);
}

// The same with the centroid point 1.4 off the middle: feasible (barely).
TEST(Certificates, BarelyFeasibleConvexPartIsRealizedNotProven) {
  std::string yaml = kConvexInfeasible;
  yaml.replace(yaml.find("at: [5, 3]"), 10, "at: [5, 1.4]");
  const Realization r = Realize(Parse(yaml), RealizeOptions{}, nullptr);
  EXPECT_TRUE(r) << r;
}

// The search's stopping test, refusing everything: it runs to the end.
bool Never(const FarkasCertificate&) { return false; }

struct ConvexCase {
  realize_internal::Model model;
  std::vector<ConvexRow> rows;
};
ConvexCase Build(const std::string& yaml) {
  ConvexCase c;
  Error error;
  EXPECT_TRUE(realize_internal::BuildModel(Parse(yaml), RealizeOptions{}, &c.model, &error));
  c.rows = realize_internal::ConvexRows(c.model);
  return c;
}

TEST(Certificates, VerifierRejectsEveryCertificateOfAFeasibleProblem) {
  ConvexCase bad = Build(kConvexInfeasible);
  const FarkasCertificate found =
      realize_internal::SearchFarkas(bad.model, bad.rows, bad.model.initial, Never);
  ASSERT_TRUE(realize_internal::VerifyFarkas(bad.model, bad.rows, found, nullptr));
  // The feasible variant has the same rows (the centroid point moved): the
  // certificate of the infeasible one, its flips and scalings, and what the
  // search finds there must all fail.
  std::string yaml = kConvexInfeasible;
  yaml.replace(yaml.find("at: [5, 3]"), 10, "at: [5, 1.4]");
  ConvexCase good = Build(yaml);
  ASSERT_EQ(good.rows.size(), bad.rows.size());
  std::vector<FarkasCertificate> forged = {
      found, realize_internal::SearchFarkas(good.model, good.rows, good.model.initial, Never)};
  for (double scale : {-1.0, 0.5, 1e6}) {
    FarkasCertificate c = found;
    for (auto& t : c.terms) t.lambda *= scale;
    forged.push_back(c);
  }
  for (Vec2 turn : {Vec2{0, 1}, Vec2{-1, 0}}) {
    FarkasCertificate c = found;
    for (auto& t : c.terms) t.u = {turn.x * t.u.x - turn.y * t.u.y, turn.y * t.u.x + turn.x * t.u.y};
    forged.push_back(c);
  }
  for (size_t k = 0; k < forged.size(); ++k) {
    EXPECT_FALSE(realize_internal::VerifyFarkas(good.model, good.rows, forged[k], nullptr)) << k;
  }
}

// Two robots within 1 of targets at x = 1.5 and their centroid within 0.5 of
// a point at x = -5, in a workspace starting at x = 0: the violations'
// minimiser has both robots on the wall x = 0, so the search must handle
// active bounds.  From the starts, refusing everything on the way, it must
// end at a certificate the verifier accepts, naming all three rows.
constexpr char kInfeasibleAtTheWall[] = R"(
workspace: {min: [0, 0], max: [20, 20]}
robots: [{id: v1, start: [10, 8], radius: 0}, {id: v2, start: [12, 12], radius: 0}]
targets: [{id: t1, position: [1.5, 8]}, {id: t2, position: [1.5, 12]}]
tasks:
  - {id: m1, type: monitor, robot: v1, target: t1, range: 1, line_of_sight: false}
  - {id: m2, type: monitor, robot: v2, target: t2, range: 1, line_of_sight: false}
  - {id: c1, type: centroid, robots: [v1, v2], at: [-5, 10], tolerance: 0.5}
)";

TEST(Certificates, SearchReachesTheMinimiserOnTheWorkspaceWall) {
  ConvexCase c = Build(kInfeasibleAtTheWall);
  const FarkasCertificate found =
      realize_internal::SearchFarkas(c.model, c.rows, c.model.initial, Never);
  std::string reason;
  ASSERT_TRUE(realize_internal::VerifyFarkas(c.model, c.rows, found, &reason));
  for (const char* row : {"m1/range", "m2/range", "c1/centroid"}) {
    EXPECT_NE(reason.find(row), std::string::npos) << reason;
  }
  const Realization r = Realize(Parse(kInfeasibleAtTheWall), RealizeOptions{}, nullptr);
  EXPECT_EQ(r.status, RealizeStatus::kProvenInfeasible) << r;
  EXPECT_EQ(r.certificate, "convex_farkas");
}

TEST(Certificates, NoConvexCertificateOnAnyPlantedScenario) {
  for (int i = 0; i < kPerShard; ++i) {
    const PlantedScenario p = GeneratePlanted(Scenario(i));
    realize_internal::Model model;
    Error error;
    ASSERT_TRUE(realize_internal::BuildModel(p.scenario, RealizeOptions{}, &model, &error));
    const std::vector<ConvexRow> rows = realize_internal::ConvexRows(model);
    const FarkasCertificate c = realize_internal::SearchFarkas(model, rows, model.initial, Never);
    EXPECT_FALSE(realize_internal::VerifyFarkas(model, rows, c, nullptr)) << "scenario " << i;
    EXPECT_FALSE(realize_internal::ProveInfeasible(model, geometry::ObstacleMap(model.polygons))
                     .proven())
        << "scenario " << i;
  }
}

}  // namespace
}  // namespace mtmr
