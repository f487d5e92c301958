// The geometric certificates (realize/regions.h, realize/region_verifier.h):
// every single-robot case of the set of scenarios infeasible only through
// geometry (realize/geometric_cases.h) proven, each certificate kind on a
// case built for it, forged certificates rejected by the independent
// verifier, and no geometric proof on any planted-feasible scenario.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <random>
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
#include "realize/recheck.h"
#include "realize/region_verifier.h"
#include "realize/regions.h"

namespace mtmr {
namespace {

using realize_internal::Model;
using realize_internal::PackingCertificate;
using realize_internal::RegionCertificate;
using realize_internal::RegionPackingCertificate;
using realize_internal::SeparationCertificate;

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

// The table of docs/realize.md ("The set of scenarios infeasible through
// geometry"): every case of every kind proven by the certificate built for
// it, printed one row a kind.
TEST(GeometricCertificates, EveryCaseOfTheSetIsProvenByTheCertificateBuiltForIt) {
  std::cout << "| kind | cases | proven | certificate |\n|---|---:|---:|---|\n";
  for (int k = 0; k < kGeometricKindCount; ++k) {
    int proven = 0;
    std::string expected;
    for (int seed = 0; seed < kSeeds; ++seed) {
      const GeometricCase c = GenerateGeometricCase(static_cast<GeometricKind>(k), seed);
      expected = c.expected_certificate;
      const Realization r = Realize(c.scenario, ProofOnly(), nullptr);
      EXPECT_EQ(r.certificate, c.expected_certificate) << c.yaml << r;
      proven += r.status == RealizeStatus::kProvenInfeasible &&
                r.certificate == c.expected_certificate;
    }
    std::cout << "| " << GeometricKindName(static_cast<GeometricKind>(k)) << " | " << kSeeds
              << " | " << proven << " | " << expected << " |\n";
    EXPECT_EQ(proven, kSeeds);
  }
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

// Infeasible only through three robots together: the relay must see both
// monitors, which the wall keeps apart (by sight lines to their targets on
// even seeds, by ranges too short to reach the wall on odd ones).
TEST(GeometricCertificates, MonitorsAcrossASpanningWallAreProvenBySightSeparation) {
  for (int seed = 0; seed < kSeeds; ++seed) {
    const GeometricCase c = GenerateGeometricCase(GeometricKind::kMonitorsAcrossWall, seed);
    const Realization r = Realize(c.scenario, ProofOnly(), nullptr);
    EXPECT_EQ(r.status, RealizeStatus::kProvenInfeasible) << c.yaml << r;
    EXPECT_EQ(r.certificate, "sight_separation") << c.yaml << r;
    for (const std::string& name :
         {"r1/relay_sight", "v1/workspace", "v2/workspace", "v3/workspace"}) {
      EXPECT_TRUE(Names(r, name)) << name << " not named: " << r.reason << "\n" << c.yaml;
    }
    EXPECT_TRUE(Names(r, seed % 2 == 0 ? "m1/sight" : "m1/range")) << r.reason;
    EXPECT_TRUE(Names(r, seed % 2 == 0 ? "m2/sight" : "m2/range")) << r.reason;
    // No single robot is stuck: the old certificates prove nothing.
    const Model model = BuildOrDie(c.scenario);
    const geometry::ObstacleMap map(model.polygons);
    EXPECT_FALSE(realize_internal::ProveEmptyRegions(model, map).proven()) << c.yaml;
    const std::vector<SeparationCertificate> found =
        realize_internal::FindSightSeparation(model, map);
    ASSERT_FALSE(found.empty()) << c.yaml;
    EXPECT_FALSE(found[0].closed) << "the wall spans the workspace";
  }
}

TEST(GeometricCertificates, PocketPackingCasesAreProvenByRegionPackingNotDiskPacking) {
  for (int seed = 0; seed < kSeeds; ++seed) {
    const GeometricCase c = GenerateGeometricCase(GeometricKind::kPocketPacking, seed);
    const Model model = BuildOrDie(c.scenario);
    EXPECT_FALSE(realize_internal::FindPacking(model)) << "the range disk has room\n" << c.yaml;
    const Realization r = Realize(c.scenario, ProofOnly(), nullptr);
    EXPECT_EQ(r.status, RealizeStatus::kProvenInfeasible) << c.yaml << r;
    EXPECT_EQ(r.certificate, "region_packing") << c.yaml << r;
    for (const Robot& robot : c.scenario.robots) {
      EXPECT_TRUE(Names(r, robot.id + "/separation")) << r.reason;
      EXPECT_TRUE(Names(r, robot.id + "/clearance")) << r.reason;
    }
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

// The verified certificate of monitors_across_wall seed `seed`.
SeparationCertificate VerifiedSeparation(const Model& model, const geometry::ObstacleMap& map) {
  for (const SeparationCertificate& c : realize_internal::FindSightSeparation(model, map)) {
    if (realize_internal::VerifySightSeparation(model, c, nullptr)) return c;
  }
  ADD_FAILURE() << "no verified sight_separation";
  return {};
}

TEST(SeparationVerifier, RejectsForgedSightSeparationCertificates) {
  for (int seed : {0, 1}) {  // Sight forcings, range forcings.
    const GeometricCase c = GenerateGeometricCase(GeometricKind::kMonitorsAcrossWall, seed);
    const Model model = BuildOrDie(c.scenario);
    const geometry::ObstacleMap map(model.polygons);
    const SeparationCertificate good = VerifiedSeparation(model, map);
    ASSERT_EQ(good.chain.size(), 2u) << "v1 - v3 - v2";
    std::vector<std::pair<std::string, SeparationCertificate>> forged;
    SeparationCertificate f = good;
    f.second.side = f.first.side;
    forged.push_back({"both on one side", f});
    f = good;
    f.chain.pop_back();
    forged.push_back({"a chain that stops at the relay", f});
    f = good;
    std::swap(f.chain[0], f.chain[1]);
    forged.push_back({"a broken chain", f});
    f = good;
    for (Vec2& p : f.points) p.x += 5.0;  // Off the wall, into free space.
    forged.push_back({"the barrier moved off the wall", f});
    f = good;
    f.points.front().y = 0.5 * (model.workspace->min.y + model.workspace->max.y);
    forged.push_back({"an end inside the workspace", f});
    f = good;
    f.points.pop_back();
    f.obstacles.pop_back();
    forged.push_back({"a barrier that stops short", f});
    f = good;
    f.reference = model.workspace->max + Vec2{10.0, 10.0};
    forged.push_back({"a reference outside the workspace", f});
    f = good;
    f.first.robot = f.second.robot;
    forged.push_back({"the forcing on another robot", f});
    if (good.first.sight < 0) {
      f = good;
      f.first.region.constraints.clear();  // Only the workspace: it may go east.
      forged.push_back({"a region forcing without its range", f});
      f = good;
      // Its range 3 times longer reaches past the wall.
      Scenario loose = c.scenario;
      for (Task& t : loose.tasks) {
        if (t.id == "m1") t.range = *t.range * 3.0 + 20.0;
      }
      const Model far = BuildOrDie(loose);
      std::string why;
      EXPECT_FALSE(realize_internal::VerifySightSeparation(far, good, &why, 50000))
          << "a range that reaches past the wall";
    } else {
      f = good;
      f.first.sight = good.second.sight;
      forged.push_back({"the other monitor's sight line", f});
    }
    for (const auto& [what, certificate] : forged) {
      std::string why;
      EXPECT_FALSE(realize_internal::VerifySightSeparation(model, certificate, &why, 50000))
          << what << " (seed " << seed << ")";
      EXPECT_FALSE(why.empty()) << what;
    }
  }
}

// The wall with a door where the segment a-b crosses it (1.5 m of room
// above and below): v1 and v2 a step from their targets toward each other
// and v3 halfway between see each other through the door.  Feasible (the
// positions pass the exact re-check), so never proven, and the certificate
// of the wall without a door is rejected on it.
TEST(SeparationVerifier, TheWallWithADoorIsNeverProvenAndItsOldCertificateIsRejected) {
  for (int seed = 0; seed < 6; ++seed) {
    const GeometricCase c = GenerateGeometricCase(GeometricKind::kMonitorsAcrossWall, seed);
    const Model closed = BuildOrDie(c.scenario);
    const SeparationCertificate old =
        VerifiedSeparation(closed, geometry::ObstacleMap(closed.polygons));
    Scenario open = c.scenario;
    const std::vector<Vec2> wall = open.obstacles[0].polygon;  // (x1,-1) (x1+t,-1) (x2+t,h+1) (x2,h+1)
    const Vec2 a = *open.targets[0].position, b = *open.targets[1].position;
    const double west = std::min(wall[0].x, wall[3].x) - 0.1;
    const double east = std::max(wall[1].x, wall[2].x) + 0.1;
    auto y_at = [&](double x) { return a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x); };
    const double lo = std::min(y_at(west), y_at(east)) - 1.5;
    const double hi = std::max(y_at(west), y_at(east)) + 1.5;
    auto edge = [&](Vec2 p, Vec2 q, double y) {  // The point of edge p-q at height y.
      return p + ((y - p.y) / (q.y - p.y)) * (q - p);
    };
    Obstacle lower = open.obstacles[0], upper = open.obstacles[0];
    lower.id = "lower";
    lower.polygon = {wall[0], wall[1], edge(wall[1], wall[2], lo), edge(wall[0], wall[3], lo)};
    upper.id = "upper";
    upper.polygon = {edge(wall[0], wall[3], hi), edge(wall[1], wall[2], hi), wall[2], wall[3]};
    open.obstacles = {lower, upper};
    const Model model = BuildOrDie(open);
    const geometry::ObstacleMap map(model.polygons);
    const Vec2 toward = (1.0 / Norm(b - a)) * (b - a);
    std::vector<Vec2> positions = {a + 0.9 * toward, b - 0.9 * toward, 0.5 * (a + b)};
    for (const auto& checked : realize_internal::Recheck(model, map, positions)) {
      ASSERT_TRUE(checked.report.satisfied) << checked.report << "\n" << c.yaml;
    }
    EXPECT_FALSE(realize_internal::ProveInfeasible(model, map).proven()) << c.yaml;
    for (const SeparationCertificate& candidate : realize_internal::FindSightSeparation(model, map)) {
      EXPECT_FALSE(realize_internal::VerifySightSeparation(model, candidate, nullptr, 50000));
    }
    SeparationCertificate moved = old;
    moved.obstacles.assign(moved.obstacles.size(), 0);  // Its segments now in "lower".
    EXPECT_FALSE(realize_internal::VerifySightSeparation(model, moved, nullptr, 50000));
    moved.obstacles.assign(moved.obstacles.size(), 1);
    EXPECT_FALSE(realize_internal::VerifySightSeparation(model, moved, nullptr, 50000));
  }
}

// Random feasible scenes rich in barriers: 1-4 walls (thin rotated
// rectangles, some crossing the whole workspace, some overlapping), robots
// at random clear places, each monitoring a target nearby with a range
// that may reach across a wall, relays with sight lines between robots that
// see each other.  The positions pass the exact re-check, so no proof may
// exist: ProveInfeasible proves nothing and the verifier rejects every
// sight_separation candidate the finder proposes (there must be some).
TEST(SeparationVerifier, RandomFeasibleScenesWithWallsAreNeverProven) {
  std::mt19937_64 rng(2024);
  auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  int scenes = 0, candidates = 0;
  for (int trial = 0; trial < 400 && scenes < 150; ++trial) {
    std::ostringstream yaml;
    yaml << std::setprecision(17) << "workspace: {min: [0, 0], max: [40, 40]}\nobstacles:\n";
    std::vector<geometry::PolygonWithHoles> walls;
    const int wall_count = 1 + static_cast<int>(rng() % 4);
    for (int w = 0; w < wall_count; ++w) {
      const Vec2 c{uniform(5, 35), uniform(5, 35)};
      const double a = uniform(0, 3.14159), len = uniform(10, 60), t = uniform(0.5, 2.0);
      const Vec2 u{std::cos(a), std::sin(a)}, n{-u.y, u.x};
      geometry::Ring ring = {c - 0.5 * len * u - 0.5 * t * n, c + 0.5 * len * u - 0.5 * t * n,
                             c + 0.5 * len * u + 0.5 * t * n, c - 0.5 * len * u + 0.5 * t * n};
      walls.push_back({ring, {}});
      yaml << "  - {id: w" << w << ", polygon: [";
      for (int k = 0; k < 4; ++k) yaml << (k ? ", " : "") << "[" << ring[k].x << ", " << ring[k].y << "]";
      yaml << "]}\n";
    }
    const geometry::ObstacleMap walls_map(walls);
    const int robots = 3 + static_cast<int>(rng() % 4);
    std::vector<Vec2> at;
    while (static_cast<int>(at.size()) < robots) {
      const Vec2 p{uniform(1, 39), uniform(1, 39)};
      if (walls_map.SignedDistance(p, nullptr, nullptr) < 0.5) continue;
      bool apart = true;
      for (const Vec2& q : at) apart = apart && Norm(p - q) > 1.0;
      if (apart) at.push_back(p);
    }
    yaml << "robots:\n";
    for (int i = 0; i < robots; ++i) {
      yaml << "  - {id: v" << i << ", start: [" << uniform(1, 39) << ", " << uniform(1, 39)
           << "], radius: 0.3}\n";
    }
    yaml << "targets:\n";
    std::vector<std::string> tasks;
    for (int i = 0; i < robots; ++i) {
      Vec2 t = at[i] + uniform(1, 8) * Vec2{std::cos(uniform(0, 6.3)), std::sin(uniform(0, 6.3))};
      t = {std::clamp(t.x, 0.5, 39.5), std::clamp(t.y, 0.5, 39.5)};
      yaml << "  - {id: t" << i << ", position: [" << t.x << ", " << t.y << "]}\n";
      const bool sees = !walls_map.SegmentBlocked(at[i], t, nullptr) && rng() % 2 == 0;
      std::ostringstream task;
      task << std::setprecision(17) << "{id: m" << i << ", type: monitor, robot: v" << i
           << ", target: t" << i << ", range: " << Norm(at[i] - t) + uniform(0.1, 6.0)
           << ", line_of_sight: " << (sees ? "true" : "false") << "}";
      tasks.push_back(task.str());
    }
    int relays = 0;
    for (int j = 0; j < robots; ++j) {
      for (int i = 0; i < robots; ++i) {
        for (int k = i + 1; k < robots; ++k) {
          if (i == j || k == j || rng() % 3 != 0) continue;
          if (walls_map.SegmentBlocked(at[j], at[i], nullptr) ||
              walls_map.SegmentBlocked(at[j], at[k], nullptr)) {
            continue;
          }
          std::ostringstream task;
          task << std::setprecision(17) << "{id: r" << relays++ << ", type: relay, robot: v" << j
               << ", between: [v" << i << ", v" << k << "], range: "
               << std::max(Norm(at[j] - at[i]), Norm(at[j] - at[k])) + 1.0
               << ", line_of_sight: true}";
          tasks.push_back(task.str());
        }
      }
    }
    if (relays == 0) continue;
    yaml << "tasks:\n";
    for (const std::string& t : tasks) yaml << "  - " << t << "\n";
    const Model model = BuildOrDie(Parse(yaml.str()));
    const geometry::ObstacleMap map(model.polygons);
    bool feasible = true;
    for (const auto& checked : realize_internal::Recheck(model, map, at)) {
      feasible = feasible && checked.report.satisfied;
    }
    if (!feasible) continue;  // Two robots too close, a robot off the workspace.
    ++scenes;
    const realize_internal::Proof proof = realize_internal::ProveInfeasible(model, map);
    EXPECT_FALSE(proof.proven()) << proof.certificate << ": " << proof.reason << "\n" << yaml.str();
    for (const SeparationCertificate& c : realize_internal::FindSightSeparation(model, map)) {
      ++candidates;
      std::string why;
      EXPECT_FALSE(realize_internal::VerifySightSeparation(model, c, &why, 50000)) << yaml.str();
      EXPECT_NE(why.find("is not kept on its side"), std::string::npos) << why;
    }
  }
  std::cout << scenes << " feasible scenes with walls, " << candidates
            << " sight_separation candidates, all rejected\n";
  EXPECT_GE(scenes, 100);
  EXPECT_GT(candidates, 10);
}

// A closed barrier: the target in a walled room (four overlapping walls),
// one monitor sees it from inside, the relay between that monitor and one
// outside must see both.  With a door in the north wall there is none.
std::string RoomRelay(bool door) {
  std::string walls =
      "  - {id: south, polygon: [[-5, -5], [5, -5], [5, -4], [-5, -4]]}\n"
      "  - {id: east, polygon: [[4, -5], [5, -5], [5, 5], [4, 5]]}\n"
      "  - {id: west, polygon: [[-5, -5], [-4, -5], [-4, 5], [-5, 5]]}\n";
  walls += door ? "  - {id: north, polygon: [[-5, 4], [-1, 4], [-1, 5], [-5, 5]]}\n"
                  "  - {id: north2, polygon: [[1, 4], [5, 4], [5, 5], [1, 5]]}\n"
                : "  - {id: north, polygon: [[-5, 4], [5, 4], [5, 5], [-5, 5]]}\n";
  return "robots: [{id: v1, start: [0, 0], radius: 0.3}, {id: v2, start: [20, 0], radius: 0.3},\n"
         "         {id: v3, start: [0, 10], radius: 0.3}]\n"
         "targets: [{id: t1, position: [0, 0]}, {id: t2, position: [20, 0]}]\n"
         "obstacles:\n" + walls +
         "tasks:\n"
         "  - {id: m1, type: monitor, robot: v1, target: t1, range: 2, line_of_sight: true}\n"
         "  - {id: m2, type: monitor, robot: v2, target: t2, range: 2, line_of_sight: true}\n"
         "  - {id: r1, type: relay, robot: v3, between: [v1, v2], range: 40, line_of_sight: true}\n";
}

TEST(GeometricCertificates, ARoomOfOverlappingWallsIsAClosedBarrier) {
  const Realization r = Realize(Parse(RoomRelay(false)), ProofOnly(), nullptr);
  EXPECT_EQ(r.status, RealizeStatus::kProvenInfeasible) << r;
  EXPECT_EQ(r.certificate, "sight_separation") << r;
  EXPECT_TRUE(Names(r, "m1/sight") && Names(r, "m2/sight") && Names(r, "r1/relay_sight"))
      << r.reason;
  EXPECT_FALSE(Names(r, "v1/workspace")) << "no workspace: " << r.reason;
  const Model model = BuildOrDie(Parse(RoomRelay(false)));
  const geometry::ObstacleMap map(model.polygons);
  const SeparationCertificate c = VerifiedSeparation(model, map);
  EXPECT_TRUE(c.closed);
  // The same certificate on the room with a door: the north wall's pieces
  // do not overlap, so the barrier's segment through the door is rejected.
  const Model door = BuildOrDie(Parse(RoomRelay(true)));
  EXPECT_FALSE(realize_internal::VerifySightSeparation(door, c, nullptr));
  EXPECT_TRUE(Realize(Parse(RoomRelay(true)), RealizeOptions{}, nullptr)) << "v3 at the door";
}

// The pocket with as many robots as fit in one file along its axis, 2r
// apart: feasible (the positions pass the exact re-check), so never proven;
// the hull of their regions, offered unscreened, holds them and the bound
// fails.
TEST(RegionPackingVerifier, APocketFilledAsFarAsItFitsIsNeverProven) {
  int by_bound = 0;
  for (int seed = 0; seed < 6; ++seed) {
    const GeometricCase c = GenerateGeometricCase(GeometricKind::kPocketPacking, seed);
    Scenario fits = c.scenario;
    const std::vector<Vec2>& block = fits.obstacles[0].polygon;  // Pocket: vertices 4..7.
    const Vec2 bottom = 0.5 * (block[5] + block[6]);
    const Vec2 u = (1.0 / Norm(block[5] - block[4])) * (block[5] - block[4]);
    const double r = fits.robots[0].radius, range = *fits.tasks[0].range;
    const int k = 1 + static_cast<int>(std::floor(range / (2.0002 * r)));
    ASSERT_LT(k, static_cast<int>(fits.robots.size()));
    fits.robots.resize(k);
    fits.tasks.resize(k);
    const Model model = BuildOrDie(fits);
    const geometry::ObstacleMap map(model.polygons);
    std::vector<Vec2> positions;
    for (int j = 0; j < k; ++j) positions.push_back(bottom - (1.0001 * r + 2.0002 * r * j) * u);
    for (const auto& checked : realize_internal::Recheck(model, map, positions)) {
      ASSERT_TRUE(checked.report.satisfied) << checked.report << "\n" << c.yaml;
    }
    EXPECT_FALSE(realize_internal::ProveInfeasible(model, map).proven());
    const auto hull = realize_internal::FindRegionPacking(model, map, /*screen=*/false);
    ASSERT_TRUE(hull);
    std::string why;
    EXPECT_FALSE(realize_internal::VerifyRegionPacking(model, *hull, &why));
    by_bound += why == "they may fit";
  }
  EXPECT_EQ(by_bound, 6) << "containment holds, the bound fails";
}

TEST(RegionPackingVerifier, RejectsForgedRegionPackingCertificates) {
  const GeometricCase c = GenerateGeometricCase(GeometricKind::kPocketPacking, 0);
  const Model model = BuildOrDie(c.scenario);
  const geometry::ObstacleMap map(model.polygons);
  const std::optional<RegionPackingCertificate> found =
      realize_internal::FindRegionPacking(model, map);
  ASSERT_TRUE(found);
  ASSERT_TRUE(realize_internal::VerifyRegionPacking(model, *found, nullptr));
  RegionPackingCertificate f = *found;
  f.robots.pop_back();
  f.robots.pop_back();
  EXPECT_FALSE(realize_internal::VerifyRegionPacking(model, f, nullptr)) << "two fewer fit";
  f = *found;
  for (RegionCertificate& r : f.robots) r.clearance = false;
  EXPECT_FALSE(realize_internal::VerifyRegionPacking(model, f, nullptr, 50000))
      << "without clearance the disk is free";
  f = *found;
  // Shrunk by 40 % about its centre: the robots' regions stick out.
  Vec2 centre{0.0, 0.0};
  for (const Vec2& v : f.region) centre = centre + v;
  centre = (1.0 / f.region.size()) * centre;
  for (Vec2& v : f.region) v = centre + 0.6 * (v - centre);
  EXPECT_FALSE(realize_internal::VerifyRegionPacking(model, f, nullptr, 50000)) << "too small";
  f = *found;
  std::reverse(f.region.begin(), f.region.end());
  EXPECT_FALSE(realize_internal::VerifyRegionPacking(model, f, nullptr)) << "clockwise";
  f = *found;
  f.robots.push_back(f.robots[0]);
  EXPECT_FALSE(realize_internal::VerifyRegionPacking(model, f, nullptr)) << "a robot twice";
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
  int robots = 0, region_candidates = 0, separation_candidates = 0, unscreened = 0, may_fit = 0;
  for (int i = 0; i < count; ++i) {
    const PlantedScenario p = GeneratePlanted(PlantedMix(seed, i, max_robots, max_obstacles));
    const Model model = BuildOrDie(p.scenario);
    const geometry::ObstacleMap map(model.polygons);
    const realize_internal::Proof proof = realize_internal::ProveInfeasible(model, map);
    EXPECT_FALSE(proof.proven()) << "scenario " << i << ": " << proof.reason << "\n" << p.yaml;
    EXPECT_FALSE(realize_internal::FindPacking(model)) << "scenario " << i;
    // The finders of the certificates over several robots may propose;
    // the verifier must accept none.
    if (const auto region = realize_internal::FindRegionPacking(model, map)) {
      ++region_candidates;
      EXPECT_FALSE(realize_internal::VerifyRegionPacking(model, *region, nullptr))
          << "scenario " << i << "\n" << p.yaml;
    }
    // Unscreened (no gate, no bound): the hull of the first group's
    // regions, which holds the planted positions, so the bound must fail.
    if (const auto hull = realize_internal::FindRegionPacking(model, map, /*screen=*/false)) {
      ++unscreened;
      std::string why;
      EXPECT_FALSE(realize_internal::VerifyRegionPacking(model, *hull, &why, 20000))
          << "scenario " << i << "\n" << p.yaml;
      may_fit += why == "they may fit";
    }
    for (const SeparationCertificate& c : realize_internal::FindSightSeparation(model, map)) {
      ++separation_candidates;
      EXPECT_FALSE(realize_internal::VerifySightSeparation(model, c, nullptr))
          << "scenario " << i << "\n" << p.yaml;
    }
    for (int r = 0; r < static_cast<int>(model.ids.size()); ++r, ++robots) {
      EXPECT_FALSE(realize_internal::FindEmptyRegion(model, map, r, /*witnesses=*/false))
          << "scenario " << i << " robot " << model.ids[r] << "\n" << p.yaml;
    }
  }
  std::cout << count << " planted scenarios, " << robots << " robots: no geometric proof ("
            << region_candidates << " region_packing and " << separation_candidates
            << " sight_separation candidates rejected; " << unscreened
            << " unscreened region_packing hulls rejected, " << may_fit
            << " of them by the bound after containment held)\n";
}

TEST(PlantedGeometric, NoGeometricCertificateOnPlantedScenarios) {
  ExpectNoGeometricProof(24, 150, 20, 8);
}

TEST(PlantedGeometricLong, NoGeometricCertificateOnTwoThousandPlantedScenarios) {
  ExpectNoGeometricProof(25, 2000, 30, 10);
}

}  // namespace
}  // namespace mtmr
