// The geometric certificates (realize/regions.h, realize/region_verifier.h):
// every single-robot case of the set of scenarios infeasible only through
// geometry (realize/geometric_cases.h) proven, each certificate kind on a
// case built for it, forged certificates rejected by the independent
// verifier, and no geometric proof on any planted-feasible scenario.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/geometry.h"
#include "mtmr/realize.h"
#include "mtmr/scenario.h"
#include "realize/geometric_cases.h"
#include "realize/model.h"
#include "realize/planted.h"
#include "realize/proofs.h"
#include "realize/region_verifier.h"
#include "realize/regions.h"

namespace mtmr {
namespace {

using realize_internal::Model;
using realize_internal::PackingCertificate;
using realize_internal::RegionCertificate;

Model BuildOrDie(const Scenario& scenario) {
  Model model;
  Error error;
  EXPECT_TRUE(realize_internal::BuildModel(scenario, RealizeOptions{}, &model, &error))
      << error.ToString();
  return model;
}

Scenario Parse(const std::string& yaml) {
  Error error;
  std::optional<Scenario> s = ParseScenario(yaml, "<test>", &error);
  EXPECT_TRUE(s) << error.ToString();
  return s ? *s : Scenario();
}

bool Names(const Realization& r, const std::string& name) {
  return std::find(r.certificate_constraints.begin(), r.certificate_constraints.end(), name) !=
         r.certificate_constraints.end();
}

constexpr int kSeeds = 12;

RealizeOptions ProofOnly() {
  RealizeOptions options;
  options.solve_when_proven = false;
  options.symbolic_cross_check = false;
  return options;
}

// The names each kind's certificate must include.
std::vector<std::string> ExpectedNames(GeometricKind kind) {
  switch (kind) {
    case GeometricKind::kSealedRoom: return {"m1/sight"};
    case GeometricKind::kNarrowPocket: return {"m1/range", "v1/clearance"};
    case GeometricKind::kCorridorSight: return {"m1/range", "m1/sight", "v1/clearance"};
    case GeometricKind::kRelayAcrossWall: return {"r1/relay_sight", "v1/workspace"};
    case GeometricKind::kStrip: return {"m1/range", "v1/clearance", "v1/workspace"};
    default: return {};
  }
}

TEST(GeometricCertificates, EverySingleRobotCaseOfTheSetIsProvenByItsEmptyRegion) {
  int proven = 0, cases = 0;
  for (int k = 0; k < kGeometricKindCount; ++k) {
    for (int seed = 0; seed < kSeeds; ++seed) {
      const GeometricCase c = GenerateGeometricCase(static_cast<GeometricKind>(k), seed);
      if (!c.single_robot) continue;
      ++cases;
      const Realization r = Realize(c.scenario, ProofOnly(), nullptr);
      const std::string what = std::string(GeometricKindName(c.kind)) + " seed " +
                               std::to_string(seed) + "\n" + c.yaml;
      EXPECT_EQ(r.status, RealizeStatus::kProvenInfeasible) << what << r;
      EXPECT_EQ(r.certificate, "empty_region") << what << r;
      for (const std::string& name : ExpectedNames(c.kind)) {
        EXPECT_TRUE(Names(r, name)) << name << " not named: " << r.reason << "\n" << what;
      }
      proven += r.certificate == "empty_region";
      // The finder's certificate, verified on its own.
      const Model model = BuildOrDie(c.scenario);
      const geometry::ObstacleMap map(model.polygons);
      const std::optional<RegionCertificate> found =
          realize_internal::FindEmptyRegion(model, map, 0);
      ASSERT_TRUE(found) << what;
      EXPECT_TRUE(realize_internal::VerifyEmptyRegion(model, *found, nullptr)) << what;
    }
  }
  EXPECT_EQ(cases, 5 * kSeeds);
  EXPECT_EQ(proven, cases);
}

TEST(GeometricCertificates, PackingCasesAreProvenByDiskPackingNamingEveryRobot) {
  for (int seed = 0; seed < kSeeds; ++seed) {
    const GeometricCase c = GenerateGeometricCase(GeometricKind::kPacking, seed);
    const Realization r = Realize(c.scenario, ProofOnly(), nullptr);
    EXPECT_EQ(r.status, RealizeStatus::kProvenInfeasible) << c.yaml << r;
    EXPECT_EQ(r.certificate, "disk_packing") << c.yaml << r;
    const size_t n = c.scenario.robots.size();
    EXPECT_EQ(r.certificate_constraints.size(), 2 * n) << r.reason;
    for (const Robot& robot : c.scenario.robots) {
      EXPECT_TRUE(Names(r, robot.id + "/separation")) << r.reason;
    }
  }
}

// Infeasible, but only through three robots together (the relay's region
// comes from where the other two may be): no certificate of ours shows it.
TEST(GeometricCertificates, MonitorsAcrossASpanningWallAreNotFoundNotProven) {
  for (int seed = 0; seed < 4; ++seed) {
    const GeometricCase c = GenerateGeometricCase(GeometricKind::kMonitorsAcrossWall, seed);
    const Realization r = Realize(c.scenario, ProofOnly(), nullptr);
    EXPECT_EQ(r.status, RealizeStatus::kNotFound) << c.yaml << r;
    EXPECT_EQ(r.certificate, "");
    EXPECT_TRUE(r.certificate_constraints.empty());
  }
}

TEST(GeometricCertificates, SameKindAndSeedGiveTheSameCase) {
  EXPECT_EQ(GenerateGeometricCase(GeometricKind::kStrip, 5).yaml,
            GenerateGeometricCase(GeometricKind::kStrip, 5).yaml);
  EXPECT_NE(GenerateGeometricCase(GeometricKind::kStrip, 5).yaml,
            GenerateGeometricCase(GeometricKind::kStrip, 6).yaml);
}

// The target sits in a 2 m x 2 m room with no door; a robot 3 m wide cannot
// see it from anywhere, one 1 m wide can from inside.
std::string Room(double radius) {
  return "robots: [{id: v1, start: [-5, 10], radius: " + std::to_string(radius) +
         "}, {id: v2, start: [30, 30], radius: 0.5}]\n"
         "targets: [{id: t1, position: [10, 10]}, {id: t2, position: [30, 30]}]\n"
         "obstacles: [{id: house, polygon: [[0, 0], [20, 0], [20, 20], [0, 20]],\n"
         "             holes: [[[9, 9], [11, 9], [11, 11], [9, 11]]]}]\n"
         "tasks:\n"
         "  - {id: m1, type: monitor, robot: v1, target: t1, range: 30}\n"
         "  - {id: m2, type: monitor, robot: v2, target: t2, range: 2}\n";
}

TEST(GeometricCertificates, ProofIsReportedWithItsConstraintsAndTheEnvironmentBlocks) {
  const Realization r = Realize(Parse(Room(1.5)), RealizeOptions{}, nullptr);
  EXPECT_EQ(r.status, RealizeStatus::kProvenInfeasible) << r;
  EXPECT_EQ(r.certificate, "empty_region");
  EXPECT_EQ(r.certificate_constraints,
            (std::vector<std::string>{"m1/range", "m1/sight", "v1/clearance"}));
  EXPECT_EQ(r.cross_check, CrossCheck::kEnvironmentBlocks);
  std::ostringstream text;
  text << r;
  EXPECT_NE(text.str().find("certificate constraints: m1/range, m1/sight, v1/clearance"),
            std::string::npos)
      << text.str();
  EXPECT_TRUE(Realize(Parse(Room(0.5)), RealizeOptions{}, nullptr)) << "the narrow one fits";
}

TEST(RegionVerifier, RejectsForgedEmptyRegionCertificates) {
  const Model wide = BuildOrDie(Parse(Room(1.5)));
  const Model narrow = BuildOrDie(Parse(Room(0.5)));
  const geometry::ObstacleMap map(wide.polygons);
  const std::optional<RegionCertificate> found = realize_internal::FindEmptyRegion(wide, map, 0);
  ASSERT_TRUE(found);
  ASSERT_TRUE(realize_internal::VerifyEmptyRegion(wide, *found, nullptr));
  // Constraints 0, 1: m1/range, m1/sight (v1); 2: m2/range (v2).
  EXPECT_EQ(found->constraints, (std::vector<int>{0, 1}));
  EXPECT_TRUE(found->clearance);
  std::vector<std::pair<std::string, RegionCertificate>> forged;
  forged.push_back({"on the narrow robot, which fits", *found});
  RegionCertificate c = *found;
  c.clearance = false;
  forged.push_back({"without clearance", c});
  c = *found;
  c.constraints = {0};
  forged.push_back({"without the sight line", c});
  c = *found;
  c.constraints = {1};
  forged.push_back({"without the range (unbounded)", c});
  c = *found;
  c.robot = 1;
  forged.push_back({"on v2 with v1's constraints", c});
  c = *found;
  c.constraints = {0, 1, 2};
  forged.push_back({"with v2's range", c});
  c = *found;
  c.constraints = {0, 1, 1};
  forged.push_back({"a constraint twice", c});
  c = *found;
  c.constraints = {0, 7};
  forged.push_back({"no such constraint", c});
  c = *found;
  c.robot = 5;
  forged.push_back({"no such robot", c});
  for (size_t k = 0; k < forged.size(); ++k) {
    const Model& model = k == 0 ? narrow : wide;
    std::string why;
    int cells = 0;
    EXPECT_FALSE(realize_internal::VerifyEmptyRegion(model, forged[k].second, &why, &cells))
        << forged[k].first;
    EXPECT_FALSE(why.empty()) << forged[k].first;
  }
  // v2's own region (within 2 of its target, clear of the house) is not
  // empty, however the certificate is made up.
  RegionCertificate v2;
  v2.robot = 1;
  v2.clearance = true;
  v2.constraints = {2};
  EXPECT_FALSE(realize_internal::VerifyEmptyRegion(wide, v2, nullptr, nullptr, 20000));
}

TEST(PackingVerifier, RejectsForgedPackingCertificates) {
  const GeometricCase c = GenerateGeometricCase(GeometricKind::kPacking, 1);  // 4 robots
  const Model model = BuildOrDie(c.scenario);
  const std::optional<PackingCertificate> found = realize_internal::FindPacking(model);
  ASSERT_TRUE(found);
  ASSERT_EQ(found->robots.size(), 4u);
  EXPECT_TRUE(realize_internal::VerifyPacking(model, *found, nullptr));
  PackingCertificate f = *found;
  f.robots.pop_back();
  f.constraints.pop_back();
  EXPECT_FALSE(realize_internal::VerifyPacking(model, f, nullptr)) << "three fit";
  f = *found;
  f.centre = f.centre + Vec2{1e-3, 0};
  EXPECT_FALSE(realize_internal::VerifyPacking(model, f, nullptr)) << "another centre";
  f = *found;
  f.robots.pop_back();
  EXPECT_FALSE(realize_internal::VerifyPacking(model, f, nullptr)) << "a non-member's range";
  f = *found;
  f.robots.push_back(f.robots[0]);
  EXPECT_FALSE(realize_internal::VerifyPacking(model, f, nullptr)) << "a robot twice";
  // The same robots with a range 1.5 times larger fit.
  Scenario wider = c.scenario;
  for (Task& t : wider.tasks) t.range = *t.range * 1.5;
  const Model loose = BuildOrDie(wider);
  EXPECT_FALSE(realize_internal::VerifyPacking(loose, *found, nullptr));
  EXPECT_FALSE(realize_internal::FindPacking(loose));
}

bool InsideRing(const geometry::Ring& ring, Vec2 p) {
  bool inside = false;
  for (size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Vec2 a = ring[i], b = ring[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) {
      inside = !inside;
    }
  }
  return inside;
}
bool InRegion(const geometry::Region& region, Vec2 p) {
  for (const geometry::PolygonWithHoles& piece : region.pieces) {
    if (!InsideRing(piece.outer, p)) continue;
    if (std::none_of(piece.holes.begin(), piece.holes.end(),
                     [&](const geometry::Ring& h) { return InsideRing(h, p); })) {
      return true;
    }
  }
  return false;
}

TEST(FeasibleRegion, IsTheBoxAndDisksMinusGrownObstaclesWhereTheTargetIsSeen) {
  const geometry::ObstacleMap map({{{{4, 4}, {6, 4}, {6, 6}, {4, 6}}, {}}});
  geometry::RegionQuery query;
  query.has_box = true;
  query.box_min = {0, 0};
  query.box_max = {10, 10};
  query.clearance = 0.5;
  query.sees = {{1, 5}};
  const geometry::Region region = map.FeasibleRegion(query);
  ASSERT_FALSE(region.empty());
  EXPECT_TRUE(InRegion(region, {1, 1}));
  EXPECT_TRUE(InRegion(region, {5, 9}));
  EXPECT_FALSE(InRegion(region, {9, 5})) << "behind the obstacle";
  EXPECT_FALSE(InRegion(region, {3.7, 5})) << "within the clearance";
  EXPECT_FALSE(InRegion(region, {11, 5})) << "outside the box";
  query.disks = {{{1, 1}, 1.0}};
  const geometry::Region disk = map.FeasibleRegion(query);
  EXPECT_TRUE(InRegion(disk, {1.5, 1.5}));
  EXPECT_FALSE(InRegion(disk, {5, 9}));
  query.disks = {{{5, 5}, 1.2}};  // Inside the grown obstacle.
  EXPECT_TRUE(map.FeasibleRegion(query).empty());
  EXPECT_FALSE(map.FeasibleRegion(geometry::RegionQuery{}).bounded);
}

// No geometric certificate on planted-feasible scenarios (a solution
// exists): ProveInfeasible proves nothing, and with its witnesses turned
// off the region finder still finds no robot's region empty (the planted
// position is in it).
void ExpectNoGeometricProof(std::uint64_t seed, int count, int max_robots, int max_obstacles) {
  int robots = 0;
  for (int i = 0; i < count; ++i) {
    const PlantedScenario p = GeneratePlanted(PlantedMix(seed, i, max_robots, max_obstacles));
    const Model model = BuildOrDie(p.scenario);
    const geometry::ObstacleMap map(model.polygons);
    const realize_internal::Proof proof = realize_internal::ProveInfeasible(model, map);
    EXPECT_FALSE(proof.proven()) << "scenario " << i << ": " << proof.reason << "\n" << p.yaml;
    EXPECT_FALSE(realize_internal::FindPacking(model)) << "scenario " << i;
    for (int r = 0; r < static_cast<int>(model.ids.size()); ++r, ++robots) {
      EXPECT_FALSE(realize_internal::FindEmptyRegion(model, map, r, /*witnesses=*/false))
          << "scenario " << i << " robot " << model.ids[r] << "\n" << p.yaml;
    }
  }
  std::cout << count << " planted scenarios, " << robots << " robots: no geometric proof\n";
}

TEST(PlantedGeometric, NoGeometricCertificateOnPlantedScenarios) {
  ExpectNoGeometricProof(24, 150, 20, 8);
}

TEST(PlantedGeometricLong, NoGeometricCertificateOnTwoThousandPlantedScenarios) {
  ExpectNoGeometricProof(25, 2000, 30, 10);
}

}  // namespace
}  // namespace mtmr
