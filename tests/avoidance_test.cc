// Collision avoidance (sim/avoidance.h, docs/simulation.md "Separation"):
// the law on hand-made encounters, closed loop with OpenAMASE's aircraft
// (KinematicWorld), and on the convoy simulation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "mtmr/mission.h"
#include "mtmr/simulation.h"
#include "sim/avoidance.h"
#include "sim/velocity.h"

namespace mtmr {
namespace sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

VehicleSpec Controlled(const std::string& id, Vec2 start, double heading) {
  VehicleSpec v;
  v.id = id;
  v.start = start;
  v.heading = heading;
  v.speed = 25.0;
  v.radius = 3.0;
  v.model = MissionGeneratorOptions::ConvoyAircraft();  // OpenAMASE's, as convoy.yaml
  return v;
}

SimulationConfig Encounter(std::vector<VehicleSpec> vehicles) {
  SimulationConfig c;
  c.file = "encounter.yaml";
  c.area = {{-2000, -2000}, {2000, 2000}};
  c.duration = 60.0;
  c.vehicles = std::move(vehicles);
  c.controller.motion = Motion::kOrbit;
  return c;
}

struct Flown {
  double closest = std::numeric_limits<double>::infinity();  // clearance, m
  std::set<std::string> avoiders;                            // ids ever changed
  int changed_ticks = 0;
};

// Flies `config` for `seconds`: every controlled aircraft is commanded its
// start heading at 25 m/s (a "guidance" that ignores the others), the
// commands filtered by the avoidance when `avoid`.  The observation the
// filter gets has the uncontrolled entities' heading and speed zeroed (as
// the AMASE bridge reports them): only their positions tell.
Flown Fly(const SimulationConfig& config, bool avoid, double seconds, double speed = 25.0) {
  KinematicWorld world(config);
  CollisionAvoidance avoidance(config);
  VelocityEstimator velocities;
  Flown flown;
  for (double t = 0.0; t < seconds; t += config.time_step) {
    WorldState observed = world.State();
    for (EntityState& e : observed.entities) {
      const VehicleSpec& spec = config.vehicles[config.FindVehicle(e.id)];
      if (!spec.controlled) e.heading = e.speed = 0.0;
    }
    for (size_t i = 0; i < config.vehicles.size(); ++i)
      for (size_t j = i + 1; j < config.vehicles.size(); ++j) {
        const EntityState* a = observed.Find(config.vehicles[i].id);
        const EntityState* b = observed.Find(config.vehicles[j].id);
        if (a && b)
          flown.closest = std::min(flown.closest, Norm(a->position - b->position) -
                                                      config.vehicles[i].radius -
                                                      config.vehicles[j].radius);
      }
    velocities.Observe(observed);
    std::map<std::string, FlightCommand> commands;
    for (const VehicleSpec& v : config.vehicles)
      if (v.controlled) commands[v.id] = {v.heading, speed};
    const std::map<std::string, FlightCommand> guidance = commands;
    if (avoid) {
      const std::vector<std::string> changed =
          avoidance.Filter(observed, velocities, {}, &commands);
      flown.avoiders.insert(changed.begin(), changed.end());
      if (!changed.empty()) ++flown.changed_ticks;
      for (const auto& [id, c] : commands) {
        if (std::find(changed.begin(), changed.end(), id) == changed.end()) {
          EXPECT_EQ(c, guidance.at(id)) << id << " changed but not reported at " << t;
        }
      }
    }
    world.Advance({}, commands, config.time_step);
  }
  return flown;
}

TEST(CollisionAvoidance, HeadOnPairKeepsRadiiPlusSeparationBothWaysOfSharing) {
  SimulationConfig config =
      Encounter({Controlled("v2", {-500, 0}, 0.0), Controlled("v3", {500, 0}, kPi)});
  const Flown unfiltered = Fly(config, false, 40.0);
  EXPECT_LT(unfiltered.closest, 0.0);  // they collide without it
  for (const bool reciprocal : {false, true}) {
    config.controller.avoidance_reciprocal = reciprocal;
    const Flown filtered = Fly(config, true, 40.0);
    EXPECT_GE(filtered.closest, config.controller.separation_distance) << reciprocal;
    // Head on, one giving way alone cannot make it in time: both do.
    EXPECT_EQ(filtered.avoiders, (std::set<std::string>{"v2", "v3"})) << reciprocal;
    // Measured: a few seconds of manoeuvre, not the whole encounter.
    EXPECT_LT(filtered.changed_ticks, 20) << reciprocal;
  }
}

TEST(CollisionAvoidance, AvoidsAnUncontrolledIntruderCrossingAlone) {
  // v2 flies east through the origin at 25 m/s; v5 crosses it from the
  // south at 15 m/s, timed to be there at the same instant (t = 20 s).
  VehicleSpec intruder;
  intruder.id = "v5";
  intruder.controlled = false;
  intruder.radius = 3.0;
  intruder.route = Route{15.0, {{0.0, -300.0}, {0.0, 600.0}}};
  const SimulationConfig config = Encounter({Controlled("v2", {-500, 0}, 0.0), intruder});
  const Flown unfiltered = Fly(config, false, 40.0);
  EXPECT_LT(unfiltered.closest, 0.0);
  const Flown filtered = Fly(config, true, 40.0);
  EXPECT_GE(filtered.closest, config.controller.separation_distance);
  EXPECT_EQ(filtered.avoiders, (std::set<std::string>{"v2"}));
}

// An intruder flying north at 15 m/s that turns west at (60, 0), onto the
// reciprocal of v2's course (east along y = 0 at 25 m/s), when v2 is `gap`
// metres short of the corner.
SimulationConfig TurnIntoEncounter(double gap) {
  VehicleSpec intruder;
  intruder.id = "v5";
  intruder.controlled = false;
  intruder.radius = 3.0;
  // v2 is at x = 60 - gap when the intruder, 300 m south of the corner at
  // t = 0, reaches it (t = 20 s): v2 starts at 60 - gap - 500.
  intruder.route = Route{15.0, {{60.0, -300.0}, {60.0, 0.0}, {-1500.0, 0.0}}};
  return Encounter({Controlled("v2", {60.0 - gap - 500.0, 0.0}, 0.0), intruder});
}

TEST(CollisionAvoidance, KeepsTheSeparationFromAnIntruderThatTurnsIntoItsPath) {
  // The turn is seen only once flown; the velocity fitted over 2 s lags it
  // by a second or more (the filter of main predicted it straight on at that
  // velocity and came within 3.3 m of clearance at gap 120 m).
  for (const double gap : {110.0, 120.0, 130.0, 140.0}) {
    const SimulationConfig config = TurnIntoEncounter(gap);
    EXPECT_LT(Fly(config, false, 40.0).closest, config.controller.separation_distance) << gap;
    const Flown filtered = Fly(config, true, 40.0);
    EXPECT_GE(filtered.closest, config.controller.separation_distance) << gap;
    EXPECT_EQ(filtered.avoiders, (std::set<std::string>{"v2"})) << gap;
  }
}

// An intruder flying east at 16 m/s along y = -30 that turns 1.75 rad
// left (across v2's course) at the corner (0, -30), between two ticks (at
// t = 20.25 s); v2 overtakes it, flying east along y = 0 at `speed`, and is
// `gap` metres short of x = 0 at t = 20 s.
SimulationConfig CornerAcrossEncounter(double speed, double gap) {
  VehicleSpec intruder;
  intruder.id = "v5";
  intruder.controlled = false;
  intruder.radius = 3.0;
  const double turn = 1.75;
  intruder.route = Route{16.0, {{-20.25 * 16.0, -30.0}, {0.0, -30.0},
                                {1500.0 * std::cos(turn), -30.0 + 1500.0 * std::sin(turn)}}};
  VehicleSpec v2 = Controlled("v2", {-gap - 20.0 * speed, 0.0}, 0.0);
  v2.speed = speed;
  return Encounter({v2, intruder});
}

TEST(CollisionAvoidance, KeepsTheSeparationFromAnIntruderTurningAcrossAtACornerBetweenTicks) {
  // The tick after the corner, its last step is a chord of the two legs
  // (shorter than its speed makes it), and the fitted velocity lags for 2
  // s: predicted on them, v2 came within 2.4 m (25 m/s) and 4.1 m (38 m/s)
  // of clearance.  The corner solved from the chord gives the new leg.
  for (const auto& [speed, gap] : {std::pair{25.0, 70.0}, std::pair{38.0, 100.0}}) {
    const SimulationConfig config = CornerAcrossEncounter(speed, gap);
    EXPECT_LT(Fly(config, false, 40.0, speed).closest, 0.0) << speed;
    const Flown filtered = Fly(config, true, 40.0, speed);
    EXPECT_GE(filtered.closest, config.controller.separation_distance) << speed;
    EXPECT_EQ(filtered.avoiders, (std::set<std::string>{"v2"})) << speed;
  }
}

TEST(CollisionAvoidance, ChangesNothingWhenNothingIsNear) {
  // Two aircraft on parallel courses 400 m apart, and a ground entity (the
  // convoy) right under one of them, which is flown over.
  VehicleSpec convoy;
  convoy.id = "v1";
  convoy.controlled = false;
  convoy.ground = true;
  convoy.radius = 5.0;
  convoy.route = Route{25.0, {{-500.0, 0.0}, {1500.0, 0.0}}};
  const SimulationConfig config =
      Encounter({Controlled("v2", {-500, 0}, 0.0), Controlled("v3", {-500, 400}, 0.0), convoy});
  const Flown filtered = Fly(config, true, 40.0);
  EXPECT_TRUE(filtered.avoiders.empty());
  EXPECT_EQ(filtered.changed_ticks, 0);
}

TEST(CollisionAvoidance, SameInputsGiveTheSameCommands) {
  const SimulationConfig config =
      Encounter({Controlled("v2", {-500, 0}, 0.0), Controlled("v3", {500, 10}, kPi)});
  auto run = [&] {
    KinematicWorld world(config);
    CollisionAvoidance avoidance(config);
    VelocityEstimator velocities;
    std::vector<std::map<std::string, FlightCommand>> sent;
    for (int k = 0; k < 60; ++k) {
      const WorldState observed = world.State();
      velocities.Observe(observed);
      std::map<std::string, FlightCommand> commands = {{"v2", {0.0, 25.0}}, {"v3", {kPi, 25.0}}};
      avoidance.Filter(observed, velocities, {}, &commands);
      sent.push_back(commands);
      world.Advance({}, commands, config.time_step);
    }
    return sent;
  };
  EXPECT_EQ(run(), run());
}

TEST(CollisionAvoidance, ConvoyAircraftKeepTheirSeparationAndItsGoals) {
  Error error;
  std::optional<SimulationConfig> config =
      LoadSimulationConfig(std::string(MTMR_SOURCE_DIR) + "/data/scenarios/convoy.yaml", &error);
  ASSERT_TRUE(config.has_value()) << error;
  ASSERT_TRUE(config->controller.avoidance);  // the default
  const SimulationResult on = RunSimulation(*config, {});
  const RunSummary with = Summarize(*config, on.ticks);
  ASSERT_TRUE(with.closest_aircraft_approach.has_value());
  EXPECT_GE(with.closest_aircraft_approach->clearance, config->controller.separation_distance)
      << *with.closest_aircraft_approach;
  int avoiding_ticks = 0;
  for (const TickRecord& t : on.ticks) avoiding_ticks += t.avoided.empty() ? 0 : 1;
  EXPECT_GT(avoiding_ticks, 0);
  EXPECT_LT(avoiding_ticks, 40);  // a few encounters, not the whole run
  for (const TaskHeld& task : with.tasks)
    EXPECT_GE(task.held_fraction(), task.type == "monitor" ? 0.85 : 0.90) << task;
  // Without it the aircraft come closer than the separation.
  config->controller.avoidance = false;
  const RunSummary without = Summarize(*config, RunSimulation(*config, {}).ticks);
  ASSERT_TRUE(without.closest_aircraft_approach.has_value());
  EXPECT_LT(without.closest_aircraft_approach->clearance, config->controller.separation_distance);
}

TEST(CollisionAvoidance, OptionsAreReadFromTheControllerBlockAndChecked) {
  const std::string head =
      "simulation: {area: {min: [0, 0], max: [10, 10]}}\nvehicles:\n  - {id: v2, start: [1, 1]}\n";
  Error error;
  std::optional<SimulationConfig> c = ParseSimulationConfig(
      head + "controller: {avoidance: false, separation_distance: 20, avoidance_margin: 2,\n"
             "             avoidance_horizon: 8, avoidance_intruder_margin: 5,\n"
             "             avoidance_intruder_turn_rate: 0.3, avoidance_reciprocal: true}\n",
      "ok.yaml", &error);
  ASSERT_TRUE(c.has_value()) << error;
  EXPECT_FALSE(c->controller.avoidance);
  EXPECT_EQ(c->controller.separation_distance, 20.0);
  EXPECT_EQ(c->controller.avoidance_margin, 2.0);
  EXPECT_EQ(c->controller.avoidance_horizon, 8.0);
  EXPECT_EQ(c->controller.avoidance_intruder_margin, 5.0);
  EXPECT_EQ(c->controller.avoidance_intruder_turn_rate, 0.3);
  EXPECT_EQ(ControllerOptions{}.avoidance_intruder_turn_rate, 0.2);  // the default
  EXPECT_TRUE(c->controller.avoidance_reciprocal);
  auto expect_error = [&](const std::string& controller, const std::string& expected) {
    Error e;
    EXPECT_FALSE(ParseSimulationConfig(head + controller, "bad.yaml", &e).has_value());
    EXPECT_NE(e.ToString().find(expected), std::string::npos) << e;
  };
  expect_error("controller: {avoidance_horizon: 40}\n",
               "bad.yaml:4:33: avoidance_horizon must be at most 30 seconds");
  expect_error("controller: {separation_distance: -1}\n", "bad.yaml:4:35:");
  expect_error("controller: {avoidance_intruder_turn_rate: -0.1}\n", "bad.yaml:4:44:");
  expect_error("controller: {avoidance: maybe}\n", "bad.yaml:4:25: avoidance must be true or false");
  ControllerOptions options;
  options.avoidance_margin = -1.0;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("avoidance_margin"), std::string::npos) << why;
}

}  // namespace
}  // namespace sim
}  // namespace mtmr
