// Tests of the numeric stage (include/mtmr/realize.h) and its SVG picture.
#include "mtmr/realize.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "apps/realize_command.h"
#include "mtmr/check.h"
#include "mtmr/scenario.h"
#include "realize/planted.h"
#include "render/svg.h"

namespace mtmr {
namespace {

// Hand-built scenarios, expanded the way the loader expands typed tasks.
class Builder {
 public:
  Builder() {
    scenario_.file = "<test>";
    scenario_.domain = BuiltinUavDomain();
  }
  Builder& Robot(const std::string& id, std::optional<Vec2> start,
                 double radius = 0.5) {
    mtmr::Robot r;
    r.id = id;
    r.start = start;
    r.radius = radius;
    scenario_.robots.push_back(r);
    return *this;
  }
  Builder& Target(const std::string& id, Vec2 position) {
    mtmr::Target t;
    t.id = id;
    t.position = position;
    scenario_.targets.push_back(t);
    return *this;
  }
  Builder& Box(const std::string& id, Vec2 lo, Vec2 hi,
               std::vector<std::vector<Vec2>> holes = {}) {
    Obstacle o;
    o.id = id;
    o.polygon = {lo, {hi.x, lo.y}, hi, {lo.x, hi.y}};
    o.holes = std::move(holes);
    scenario_.obstacles.push_back(o);
    return *this;
  }
  Builder& Workspace(Vec2 lo, Vec2 hi) {
    scenario_.workspace = mtmr::Workspace{lo, hi};
    return *this;
  }
  Builder& Monitor(const std::string& id, const std::string& robot,
                   const std::string& target, std::optional<double> range,
                   bool line_of_sight = true) {
    Task t = Typed(id, TaskType::kMonitor);
    t.robots = {robot};
    t.target = target;
    t.range = range;
    t.line_of_sight = line_of_sight;
    t.constraints = {C("G(" + target + ")"), C("R(" + robot + ", " + target + ")")};
    scenario_.tasks.push_back(t);
    return *this;
  }
  Builder& Centroid(const std::string& id, const std::vector<std::string>& robots,
                    const std::string& at_entity, std::optional<Vec2> at_point,
                    std::optional<double> tolerance) {
    Task t = Typed(id, TaskType::kCentroid);
    t.robots = robots;
    t.at_entity = at_entity;
    t.at_point = at_point;
    t.tolerance = tolerance;
    std::string args;
    for (const std::string& r : robots) args += (args.empty() ? "" : ", ") + r;
    t.constraints = {C((robots.size() == 2 ? "C2(" : "C3(") + args + ")")};
    scenario_.tasks.push_back(t);
    return *this;
  }
  Builder& Relay(const std::string& id, const std::string& relay,
                 const std::string& a, const std::string& b, double range) {
    Task t = Typed(id, TaskType::kRelay);
    t.robots = {relay};
    t.between = {a, b};
    t.range = range;
    t.constraints = {C("M(" + a + ", " + b + ", " + relay + ")")};
    scenario_.tasks.push_back(t);
    return *this;
  }
  Builder& Raw(const std::string& id, const std::string& instance,
               std::optional<Vec2> value) {
    Task t = Typed(id, TaskType::kRaw);
    Constraint c = C(instance);
    c.value = value;
    t.constraints = {c};
    scenario_.tasks.push_back(t);
    return *this;
  }
  const Scenario& scenario() const { return scenario_; }
  Scenario& mutable_scenario() { return scenario_; }

 private:
  Task Typed(const std::string& id, TaskType type) {
    Task t;
    t.id = id;
    t.type = type;
    t.location = {"<test>", static_cast<int>(scenario_.tasks.size()) + 1, 3};
    return t;
  }
  static Constraint C(const std::string& text) {
    Constraint c;
    std::string error;
    std::optional<Instance> instance = Instance::Parse(text, &error);
    EXPECT_TRUE(instance.has_value()) << text << ": " << error;
    if (instance) c.instance = *instance;
    return c;
  }
  Scenario scenario_;
};

const ConstraintReport* Find(const Realization& r, const std::string& task,
                             const std::string& kind, int nth = 0) {
  for (const ConstraintReport& c : r.constraints) {
    if (c.task == task && c.kind == kind && nth-- == 0) return &c;
  }
  return nullptr;
}

bool AllSatisfied(const Realization& r) {
  return std::all_of(r.constraints.begin(), r.constraints.end(),
                     [](const ConstraintReport& c) { return c.satisfied; });
}

TEST(Realize, RealizesFig1CentroidOverBaseWhileOneRobotMonitors) {
  Builder b;
  b.Workspace({0, 0}, {200, 200})
      .Robot("v1", Vec2{10, 20})
      .Robot("v2", Vec2{20, 10})
      .Robot("v3", Vec2{15, 30})
      .Target("base", {50, 50})
      .Target("t1", {70, 50})
      .Box("wall", {60, 40}, {64, 60})
      .Centroid("c1", {"v1", "v2", "v3"}, "base", std::nullopt, 0.1)
      .Monitor("m1", "v1", "t1", 8.0);
  RealizeSummary summary;
  const Realization r = Realize(b.scenario(), RealizeOptions{}, &summary);
  ASSERT_TRUE(r) << r << summary.BriefReport();
  EXPECT_TRUE(AllSatisfied(r));
  EXPECT_EQ(r.symbolic, Verdict::kCompatible);
  EXPECT_EQ(r.cross_check, CrossCheck::kCompatibleRealized);
  const Vec2 v1 = r.positions.at("v1");
  EXPECT_LE(Norm(v1 - Vec2{70, 50}), 8.0 + 1e-6);
  EXPECT_GT(v1.x, 64.0);  // On the target's side of the wall.
  const Vec2 mean = (1.0 / 3) * (r.positions.at("v1") + r.positions.at("v2") +
                                 r.positions.at("v3"));
  EXPECT_LE(Norm(mean - Vec2{50, 50}), 0.1 + 1e-6);
  ASSERT_NE(Find(r, "c1", "centroid"), nullptr);
  EXPECT_GE(Find(r, "c1", "centroid")->margin, 0.0);
}

TEST(Realize, MovesAroundWallToSeeHiddenTarget) {
  Builder b;
  b.Robot("v1", Vec2{0, 0}).Target("t1", {10, 0}).Box("wall", {4, -5}, {6, 5});
  b.Monitor("m1", "v1", "t1", 20.0);
  const Realization r = Realize(b.scenario(), RealizeOptions{}, nullptr);
  ASSERT_TRUE(r) << r;
  const ConstraintReport* sight = Find(r, "m1", "sight");
  ASSERT_NE(sight, nullptr);
  EXPECT_TRUE(sight->satisfied);
  EXPECT_GE(sight->margin, 0.0);
  EXPECT_NE(r.positions.at("v1"), (Vec2{0, 0}));
  EXPECT_TRUE(Find(r, "", "clearance")->satisfied);
}

TEST(Realize, RelayBridgesEndsFurtherApartThanOneRangeButWithinTwo) {
  Builder b;
  b.Robot("v1", Vec2{0, 10}).Target("a", {0, 0}).Target("b", {30, 0});
  b.Relay("r1", "v1", "a", "b", 20.0);
  const Realization r = Realize(b.scenario(), RealizeOptions{}, nullptr);
  ASSERT_TRUE(r) << r;
  const Vec2 p = r.positions.at("v1");
  EXPECT_LE(Norm(p - Vec2{0, 0}), 20.0);
  EXPECT_LE(Norm(p - Vec2{30, 0}), 20.0);
  EXPECT_NE(Find(r, "r1", "relay_range", 1), nullptr);
  EXPECT_NE(Find(r, "r1", "relay_sight", 1), nullptr);
}

TEST(Realize, RelayBetweenRobotsMovesAllThree) {
  Builder b;
  b.Robot("v1", Vec2{0, 0}).Robot("v2", Vec2{50, 0}).Robot("v3", Vec2{25, 30});
  b.Relay("r1", "v3", "v1", "v2", 15.0);
  const Realization r = Realize(b.scenario(), RealizeOptions{}, nullptr);
  ASSERT_TRUE(r) << r;
  EXPECT_LE(Norm(r.positions.at("v3") - r.positions.at("v1")), 15.0);
  EXPECT_LE(Norm(r.positions.at("v3") - r.positions.at("v2")), 15.0);
}

TEST(Realize, TwoTargetsTooFarApartForOneRobotAreProvenInfeasible) {
  Builder b;
  b.Robot("v1", Vec2{0, 0}).Target("t1", {0, 0}).Target("t2", {100, 0});
  b.Monitor("m1", "v1", "t1", 5.0).Monitor("m2", "v1", "t2", 5.0);
  const Realization r = Realize(b.scenario(), RealizeOptions{}, nullptr);
  EXPECT_FALSE(r);
  EXPECT_EQ(r.status, RealizeStatus::kProvenInfeasible);
  EXPECT_EQ(r.certificate, "disjoint_range_disks");
  EXPECT_NE(r.reason.find("m1"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("m2"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("100"), std::string::npos) << r.reason;
  EXPECT_EQ(r.cross_check, CrossCheck::kIncompatibleNotRealized);
  EXPECT_FALSE(r.ViolatedConstraints().empty());
}

TEST(Realize, OneRobotMonitorsTwoCloseTargetsDespiteSymbolicConflict) {
  Builder b;
  b.Robot("v1", Vec2{-10, 0}).Target("t1", {0, 0}).Target("t2", {3, 0});
  b.Monitor("m1", "v1", "t1", 5.0).Monitor("m2", "v1", "t2", 5.0);
  const Realization r = Realize(b.scenario(), RealizeOptions{}, nullptr);
  ASSERT_TRUE(r) << r;
  EXPECT_EQ(r.symbolic, Verdict::kIncompatible);
  EXPECT_EQ(r.cross_check, CrossCheck::kSlackSynergy);
  EXPECT_NE(r.cross_check_detail.find("slack"), std::string::npos);
}

// The target sits in a 2 m x 2 m room with no door; the robot is 3 m wide.
Builder TooWideForTheRoom() {
  Builder b;
  b.Robot("v1", Vec2{-5, 10}, 1.5).Target("t1", {10, 10});
  b.Box("house", {0, 0}, {20, 20}, {{{9, 9}, {11, 9}, {11, 11}, {9, 11}}});
  b.Monitor("m1", "v1", "t1", 30.0);
  return b;
}

TEST(Realize, RobotTooWideForTheOnlyPlaceThatSeesItsTargetIsProvenByItsEmptyRegion) {
  const Realization r = Realize(TooWideForTheRoom().scenario(), RealizeOptions{}, nullptr);
  EXPECT_EQ(r.status, RealizeStatus::kProvenInfeasible) << r;
  EXPECT_EQ(r.certificate, "empty_region");
  EXPECT_EQ(r.certificate_constraints,
            (std::vector<std::string>{"m1/range", "m1/sight", "v1/clearance"}));
  EXPECT_EQ(r.cross_check, CrossCheck::kEnvironmentBlocks);
}

// v1 and v2 watch targets on either side of a wall across the workspace;
// v3 must see both: no positions exist, and though each robot alone has room
// the wall keeps v1 and v2 on its two sides (sight_separation).
Builder ThreeRobotsAcrossAWall() {
  Builder b;
  b.Workspace({0, 0}, {20, 20});
  b.Robot("v1", Vec2{2, 10}, 0.3).Robot("v2", Vec2{18, 10}, 0.3).Robot("v3", Vec2{10, 3}, 0.3);
  b.Target("a", {3, 10}).Target("b", {17, 10});
  b.Box("wall", {9, -1}, {11, 21});
  b.Monitor("m1", "v1", "a", 2.0).Monitor("m2", "v2", "b", 2.0);
  b.Relay("r1", "v3", "v1", "v2", 40.0);
  return b;
}

// Eight robots 1 m wide within 1.05 m of one target: 8 points in a disk of
// radius R are at most 2 sin(pi / 7) R = 0.91 m apart (Fejes Toth), so they
// do not fit, but neither the tabulated bound (up to 7) nor the area bound
// shows it: no certificate of ours covers it.
Builder EightRobotsInADisk() {
  Builder b;
  b.Workspace({0, 0}, {20, 20});
  b.Target("t", {10, 10});
  for (int i = 0; i < 8; ++i) {
    const std::string id = "v" + std::to_string(i + 1);
    b.Robot(id, Vec2{2.0 + 2.0 * i, 2.0}, 0.5);
    b.Monitor("m" + std::to_string(i + 1), id, "t", 1.05, false);
  }
  return b;
}

TEST(Realize, InfeasibleOnlyThroughThreeRobotsTogetherIsProvenBySightSeparation) {
  const Realization r = Realize(ThreeRobotsAcrossAWall().scenario(), RealizeOptions{}, nullptr);
  EXPECT_EQ(r.status, RealizeStatus::kProvenInfeasible) << r;
  EXPECT_EQ(r.certificate, "sight_separation");
  EXPECT_EQ(r.certificate_constraints,
            (std::vector<std::string>{"m1/sight", "r1/relay_sight", "m2/sight",
                                      "v1/workspace", "v3/workspace", "v2/workspace"}));
  EXPECT_EQ(r.cross_check, CrossCheck::kEnvironmentBlocks);
}

TEST(Realize, InfeasibleBeyondOurCertificatesIsNotFoundWithoutProof) {
  // Not found, and the cross-check does not claim that the environment
  // blocks it.
  RealizeSummary summary;
  const Realization r = Realize(EightRobotsInADisk().scenario(), RealizeOptions{}, &summary);
  EXPECT_FALSE(r) << r;
  EXPECT_EQ(r.status, RealizeStatus::kNotFound);
  EXPECT_EQ(r.certificate, "");
  EXPECT_EQ(r.cross_check, CrossCheck::kCompatibleNotRealized);
  EXPECT_NE(r.cross_check_detail.find("no proof"), std::string::npos);
  const std::vector<std::string> violated = r.ViolatedConstraints();
  EXPECT_FALSE(violated.empty());
  EXPECT_NE(r.cross_check_detail.find(violated[0]), std::string::npos);
  EXPECT_NE(r.reason.find("violated"), std::string::npos);
}

TEST(Realize, SameRobotNarrowEnoughEntersTheRoom) {
  Builder b;
  b.Robot("v1", Vec2{-5, 10}, 0.5).Target("t1", {10, 10});
  b.Box("house", {0, 0}, {20, 20}, {{{9, 9}, {11, 9}, {11, 11}, {9, 11}}});
  b.Monitor("m1", "v1", "t1", 30.0);
  RealizeSummary summary;
  const Realization r = Realize(b.scenario(), RealizeOptions{}, &summary);
  ASSERT_TRUE(r) << r;
  EXPECT_EQ(summary.starts_tried, 2);  // The first start is stuck outside.
  const Vec2 p = r.positions.at("v1");
  EXPECT_NEAR(p.x, 10.0, 0.5 + 1e-6);
  EXPECT_NEAR(p.y, 10.0, 0.5 + 1e-6);
}

TEST(Realize, MonitorWithoutRangeIsInvalidInputAtTheTask) {
  Builder b;
  b.Robot("v1", Vec2{0, 0}).Target("t1", {1, 0});
  b.Monitor("m1", "v1", "t1", std::nullopt);
  const Realization r = Realize(b.scenario(), RealizeOptions{}, nullptr);
  EXPECT_FALSE(r);
  EXPECT_EQ(r.status, RealizeStatus::kInvalidInput);
  EXPECT_EQ(r.error.location.line, 1);
  EXPECT_NE(r.error.ToString().find("<test>:1:3"), std::string::npos)
      << r.error.ToString();
  EXPECT_NE(r.error.message.find("range"), std::string::npos);
  EXPECT_EQ(r.positions.at("v1"), (Vec2{0, 0}));
}

TEST(Realize, InvalidOptionsAreRejected) {
  RealizeOptions options;
  std::string error;
  EXPECT_TRUE(options.IsValid(&error));
  options.max_starts = -1;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_NE(error.find("max_starts"), std::string::npos);
  options.max_starts = 0;  // No count: until time_limit.
  EXPECT_TRUE(options.IsValid(&error));
  options.time_limit = 0.0;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_NE(error.find("time_limit"), std::string::npos);
  Builder b;
  b.Robot("v1", Vec2{0, 0});
  EXPECT_EQ(Realize(b.scenario(), options, nullptr).status,
            RealizeStatus::kInvalidInput);
}

TEST(Realize, KeepsRobotsApartAndInsideTheWorkspace) {
  Builder b;
  b.Workspace({0, 0}, {10, 10});
  b.Robot("v1", Vec2{5, 5}).Robot("v2", Vec2{5, 5}).Robot("v3", Vec2{5.2, 5});
  b.Robot("v4", Vec2{-3, 12});
  const Realization r = Realize(b.scenario(), RealizeOptions{}, nullptr);
  ASSERT_TRUE(r) << r;
  const Vec2 p1 = r.positions.at("v1"), p2 = r.positions.at("v2");
  EXPECT_GE(Norm(p1 - p2), 1.0 - 1e-9);
  const Vec2 p4 = r.positions.at("v4");
  EXPECT_GE(p4.x, 0.5 - 1e-9);
  EXPECT_LE(p4.y, 9.5 + 1e-9);
  int separations = 0;
  for (const ConstraintReport& c : r.constraints) separations += c.kind == "separation";
  EXPECT_EQ(separations, 4);
}

TEST(Realize, RobotWithoutStartBeginsAtTheWorkspaceCentre) {
  Builder b;
  b.Workspace({0, 0}, {20, 10}).Robot("v1", std::nullopt);
  const Realization r = Realize(b.scenario(), RealizeOptions{}, nullptr);
  ASSERT_TRUE(r) << r;
  EXPECT_EQ(r.positions.at("v1"), (Vec2{10, 5}));
}

TEST(Realize, CentroidOfFixedMembersOffItsPointIsProvenInfeasible) {
  Builder b;
  b.Robot("v1", Vec2{0, 0}).Target("t1", {0, 0}).Target("t2", {4, 0});
  b.Centroid("c1", {"t1", "t2"}, "", Vec2{0, 5}, 0.1);
  const Realization r = Realize(b.scenario(), RealizeOptions{}, nullptr);
  EXPECT_EQ(r.status, RealizeStatus::kProvenInfeasible) << r;
  EXPECT_NE(r.reason.find("c1"), std::string::npos);
}

TEST(Realize, InconsistentValuesAreProvenInfeasible) {
  Builder b;
  b.Robot("v1", Vec2{0, 0}, 0.0).Target("t1", {0, 0});
  b.Raw("x1", "G(v1)", Vec2{1, 0}).Raw("x2", "R(v1, t1)", Vec2{5, 5});
  const Realization r = Realize(b.scenario(), RealizeOptions{}, nullptr);
  EXPECT_EQ(r.status, RealizeStatus::kProvenInfeasible) << r;
  EXPECT_NE(r.reason.find("x1"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("x2"), std::string::npos) << r.reason;
}

TEST(Realize, TargetInsideAnObstacleCannotBeSeen) {
  Builder b;
  b.Robot("v1", Vec2{-5, 0}).Target("t1", {2, 2}).Box("rock", {0, 0}, {4, 4});
  b.Monitor("m1", "v1", "t1", 10.0);
  const Realization r = Realize(b.scenario(), RealizeOptions{}, nullptr);
  EXPECT_EQ(r.status, RealizeStatus::kProvenInfeasible) << r;
  EXPECT_NE(r.reason.find("rock"), std::string::npos) << r.reason;
}

TEST(Realize, PrefersSmallMovement) {
  // Already within range and in sight: the robot stays (nearly) put.
  Builder b;
  b.Robot("v1", Vec2{3, 0}).Target("t1", {0, 0});
  b.Monitor("m1", "v1", "t1", 5.0);
  const Realization r = Realize(b.scenario(), RealizeOptions{}, nullptr);
  ASSERT_TRUE(r);
  EXPECT_LE(Norm(r.positions.at("v1") - Vec2{3, 0}), 1e-9);
  // Out of range: it moves to about the range boundary, not further.
  Builder far;
  far.Robot("v1", Vec2{30, 0}).Target("t1", {0, 0});
  far.Monitor("m1", "v1", "t1", 5.0);
  const Realization f = Realize(far.scenario(), RealizeOptions{}, nullptr);
  ASSERT_TRUE(f);
  EXPECT_NEAR(f.positions.at("v1").x, 5.0, 0.05);
  EXPECT_NEAR(f.positions.at("v1").y, 0.0, 1e-6);
}

TEST(Realize, SameInputsGiveSameOutput) {
  Builder b;
  b.Workspace({0, 0}, {100, 100});
  for (int i = 0; i < 8; ++i) {
    b.Robot("v" + std::to_string(i), Vec2{10.0 + 3 * i, 10.0 + (i % 3)});
  }
  b.Target("t1", {60, 60}).Target("t2", {80, 20}).Box("wall", {40, 30}, {45, 70});
  b.Monitor("m1", "v0", "t1", 6.0).Monitor("m2", "v1", "t2", 6.0);
  b.Centroid("c1", {"v2", "v3", "v4"}, "t1", std::nullopt, 0.5);
  b.Relay("r1", "v5", "v0", "v1", 40.0);
  const Realization first = Realize(b.scenario(), RealizeOptions{}, nullptr);
  const Realization second = Realize(b.scenario(), RealizeOptions{}, nullptr);
  EXPECT_EQ(first, second);
  std::ostringstream a, c;
  a << first;
  c << second;
  EXPECT_EQ(a.str(), c.str());
  EXPECT_EQ(RenderSvg(b.scenario(), first), RenderSvg(b.scenario(), second));
}

TEST(Realize, WarmStartResolvesAfterTargetsMove) {
  Builder b;
  b.Robot("v1", Vec2{0, 0}).Robot("v2", Vec2{5, 0}).Target("t1", {10, 10});
  b.Box("wall", {4, 4}, {6, 12});
  b.Monitor("m1", "v1", "t1", 4.0).Monitor("m2", "v2", "t1", 4.0);
  const Realization first = Realize(b.scenario(), RealizeOptions{}, nullptr);
  ASSERT_TRUE(first) << first;
  b.mutable_scenario().targets[0].position = Vec2{10.5, 10.2};
  RealizeSummary summary;
  const Realization second =
      Realize(b.scenario(), RealizeOptions{}, first, &summary);
  ASSERT_TRUE(second) << second;
  EXPECT_EQ(summary.starts_tried, 1);
  EXPECT_LE(Norm(second.positions.at("v1") - first.positions.at("v1")), 2.0);
}

// A robot behind a long wall from where it must watch (issue 24): the
// planner's guess on the far side already watches the target.
Builder FarSideOfAWall() {
  Builder b;
  b.Robot("v1", Vec2{0, 0}).Target("t1", {20, 0});
  b.Box("wall", {8, -30}, {10, 30});
  b.Monitor("m1", "v1", "t1", 5.0);
  return b;
}

TEST(Realize, WarmStartThatAlreadyHoldsIsReturnedUnchangedWithoutIterations) {
  const Builder b = FarSideOfAWall();
  RealizeOptions options;
  options.movement_weight = 1.0;  // Strong pull to the start: it must not matter.
  options.initial_positions = {{"v1", Vec2{17, 2}}};
  RealizeSummary summary;
  const Realization r = Realize(b.scenario(), options, &summary);
  ASSERT_TRUE(r) << r;
  EXPECT_EQ(r.positions.at("v1"), (Vec2{17, 2}));
  EXPECT_EQ(summary.iterations, 0);
  EXPECT_EQ(summary.solves, 0);
  EXPECT_EQ(summary.starts_tried, 0);
  EXPECT_EQ(summary.warm_start, "accepted as is");
  EXPECT_NE(summary.BriefReport().find("warm start accepted as is"), std::string::npos);
  // Without a warm start there is none to report.
  RealizeSummary cold;
  Realize(b.scenario(), RealizeOptions{}, &cold);
  EXPECT_EQ(cold.warm_start, "");
}

TEST(Realize, FeasiblePlantedGuessFarFromTheStartsIsNotPulledBackToThem) {
  // The issue's bug: with the movement term the solve from a feasible guess
  // went back toward the starts (and could end not_found).  Every planted
  // solution, given as the guess, is the answer as it is.
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const PlantedScenario p = GeneratePlanted({/*robots=*/24, /*obstacles=*/6, seed});
    for (double weight : {1e-3, 1.0}) {
      RealizeOptions options;
      options.movement_weight = weight;
      options.symbolic_cross_check = false;
      options.initial_positions = p.positions;
      RealizeSummary summary;
      const Realization r = Realize(p.scenario, options, &summary);
      ASSERT_TRUE(r) << "seed " << seed << "\n" << r;
      EXPECT_EQ(r.positions, p.positions) << "seed " << seed;
      EXPECT_EQ(summary.iterations, 0) << "seed " << seed;
      EXPECT_EQ(summary.warm_start, "accepted as is") << "seed " << seed;
    }
  }
}

TEST(Realize, WarmStartFromAPreviousRealizationFollowsTheSameRule) {
  const Builder b = FarSideOfAWall();
  RealizeOptions options;
  options.movement_weight = 1.0;
  Realization previous;
  previous.positions = {{"v1", Vec2{17, 2}}};
  RealizeSummary summary;
  const Realization r = Realize(b.scenario(), options, previous, &summary);
  ASSERT_TRUE(r) << r;
  EXPECT_EQ(r.positions.at("v1"), (Vec2{17, 2}));
  EXPECT_EQ(summary.iterations, 0);
  EXPECT_EQ(summary.warm_start, "accepted as is");
  // A previous answer that no longer holds (the target moved) is repaired
  // from where it was, not from the start behind the wall.
  Builder moved = FarSideOfAWall();
  moved.mutable_scenario().targets[0].position = Vec2{22, 1};  // 5.10 m away.
  const Realization again = Realize(moved.scenario(), options, r, &summary);
  ASSERT_TRUE(again) << again;
  EXPECT_EQ(summary.warm_start, "repaired");
  EXPECT_LE(Norm(again.positions.at("v1") - Vec2{17, 2}), 0.3) << again;
}

TEST(Realize, NearlyFeasibleWarmStartIsRepairedNearTheGuess) {
  // The guess misses the range by about 6 cm; the repair moves it onto the
  // range circle next to the guess (about 7 cm), although the start, which
  // the movement term measures from, is behind the wall 16 m away.
  const Builder b = FarSideOfAWall();
  RealizeOptions options;
  options.initial_positions = {{"v1", Vec2{16, 3.1}}};
  RealizeSummary summary;
  const Realization r = Realize(b.scenario(), options, &summary);
  ASSERT_TRUE(r) << r;
  EXPECT_EQ(summary.warm_start, "repaired");
  EXPECT_EQ(summary.starts_tried, 1);
  EXPECT_GT(summary.iterations, 0);
  EXPECT_LE(Norm(r.positions.at("v1") - Vec2{16, 3.1}), 0.2) << r;
  EXPECT_LE(Norm(r.positions.at("v1") - Vec2{20, 0}), 5.0);
}

TEST(Realize, PlantedAnswerAfterOneTargetMovedIsRepairedOrKept) {
  int realized = 0, repaired = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    PlantedScenario p = GeneratePlanted({/*robots=*/24, /*obstacles=*/6, seed});
    ASSERT_FALSE(p.scenario.targets.empty());
    Vec2& target = *p.scenario.targets[0].position;
    target = target + Vec2{1.0, 0.0};
    RealizeOptions options;
    options.symbolic_cross_check = false;
    options.initial_positions = p.positions;
    RealizeSummary summary;
    const Realization r = Realize(p.scenario, options, &summary);
    if (!r.realized()) continue;  // The move may have made it infeasible.
    ++realized;
    EXPECT_NE(summary.warm_start, "abandoned") << "seed " << seed;
    EXPECT_EQ(summary.starts_tried, summary.warm_start == "repaired" ? 1 : 0);
    repaired += summary.warm_start == "repaired";
  }
  EXPECT_GE(realized, 3);
  EXPECT_GE(repaired, 1);  // Not only moves that every answer survives.
}

TEST(Realize, WarmRepairAfterAnAddedTaskMovesOnlyTheRobotsNearIt) {
  // Issue 24: a small change costs a small repair.  A monitor task of a new
  // target 4.5 m from one robot's answer (range 4) is added to a 50-robot
  // planted scenario: the local repair moves that robot and those sharing a
  // task with it; every other robot keeps its previous position bit for bit.
  const PlantedScenario p = GeneratePlanted({/*robots=*/50, /*obstacles=*/8, /*seed=*/3});
  RealizeOptions options;
  options.symbolic_cross_check = false;
  const Realization previous = Realize(p.scenario, options, nullptr);
  ASSERT_TRUE(previous) << previous;
  const std::string robot = p.scenario.robots.front().id;
  Builder b;
  b.mutable_scenario() = p.scenario;
  b.Target("t_added", previous.positions.at(robot) + Vec2{4.5, 0.0});
  b.Monitor("k_added", robot, "t_added", 4.0, /*line_of_sight=*/false);
  RealizeSummary summary;
  const Realization r = Realize(b.scenario(), options, previous, &summary);
  ASSERT_TRUE(r) << r;
  EXPECT_EQ(summary.warm_start, "repaired");
  EXPECT_EQ(summary.starts_tried, 1);
  std::vector<std::string> near = {robot};
  for (const Task& task : p.scenario.tasks) {
    std::vector<std::string> ids = task.robots;
    ids.insert(ids.end(), task.between.begin(), task.between.end());
    ids.push_back(task.target);
    ids.push_back(task.at_entity);
    if (std::find(ids.begin(), ids.end(), robot) != ids.end()) {
      near.insert(near.end(), ids.begin(), ids.end());
    }
  }
  int kept = 0;
  for (const auto& [id, position] : r.positions) {
    if (std::find(near.begin(), near.end(), id) != near.end()) continue;
    EXPECT_EQ(position, previous.positions.at(id)) << id;
    ++kept;
  }
  EXPECT_GE(kept, 40);
  EXPECT_GT(Norm(r.positions.at(robot) - previous.positions.at(robot)), 0.4) << r;
}

TEST(Realize, WarmStartThatCannotBeRepairedIsAbandonedForTheColdStarts) {
  // The guess is in range but shut in a walled room: no local repair sees
  // out.  The cold start, outside, is realized.
  Builder b;
  b.Robot("v1", Vec2{30, 0}).Target("t1", {12, 0});
  b.Box("ring", {-10, -10}, {10, 10}, {{{-5, -5}, {5, -5}, {5, 5}, {-5, 5}}});
  b.Monitor("m1", "v1", "t1", 15.0);
  RealizeOptions options;
  options.initial_positions = {{"v1", Vec2{0, 0}}};
  RealizeSummary summary;
  const Realization r = Realize(b.scenario(), options, &summary);
  ASSERT_TRUE(r) << r;
  EXPECT_EQ(summary.warm_start, "abandoned");
  EXPECT_GE(summary.starts_tried, 2);
  EXPECT_GT(r.positions.at("v1").x, 10.0) << r;
}

TEST(Realize, WarmStartThatDoesNotHoldIsOnlyTheFirstIterate) {
  // hold_warm_start = false (the simulation's way): the feasible guess is
  // where the first start begins, and its movement phase pulls it toward the
  // start behind the wall, as a cold start's would.
  const Builder b = FarSideOfAWall();
  RealizeOptions options;
  options.movement_weight = 1.0;
  options.hold_warm_start = false;
  options.initial_positions = {{"v1", Vec2{17, 2}}};
  RealizeSummary summary;
  const Realization r = Realize(b.scenario(), options, &summary);
  ASSERT_TRUE(r) << r;
  EXPECT_EQ(summary.warm_start, "");
  EXPECT_GT(summary.iterations, 0);
  EXPECT_EQ(summary.starts_by_origin, "starts 1");
  EXPECT_LT(Norm(r.positions.at("v1")), Norm(Vec2{17, 2}) - 1.0) << r;
}

TEST(Realize, FailingSearchGoesOnUntilTheTimeLimitAndReportsWhatItTried) {
  RealizeOptions options;
  options.time_limit = 0.2;
  options.symbolic_cross_check = false;
  RealizeSummary summary;
  const Realization r = Realize(EightRobotsInADisk().scenario(), options, &summary);
  EXPECT_EQ(r.status, RealizeStatus::kNotFound) << r;
  EXPECT_EQ(summary.stopped_by, "time_limit");
  EXPECT_GE(summary.seconds, 0.2);
  // How many starts fit in 0.2 s depends on the build (the sanitizer build
  // at -O0 tries two): only the count-bounded test below asserts counts.
  EXPECT_GE(summary.starts_tried, 1);
  EXPECT_EQ(summary.starts_by_origin.rfind("starts 1", 0), 0u) << summary.starts_by_origin;
  EXPECT_NE(r.reason.find(summary.starts_by_origin + "; stopped by time_limit"),
            std::string::npos)
      << r.reason;
  EXPECT_NE(summary.BriefReport().find("stopped by time_limit"), std::string::npos);
}

TEST(Realize, MaxStartsBoundsTheSearchToTheSameResultEveryTime) {
  RealizeOptions options;
  options.max_starts = 7;
  options.time_limit = 1e9;  // Only the count stops it.
  options.symbolic_cross_check = false;
  RealizeSummary summary;
  const Realization r = Realize(EightRobotsInADisk().scenario(), options, &summary);
  EXPECT_EQ(r.status, RealizeStatus::kNotFound);
  EXPECT_EQ(summary.starts_tried, 7);
  EXPECT_EQ(summary.stopped_by, "max_starts");
  EXPECT_NE(r.reason.find("after 7 starts"), std::string::npos) << r.reason;
  EXPECT_NE(summary.starts_by_origin.find("random"), std::string::npos)
      << summary.starts_by_origin;
  RealizeSummary again_summary;
  EXPECT_EQ(Realize(EightRobotsInADisk().scenario(), options, &again_summary), r);
  EXPECT_EQ(again_summary.starts_by_origin, summary.starts_by_origin);
}

TEST(Realize, RealizedAnswerDoesNotDependOnTheTimeLimit) {
  // The narrow robot gets in on its second start: any budget that lets the
  // search reach it gives the same answer.
  Builder b;
  b.Robot("v1", Vec2{-5, 10}, 0.5).Target("t1", {10, 10});
  b.Box("house", {0, 0}, {20, 20}, {{{9, 9}, {11, 9}, {11, 11}, {9, 11}}});
  b.Monitor("m1", "v1", "t1", 30.0);
  RealizeOptions options;
  RealizeSummary summary;
  const Realization r = Realize(b.scenario(), options, &summary);
  ASSERT_TRUE(r) << r;
  EXPECT_EQ(summary.stopped_by, "realized");
  EXPECT_EQ(summary.starts_by_origin, "starts 1, seeds 1");
  options.time_limit = 100.0;
  EXPECT_EQ(Realize(b.scenario(), options, nullptr), r);
}

TEST(Realize, RandomStartsRealizeWhatTheFourOldStartsMiss) {
  // Planted #1449 of the documented run (4 robots, 4 obstacles): the old
  // fixed count (the starts and three seed starts) ends not_found; the
  // search that goes on is realized by its second random start.  A fact of
  // the release build (gcc -O2): clang's unoptimised sanitizer build
  // realizes it at its first start, so this test is labelled big (not in
  // the sanitizer share; tests/realize_tests.cmake).
  const PlantedScenario p = GeneratePlanted(PlantedMix(1, 1449));
  RealizeOptions options;
  options.symbolic_cross_check = false;
  options.max_starts = 4;
  RealizeSummary four;
  EXPECT_EQ(Realize(p.scenario, options, &four).status, RealizeStatus::kNotFound);
  EXPECT_EQ(four.starts_by_origin, "starts 1, seeds 3");
  options.max_starts = 0;
  RealizeSummary summary;
  const Realization r = Realize(p.scenario, options, &summary);
  ASSERT_TRUE(r) << r.reason;
  EXPECT_EQ(summary.starts_by_origin, "starts 1, seeds 3, random 2");
  EXPECT_EQ(summary.stopped_by, "realized");
}

TEST(Realize, LargePlantedConvexPartIsSolvedWhereTheHingesCrawl) {
  // 58 robots, one obstacle (the planted run's #84 of 31-100 robots): Gauss-
  // Newton on the convex part's hinges stalled with 34 rows violated after
  // 1,766 iterations; the projected Newton fallback solves it, and the
  // scenario is realized in its first start.
  const PlantedScenario p = GeneratePlanted(PlantedMix(1, 84, 100, 16, 31));
  ASSERT_EQ(p.scenario.robots.size(), 58u);
  RealizeOptions options;
  options.symbolic_cross_check = false;
  options.max_starts = 1;
  const Realization r = Realize(p.scenario, options, nullptr);
  EXPECT_TRUE(r) << r.reason;
}

TEST(Realize, FarkasReasonNamesOnlyTheRowsWithNonZeroMultipliers) {
  // The centroid of v1 (within 1 of t1) and v2 (within 1 of t2) cannot reach
  // (6.6, 0): a convex Farkas proof over m1, m2 and c1.  "spare" confines v1
  // too (it tightens v1's box) but is slack at every iterate: its multiplier
  // is zero and the reason must not name it.
  Builder b;
  b.Robot("v1", Vec2{0, 0}).Robot("v2", Vec2{10, 0});
  b.Target("t1", {0, 0}).Target("t2", {10, 0}).Target("t3", {0.5, -1.2});
  b.Monitor("m1", "v1", "t1", 1.0, false).Monitor("m2", "v2", "t2", 1.0, false);
  b.Centroid("c1", {"v1", "v2"}, "", Vec2{6.6, 0}, 0.5);
  b.Monitor("spare", "v1", "t3", 1.5, false);
  const Realization r = Realize(b.scenario(), RealizeOptions{}, nullptr);
  ASSERT_EQ(r.status, RealizeStatus::kProvenInfeasible) << r;
  EXPECT_EQ(r.certificate, "convex_farkas") << r;
  EXPECT_NE(r.reason.find("c1/"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("m1/range"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("m2/range"), std::string::npos) << r.reason;
  EXPECT_EQ(r.reason.find("spare"), std::string::npos) << r.reason;
}

TEST(Realize, ReportsEveryConstraintKindWithDetails) {
  Builder b;
  b.Workspace({-50, -50}, {50, 50});
  b.Robot("v1", Vec2{0, 0}).Robot("v2", Vec2{10, 0}).Robot("v3", Vec2{0, 10});
  b.Target("t1", {20, 20}).Box("rock", {30, 30}, {35, 35});
  b.Monitor("m1", "v1", "t1", 5.0);
  b.Centroid("c1", {"v2", "v3"}, "", Vec2{0, 0}, std::nullopt);
  b.Relay("r1", "v3", "v1", "t1", 30.0);
  b.Raw("x1", "R(v2, v3)", Vec2{4, 0});
  const Realization r = Realize(b.scenario(), RealizeOptions{}, nullptr);
  ASSERT_TRUE(r) << r;
  for (const char* kind : {"range", "sight", "centroid", "relay_range",
                           "relay_sight", "value", "clearance", "separation",
                           "workspace"}) {
    bool found = false;
    for (const ConstraintReport& c : r.constraints) {
      if (c.kind == kind) {
        found = true;
        EXPECT_FALSE(c.detail.empty());
      }
    }
    EXPECT_TRUE(found) << kind;
  }
  // Default centroid tolerance: 1e-3 of the workspace diagonal.
  const ConstraintReport* centroid = Find(r, "c1", "centroid");
  EXPECT_LE(centroid->margin, 1e-3 * std::sqrt(2.0) * 100 + 1e-12);
  EXPECT_LE(std::abs(Find(r, "x1", "value")->margin), 1e-9);
}

// Random raw settings: values chosen at random (fixed seed).  Symbolically
// compatible ones are realized to 1e-9; incompatible ones are not.
TEST(Realize, RandomRawInstancesAgreeWithTheSymbolicVerdict) {
  std::mt19937 rng(20240601);
  std::uniform_real_distribution<double> value(-10.0, 10.0);
  const std::vector<std::string> robots = {"v1", "v2", "v3", "v4"};
  const std::vector<std::string> targets = {"t1", "t2"};
  int compatible = 0, incompatible = 0;
  for (int trial = 0; trial < 60; ++trial) {
    Builder b;
    for (const std::string& r : robots) b.Robot(r, Vec2{value(rng), value(rng)}, 0.0);
    for (const std::string& t : targets) b.Target(t, {value(rng), value(rng)});
    const int tasks = 1 + static_cast<int>(rng() % 6);
    for (int k = 0; k < tasks; ++k) {
      std::vector<std::string> pool = robots;
      std::shuffle(pool.begin(), pool.end(), rng);
      std::string instance;
      switch (rng() % 5) {
        case 0: instance = "G(" + pool[0] + ")"; break;
        case 1: instance = "R(" + pool[0] + ", " + pool[1] + ")"; break;
        case 2: instance = "R(" + pool[0] + ", " + targets[rng() % 2] + ")"; break;
        case 3: instance = "C2(" + pool[0] + ", " + pool[1] + ")"; break;
        default: instance = "C3(" + pool[0] + ", " + pool[1] + ", " + pool[2] + ")";
      }
      b.Raw("x" + std::to_string(k), instance, Vec2{value(rng), value(rng)});
    }
    const bool symbolic = static_cast<bool>(Check(b.scenario(), CheckOptions{}));
    const Realization r = Realize(b.scenario(), RealizeOptions{}, nullptr);
    if (symbolic) {
      ++compatible;
      EXPECT_TRUE(r) << "trial " << trial << "\n" << r;
      for (const ConstraintReport& c : r.constraints) {
        if (c.kind == "value") {
          EXPECT_LE(-c.margin, 1e-9) << c;
        }
      }
      EXPECT_EQ(r.cross_check, CrossCheck::kCompatibleRealized);
    } else {
      ++incompatible;
      EXPECT_FALSE(r) << "trial " << trial << "\n" << r;
      EXPECT_EQ(r.cross_check, CrossCheck::kIncompatibleNotRealized);
    }
  }
  EXPECT_GT(compatible, 5);
  EXPECT_GT(incompatible, 5);
}

TEST(Realize, ManyRobotsUseTheSparseSolverAndOnlyNearPairs) {
  Builder b;
  b.Workspace({0, 0}, {400, 400});
  for (int i = 0; i < 100; ++i) {
    b.Robot("v" + std::to_string(i), Vec2{20.0 + 36 * (i % 10), 20.0 + 36 * (i / 10)});
  }
  for (int i = 0; i < 20; ++i) {
    const std::string t = "t" + std::to_string(i);
    b.Target(t, {30.0 + 36 * (i % 10), 30.0 + 72 * (i / 10)});
    b.Monitor("m" + std::to_string(i), "v" + std::to_string(5 * i), t, 5.0);
  }
  RealizeSummary summary;
  const Realization r = Realize(b.scenario(), RealizeOptions{}, &summary);
  ASSERT_TRUE(r) << r;
  EXPECT_EQ(summary.linear_solver, "SPARSE_NORMAL_CHOLESKY");
  EXPECT_LT(summary.separation_pairs, 100 * 99 / 2 / 10);
}

TEST(RenderSvg, DrawsAStandaloneLegendedPictureWithViolationsInRed) {
  Builder b;
  b.Robot("v1", Vec2{-5, 10}, 1.5).Target("t1", {10, 10});
  b.Box("house", {0, 0}, {20, 20}, {{{9, 9}, {11, 9}, {11, 11}, {9, 11}}});
  b.Monitor("m1", "v1", "t1", 30.0);
  const Realization r = Realize(b.scenario(), RealizeOptions{}, nullptr);
  const std::string svg = RenderSvg(b.scenario(), r);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_NE(svg.find("legend"), std::string::npos);
  EXPECT_NE(svg.find("scale"), std::string::npos);
  EXPECT_NE(svg.find("#d62728"), std::string::npos);  // Violated: red.
  EXPECT_NE(svg.find("house"), std::string::npos);
  EXPECT_NE(svg.find("fill-rule=\"evenodd\""), std::string::npos);
}

const std::string kFig1 = std::string(MTMR_SOURCE_DIR) + "/data/scenarios/fig1_obstacle.yaml";

bool FileExists(const std::string& path) { return std::ifstream(path).good(); }

TEST(Realize, ShippedFig1ScenarioWithObstacleIsRealized) {
  Error error;
  std::optional<Scenario> scenario = LoadScenario(kFig1, &error);
  ASSERT_TRUE(scenario.has_value()) << error;
  const Realization r = Realize(*scenario, RealizeOptions{}, nullptr);
  ASSERT_TRUE(r) << r;
  EXPECT_EQ(r.cross_check, CrossCheck::kCompatibleRealized);
  EXPECT_TRUE(Find(r, "m1", "sight")->satisfied);
}

TEST(Realize, ParsedScenarioWithRelayAndRawValueIsRealized) {
  const std::string yaml = R"yaml(
workspace: {min: [0, 0], max: [100, 100]}
robots:
  - {id: v1, start: [10, 20]}
  - {id: v2, start: [30, 20]}
  - {id: v3, start: [20, 40]}
targets:
  - {id: t1, position: [40, 40]}
obstacles:
  - {id: wall, polygon: [[30, 30], [34, 30], [34, 60], [30, 60]]}
tasks:
  - {id: r1, type: relay, robot: v3, between: [v1, v2], range: 20, line_of_sight: true}
  - {id: x1, constraints: [{instance: "R(v2, v1)", value: [12.0, 0.0]}]}
)yaml";
  Error error;
  std::optional<Scenario> scenario = ParseScenario(yaml, "inline.yaml", &error);
  ASSERT_TRUE(scenario.has_value()) << error;
  const Realization r = Realize(*scenario, RealizeOptions{}, nullptr);
  ASSERT_TRUE(r) << r;
  const Vec2 d = r.positions.at("v2") - r.positions.at("v1");
  EXPECT_NEAR(d.x, 12.0, 1e-9);
  EXPECT_NEAR(d.y, 0.0, 1e-9);
}

TEST(RealizeCommand, PrintsJsonAndWritesTheSvgWhenAsked) {
  const std::string svg = ::testing::TempDir() + "realize_command_test.svg";
  std::remove(svg.c_str());
  std::ostringstream out, err;
  const int status = RunRealizeCommand(kFig1, /*json=*/true, svg, out, err);
  EXPECT_EQ(status, 0) << err.str();
  const nlohmann::json doc = nlohmann::json::parse(out.str());
  EXPECT_EQ(doc["status"], "realized");
  EXPECT_EQ(doc["realized"], true);
  EXPECT_EQ(doc["positions"].size(), 3u);
  EXPECT_EQ(doc["positions"]["v1"].size(), 2u);
  ASSERT_FALSE(doc["constraints"].empty());
  for (const auto& c : doc["constraints"]) {
    EXPECT_TRUE(c.contains("task") && c.contains("kind") &&
                c.contains("satisfied") && c.contains("margin"));
  }
  EXPECT_EQ(doc["symbolic"]["cross_check"], "compatible_realized");
  EXPECT_EQ(doc["summary"]["stopped_by"], "realized");
  EXPECT_NE(doc["summary"]["starts_by_origin"].get<std::string>().find("starts 1"),
            std::string::npos);
  std::ifstream file(svg);
  std::stringstream text;
  text << file.rdbuf();
  EXPECT_NE(text.str().find("</svg>"), std::string::npos);
  EXPECT_FALSE(FileExists(svg + ".tmp"));
  std::remove(svg.c_str());
}

TEST(RealizeCommand, HumanReportAndExitOneWhenNotRealized) {
  const std::string path = ::testing::TempDir() + "realize_far.yaml";
  std::ofstream(path) << R"(
robots:
  - {id: v1, start: [0, 0]}
targets:
  - {id: t1, position: [0, 0]}
  - {id: t2, position: [100, 0]}
tasks:
  - {id: m1, type: monitor, robot: v1, target: t1, range: 5}
  - {id: m2, type: monitor, robot: v1, target: t2, range: 5}
)";
  std::ostringstream out, err;
  EXPECT_EQ(RunRealizeCommand(path, false, "", out, err), 1) << err.str();
  EXPECT_NE(out.str().find("proven_infeasible"), std::string::npos) << out.str();
  std::remove(path.c_str());
}

TEST(RealizeCommand, BadInputPrintsLocatedErrorExitsTwoAndWritesNoFile) {
  const std::string path = ::testing::TempDir() + "realize_bad.yaml";
  const std::string svg = ::testing::TempDir() + "realize_bad.svg";
  std::remove(svg.c_str());
  std::ofstream(path) << "robots: [\n";
  std::ostringstream out, err;
  EXPECT_EQ(RunRealizeCommand(path, true, svg, out, err), 2);
  EXPECT_NE(err.str().find(path), std::string::npos) << err.str();
  EXPECT_FALSE(FileExists(svg));
  // A monitor without range loads but is invalid input for realize.
  std::ofstream(path) << R"(
robots:
  - {id: v1, start: [0, 0]}
targets:
  - {id: t1, position: [1, 0]}
tasks:
  - {id: m1, type: monitor, robot: v1, target: t1}
)";
  std::ostringstream out2, err2;
  EXPECT_EQ(RunRealizeCommand(path, false, svg, out2, err2), 2);
  EXPECT_NE(err2.str().find(path + ":"), std::string::npos) << err2.str();
  EXPECT_NE(err2.str().find("range"), std::string::npos) << err2.str();
  EXPECT_FALSE(FileExists(svg));
  std::remove(path.c_str());
}

}  // namespace
}  // namespace mtmr
