// The mission generator, its plausibility check and the batch runner
// (include/mtmr/mission.h, docs/missions.md).
#include "mtmr/mission.h"
#include "generated_mission.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

namespace mtmr {
namespace sim {
namespace {

const std::string kConvoy = std::string(MTMR_SOURCE_DIR) + "/data/scenarios/convoy.yaml";

VehicleSpec& Vehicle(SimulationConfig& config, const std::string& id) {
  const int index = config.FindVehicle(id);
  EXPECT_GE(index, 0) << id;
  return config.vehicles[index];
}

// Whether one of `reasons` contains `text`.
bool Mentions(const std::vector<std::string>& reasons, const std::string& text) {
  return std::any_of(reasons.begin(), reasons.end(),
                     [&](const std::string& r) { return r.find(text) != std::string::npos; });
}

std::string Join(const std::vector<std::string>& reasons) {
  std::string text;
  for (const std::string& r : reasons) text += r + "\n";
  return text;
}

TEST(MissionGenerator, SameSeedGivesTheSameBytes) {
  std::string error;
  const auto a = GenerateMission(17, {}, &error);
  const auto b = GenerateMission(17, {}, &error);
  const auto c = GenerateMission(18, {}, &error);
  ASSERT_TRUE(a && b && c) << error;
  EXPECT_EQ(*a, *b);
  EXPECT_NE(a->yaml, c->yaml);
  EXPECT_EQ(a->name, "mission-17");
}

TEST(MissionGenerator, EveryGeneratedMissionLoadsAndIsPlausible) {
  const MissionGeneratorOptions options;
  int three = 0, north = 0, south = 0;
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    SimulationConfig config = Generated(seed);
    EXPECT_EQ(CheckMission(config, options), std::vector<std::string>{}) << "seed " << seed;
    const int intruders = static_cast<int>(config.monitoring.targets.size());
    EXPECT_GE(intruders, 2);
    EXPECT_LE(intruders, 3);
    three += intruders == 3;
    ASSERT_EQ(config.tasks.size(), 2u);
    EXPECT_GE(config.tasks[1].range, 950.0);
    EXPECT_LE(config.tasks[1].range, 1100.0);
    EXPECT_EQ(config.obstacles.size(), 3u);
    EXPECT_EQ(config.area.max.x, 3000.0);
    EXPECT_EQ(config.duration, 200.0);
    // Intruders from both sides of the road: the side of their first point
    // near the convoy (waypoint 1) relative to the convoy's first leg.
    const Route& road = *config.vehicles[0].route;
    const Vec2 d = road.waypoints[1] - road.waypoints[0];
    for (const std::string& id : config.monitoring.targets) {
      const Vec2 p = Vehicle(config, id).route->waypoints[1] - road.waypoints[0];
      (d.x * p.y - d.y * p.x > 0 ? north : south) += 1;
    }
  }
  EXPECT_GT(three, 5);
  EXPECT_GT(north, 10);
  EXPECT_GT(south, 10);
}

// The same controller and aircraft as convoy.yaml.
TEST(MissionGenerator, WritesTheControllerAndAircraftOfTheConvoy) {
  Error error;
  const std::optional<SimulationConfig> convoy = LoadSimulationConfig(kConvoy, &error);
  ASSERT_TRUE(convoy) << error;
  const SimulationConfig mission = Generated(5);
  const ControllerOptions& a = mission.controller;
  const ControllerOptions& b = convoy->controller;
  EXPECT_EQ(a.motion, b.motion);
  EXPECT_EQ(a.orbit_radius, b.orbit_radius);
  EXPECT_EQ(a.orbit_speed, b.orbit_speed);
  EXPECT_EQ(a.orbit_gain, b.orbit_gain);
  EXPECT_EQ(a.slow_turn_angle, b.slow_turn_angle);
  EXPECT_EQ(a.free_orbit_radius, b.free_orbit_radius);
  EXPECT_EQ(a.free_orbit_speed, b.free_orbit_speed);
  EXPECT_EQ(a.transit_speed, b.transit_speed);
  EXPECT_EQ(a.offer_reach, b.offer_reach);
  EXPECT_EQ(a.range_plan_fraction, b.range_plan_fraction);
  EXPECT_EQ(a.tolerance_plan_fraction, b.tolerance_plan_fraction);
  EXPECT_EQ(a.reoffer_period, b.reoffer_period);
  EXPECT_EQ(a.numeric_offer_test, b.numeric_offer_test);
  EXPECT_EQ(a.obstacle_plan_margin, b.obstacle_plan_margin);
  EXPECT_EQ(a.goal_rate, b.goal_rate);
  EXPECT_EQ(a.goal_speed_fraction, b.goal_speed_fraction);
  EXPECT_EQ(a.goal_jump_speed, b.goal_jump_speed);
  EXPECT_EQ(a.plan_centre_speed, b.plan_centre_speed);
  EXPECT_EQ(a.offer_max_starts, b.offer_max_starts);
  EXPECT_EQ(a.monitor_offer_range, b.monitor_offer_range);
  EXPECT_EQ(a.monitor_release_range, b.monitor_release_range);
  EXPECT_EQ(a.relaxed_range_plan_fraction, b.relaxed_range_plan_fraction);
  EXPECT_EQ(a.relaxed_obstacle_plan_margin, b.relaxed_obstacle_plan_margin);
  EXPECT_GT(a.plan_centre_speed, 0.0);
  // Not written (convoy.yaml does not set them): the defaults on both sides.
  EXPECT_EQ(a.adaptive_circling, b.adaptive_circling);
  EXPECT_EQ(a.prediction_horizon, b.prediction_horizon);
  EXPECT_EQ(a.prediction_step, b.prediction_step);
  EXPECT_EQ(a.prediction_centre_speed, b.prediction_centre_speed);
  EXPECT_EQ(a.avoidance, b.avoidance);
  EXPECT_EQ(a.separation_distance, b.separation_distance);
  EXPECT_EQ(a.avoidance_margin, b.avoidance_margin);
  EXPECT_EQ(a.avoidance_horizon, b.avoidance_horizon);
  EXPECT_EQ(a.avoidance_intruder_margin, b.avoidance_intruder_margin);
  EXPECT_EQ(a.avoidance_reciprocal, b.avoidance_reciprocal);
  EXPECT_TRUE(mission.vehicles[0].ground);
  EXPECT_EQ(mission.vehicles.back().ground, convoy->vehicles.back().ground);
  EXPECT_EQ(mission.vehicles[1].model, convoy->vehicles[1].model);
  EXPECT_EQ(mission.monitoring.detection_range, convoy->monitoring.detection_range);
  EXPECT_EQ(mission.monitoring.range, convoy->monitoring.range);
}

TEST(MissionCheck, RejectsAnIntruderFlyingThroughAnObstacle) {
  SimulationConfig config = Generated(3);
  const std::string id = config.monitoring.targets[0];
  const Vec2 p = Vehicle(config, id).route->waypoints[1];
  config.obstacles[0].polygon = {p + Vec2{-40, -40}, p + Vec2{40, -40}, p + Vec2{40, 40},
                                 p + Vec2{-40, 40}};
  const std::vector<std::string> reasons = CheckMission(config, {});
  EXPECT_TRUE(Mentions(reasons, "intruder " + id + ": its route passes 0.0 m from obstacle"))
      << Join(reasons);
}

TEST(MissionCheck, RejectsAStationBeyondTheRelaysReach) {
  SimulationConfig config = Generated(4);
  VehicleSpec& station = Vehicle(config, config.tasks[1].between[1]);
  // The corner farthest from the convoy's start.
  const Vec2 start = config.vehicles[0].route->waypoints[0];
  double best = -1;
  for (Vec2 corner : {Vec2{0, 0}, Vec2{3000, 0}, Vec2{0, 2000}, Vec2{3000, 2000}})
    if (Norm(corner - start) > best) {
      best = Norm(corner - start);
      station.start = corner;
    }
  const std::vector<std::string> reasons = CheckMission(config, {});
  EXPECT_TRUE(Mentions(reasons, "beyond twice the planned reach")) << Join(reasons);
}

TEST(MissionCheck, RejectsARelayRangeOutsideTheFamily) {
  SimulationConfig config = Generated(4);
  config.tasks[1].range = 800;
  EXPECT_TRUE(Mentions(CheckMission(config, {}), "relay: range 800.0 m outside [950, 1100]"));
}

TEST(MissionCheck, RejectsAStraightRoad) {
  SimulationConfig config = Generated(6);
  Route& road = *config.vehicles[0].route;
  road.waypoints = {road.waypoints.front(), road.waypoints.front() + Vec2{1, 0},
                    road.waypoints.front() + Vec2{2, 0}};
  const std::vector<std::string> reasons = CheckMission(config, {});
  EXPECT_TRUE(Mentions(reasons, "convoy: 0 turns")) << Join(reasons);
}

TEST(MissionCheck, RejectsIntrudersThatPassTooFarOrTooClose) {
  SimulationConfig config = Generated(7);
  const std::string far = config.monitoring.targets[0], near = config.monitoring.targets[1];
  for (Vec2& p : Vehicle(config, far).route->waypoints) p = p + Vec2{0, 5000};
  // `near` drives along the road 50 m beside the convoy, at its speed.
  const Route road = *config.vehicles[0].route;
  Vehicle(config, near).route = Route{road.speed, road.waypoints};
  for (Vec2& p : Vehicle(config, near).route->waypoints) p = p + Vec2{0, 50};
  Vehicle(config, near).appear_time = 0.0;
  const std::vector<std::string> reasons = CheckMission(config, {});
  EXPECT_TRUE(Mentions(reasons, "intruder " + far + ": closest approach")) << Join(reasons);
  EXPECT_TRUE(Mentions(reasons, "intruder " + far + ": 0.0 s within 600 m")) << Join(reasons);
  EXPECT_TRUE(Mentions(reasons, "intruder " + near + ": closest approach")) << Join(reasons);
}

TEST(MissionCheck, RejectsIntrudersThatCollideWithEachOther) {
  SimulationConfig config = Generated(8);
  const std::string a = config.monitoring.targets[0], b = config.monitoring.targets[1];
  Vehicle(config, b).route = Vehicle(config, a).route;
  Vehicle(config, b).appear_time = Vehicle(config, a).appear_time;
  const std::vector<std::string> reasons = CheckMission(config, {});
  EXPECT_TRUE(Mentions(reasons, "intruders " + a + " and " + b + ": 0.0 m apart")) << Join(reasons);
}

TEST(MissionCheck, RejectsAMissionWithoutAnEscort) {
  SimulationConfig config = Generated(9);
  config.tasks.erase(config.tasks.begin());
  EXPECT_EQ(CheckMission(config, {}),
            std::vector<std::string>{"no escort: a centroid task on an entity"});
}

// The shipped scenario is not of the family: its southern intruder passes
// 517 m from the convoy and only 23.5 s within detection range.
TEST(MissionCheck, ShippedConvoyFailsOnlyOnItsSouthernIntruder) {
  Error error;
  const std::optional<SimulationConfig> convoy = LoadSimulationConfig(kConvoy, &error);
  ASSERT_TRUE(convoy) << error;
  const std::vector<std::string> reasons = CheckMission(*convoy, {});
  ASSERT_FALSE(reasons.empty());
  for (const std::string& r : reasons) EXPECT_EQ(r.rfind("intruder v6: ", 0), 0u) << r;
}

TEST(MissionGenerator, GivesUpWithAReasonWhenNoDrawIsPlausible) {
  MissionGeneratorOptions options;
  options.min_pass = 2000;  // beyond the detection range: never 40 s detected
  options.max_pass = 2100;
  options.max_attempts = 2;
  std::string error;
  EXPECT_FALSE(GenerateMission(1, options, &error));
  EXPECT_NE(error.find("seed 1: no plausible mission in 2 draws"), std::string::npos) << error;
}

TEST(MissionGeneratorOptions, IsValidRejectsInvertedRanges) {
  MissionGeneratorOptions options;
  std::string error;
  EXPECT_TRUE(options.IsValid(&error)) << error;
  options.max_intruders = 1;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_EQ(error, "intruders: 0 <= min_intruders <= max_intruders");
  options = {};
  options.min_relay_range = 1200;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_FALSE(GenerateMission(1, options, &error));
}

// ----------------------------------------------------------------- batch --

std::string TempDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string Write(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

std::vector<std::string> GeneratedFiles(const std::string& dir, uint64_t first, int count) {
  std::vector<std::string> files;
  for (int i = 0; i < count; ++i) {
    std::string error;
    const auto mission = GenerateMission(first + i, {}, &error);
    EXPECT_TRUE(mission) << error;
    files.push_back(Write(dir + "/" + mission->name + ".yaml", mission->yaml));
  }
  return files;
}

TEST(MissionBatch, ParallelRunsGiveTheSameResultsAsOneJob) {
  const std::string dir = TempDir("mission_parallel");
  const std::vector<std::string> files = GeneratedFiles(dir, 31, 3);
  BatchOptions options;
  options.simulation.seconds = 30;
  Error error;
  const auto one = RunMissions(files, options, &error);
  ASSERT_TRUE(one) << error;
  options.jobs = 3;
  const auto three = RunMissions(files, options, &error);
  ASSERT_TRUE(three) << error;
  EXPECT_EQ(*one, *three);
  ASSERT_EQ(one->size(), 3u);
  EXPECT_EQ((*one)[0].name, "mission-31");
  EXPECT_FALSE((*one)[0].summary.tasks.empty());
  std::string listing_error;
  EXPECT_EQ(MissionFiles(dir, &listing_error), files);
}

TEST(MissionBatch, ControllerFileOverridesKeyByKey) {
  const std::string dir = TempDir("mission_override");
  const std::string mission = GeneratedFiles(dir, 2, 1)[0];
  BatchOptions options;
  options.controller_file =
      Write(dir + "/controller.yml", "# slower goals\ncontroller:\n  goal_rate: 4\n");
  options.controller_yaml = "# slower goals\ncontroller:\n  goal_rate: 4\n";
  Error error;
  const auto merged = LoadMission(mission, options, &error);
  ASSERT_TRUE(merged) << error;
  const auto plain = LoadSimulationConfig(mission, &error);
  ASSERT_TRUE(plain) << error;
  EXPECT_EQ(merged->controller.goal_rate, 4.0);
  EXPECT_EQ(plain->controller.goal_rate, 16.0);
  EXPECT_EQ(merged->controller.orbit_radius, plain->controller.orbit_radius);
  EXPECT_EQ(merged->vehicles, plain->vehicles);
}

TEST(MissionBatch, BadControllerFileIsLocatedInThatFile) {
  const std::string dir = TempDir("mission_bad_override");
  const std::string mission = GeneratedFiles(dir, 2, 1)[0];
  BatchOptions options;
  options.controller_file = dir + "/controller.yml";
  options.controller_yaml = "controller:\n  goal_rate: 4\n  goal_rat: 5\n";
  Error error;
  EXPECT_FALSE(LoadMission(mission, options, &error));
  EXPECT_EQ(error.location.file, options.controller_file);
  EXPECT_EQ(error.location.line, 3) << error;
  EXPECT_NE(error.message.find("goal_rat"), std::string::npos) << error;
  options.controller_yaml = "controller:\n  goal_rate: 4\nvehicles: []\n";
  EXPECT_FALSE(LoadMission(mission, options, &error));
  EXPECT_EQ(error.location.file, options.controller_file);
  EXPECT_EQ(error.location.line, 3) << error;
  options.controller_yaml = "controller:\n  goal_rate: -4\n";
  EXPECT_FALSE(LoadMission(mission, options, &error));
  EXPECT_EQ(error.location.line, 2) << error;
}

MissionRun FakeRun(double escort, double relay, std::vector<std::pair<double, bool>> monitors,
                   int monitorable, int monitored, double closest) {
  MissionRun run;
  auto task = [](const std::string& id, const std::string& type, double fraction, bool accepted) {
    TaskHeld t;
    t.id = id;
    t.type = type;
    t.ticks = 100;
    t.held = static_cast<int>(std::lround(fraction * 100));
    if (accepted) t.accepted_at = 1.0;
    return t;
  };
  run.summary.tasks = {task("escort", "centroid", escort, true),
                       task("relay", "relay", relay, true)};
  for (size_t i = 0; i < monitors.size(); ++i)
    run.summary.tasks.push_back(
        task("monitor-" + std::to_string(i), "monitor", monitors[i].first, monitors[i].second));
  run.summary.intruders = {{"i", monitorable, monitored}};
  run.summary.closest_aircraft_approach = ClosestApproach{closest, "a", "b", 0.0};
  return run;
}

TEST(MissionTable, CountsMediansWorstCoverageAndCloseMissions) {
  const std::vector<MissionRun> runs = {
      FakeRun(0.95, 0.50, {{0.90, true}, {0.00, false}}, 100, 80, 12.0),
      FakeRun(0.50, 0.91, {{0.80, true}}, 50, 10, 9.5),
      FakeRun(0.90, 0.20, {}, 0, 0, -3.0),
  };
  const MissionTable t = Tabulate(runs);
  EXPECT_EQ(t.missions, 3);
  EXPECT_EQ(t.escort_held, 2);
  EXPECT_DOUBLE_EQ(t.escort_median, 0.90);
  EXPECT_DOUBLE_EQ(t.escort_worst, 0.50);
  EXPECT_EQ(t.relay_held, 1);
  EXPECT_DOUBLE_EQ(t.relay_median, 0.50);
  EXPECT_DOUBLE_EQ(t.relay_worst, 0.20);
  EXPECT_EQ(t.monitors_accepted, 2);  // the unaccepted one does not count
  EXPECT_EQ(t.monitors_held, 1);
  EXPECT_EQ(t.monitorable_ticks, 150);
  EXPECT_EQ(t.monitored_ticks, 90);
  EXPECT_DOUBLE_EQ(t.coverage(), 0.6);
  EXPECT_EQ(t.close_missions, 2);
  EXPECT_DOUBLE_EQ(t.closest, -3.0);
  EXPECT_EQ(MissionTableCsv(t),
            "missions,escort_held,escort_median,escort_worst,relay_held,relay_median,relay_worst,"
            "monitors_accepted,monitors_held,monitorable_ticks,monitored_ticks,coverage,"
            "close_missions,closest\n"
            "3,2,0.9000,0.5000,1,0.5000,0.2000,2,1,150,90,0.6000,2,-3.00\n");
}

}  // namespace
}  // namespace sim
}  // namespace mtmr
