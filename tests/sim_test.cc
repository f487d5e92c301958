// The convoy simulation (docs/simulation.md, "Tests").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "geometry/geometry.h"
#include "mtmr/simulation.h"
#include "sim/orbit.h"

namespace mtmr {
namespace sim {
namespace {

const std::string kConvoy = std::string(MTMR_SOURCE_DIR) + "/data/scenarios/convoy.yaml";

const SimulationConfig& Convoy() {
  static const SimulationConfig* config = [] {
    Error error;
    std::optional<SimulationConfig> c = LoadSimulationConfig(kConvoy, &error);
    EXPECT_TRUE(c.has_value()) << error;
    return new SimulationConfig(*c);
  }();
  return *config;
}

const SimulationResult& ConvoyRun() {
  static const SimulationResult* result = new SimulationResult(RunSimulation(Convoy(), {}));
  return *result;
}

TEST(SimulationTest, VehiclesTwoAndThreeMultitask) {
  const SimulationMetrics& m = ConvoyRun().metrics;
  EXPECT_GT(m.intruder_ticks, 0);
  EXPECT_GT(m.multitask_fraction(), 0.3) << m;
  EXPECT_EQ(m.multitaskers, (std::vector<std::string>{"v2", "v3"})) << m;
  // A monitoring task exists only while its intruder is near the convoy
  // (monitor_release_range), and then an escort holds it: some robot holds
  // two tasks on at least 90 % of the ticks with an assigned monitoring task.
  int monitored = 0, multitasking = 0;
  for (const TickRecord& t : ConvoyRun().ticks) {
    std::map<std::string, int> load;
    bool any = false;
    for (const TaskStatus& s : t.tasks) {
      for (const std::string& r : s.robots) ++load[r];
      any = any || (s.type == "monitor" && !s.robots.empty());
    }
    if (!any) continue;
    ++monitored;
    multitasking += std::any_of(load.begin(), load.end(), [](const auto& l) { return l.second >= 2; });
  }
  EXPECT_GT(monitored, 100);
  EXPECT_GE(multitasking, 0.9 * monitored) << multitasking << " of " << monitored;
  // The paper's assignment: escort to v2, v3, v4; relay to v7; the
  // intruders to v2 and v3, one each.
  bool saw_both = false;
  for (const TickRecord& t : ConvoyRun().ticks) {
    std::map<std::string, std::vector<std::string>> who;
    for (const TaskStatus& s : t.tasks) who[s.id] = s.robots;
    EXPECT_EQ(who["escort"], (std::vector<std::string>{"v2", "v3", "v4"}));
    EXPECT_EQ(who["relay"], (std::vector<std::string>{"v7"}));
    if (who.count("monitor-v5") && who.count("monitor-v6")) {
      saw_both = true;
      EXPECT_NE(who["monitor-v5"], who["monitor-v6"]);
    }
    EXPECT_TRUE(t.compatible);
  }
  EXPECT_TRUE(saw_both);
}

TEST(SimulationTest, EscortHolds) {
  const SimulationMetrics& m = ConvoyRun().metrics;
  ASSERT_GT(m.escort_ticks, 0);
  EXPECT_GE(m.escort_fraction(), 0.95) << m;
}

TEST(SimulationTest, RelayHolds) {
  const SimulationMetrics& m = ConvoyRun().metrics;
  ASSERT_GT(m.relay_ticks, 0);
  EXPECT_GE(m.relay_fraction(), 0.90) << m;  // issue 14: relay >= 0.90 with AMASE aircraft
}

// What the log's "constraints" re-check at the observed positions says: for
// each monitoring task, the ticks it exists (assigned) and those on which all
// its constraints (range and sight to the intruder) hold.
TEST(SimulationTest, MonitoringConstraintsHold) {
  std::map<std::string, std::pair<int, int>> ticks;  // task -> (exists, holds)
  for (const TickRecord& t : ConvoyRun().ticks) {
    for (const TaskStatus& s : t.tasks) {
      if (s.type != "monitor") continue;
      int kinds = 0;
      bool holds = !s.robots.empty();
      for (const ConstraintReport& r : t.holds) {
        if (r.task != s.id) continue;
        EXPECT_TRUE(r.kind == "range" || r.kind == "sight") << r.kind;
        ++kinds;
        holds = holds && r.satisfied;
      }
      // Range and sight (the shipped scenario asks for line of sight).
      if (!s.robots.empty()) {
        EXPECT_EQ(kinds, 2) << s.id << " at " << t.time;
      }
      ++ticks[s.id].first;
      ticks[s.id].second += holds && kinds == 2;
    }
  }
  ASSERT_EQ(ticks.size(), 2u);
  for (const auto& [id, count] : ticks) {
    ASSERT_GT(count.first, 0) << id;
    EXPECT_GE(static_cast<double>(count.second) / count.first, 0.80)
        << id << ": " << count.second << "/" << count.first << " ticks hold";
  }
}

TEST(SimulationTest, NoCollisions) {
  EXPECT_GE(ConvoyRun().metrics.min_separation_margin, 0.0) << ConvoyRun().metrics;
}

TEST(SimulationTest, Deterministic) {
  const SimulationResult again = RunSimulation(Convoy(), {});
  EXPECT_EQ(LogJsonl(again), LogJsonl(ConvoyRun()));
  EXPECT_EQ(MarginsCsv(again), MarginsCsv(ConvoyRun()));
  EXPECT_EQ(AnimationSvg(Convoy(), again, 10.0), AnimationSvg(Convoy(), ConvoyRun(), 10.0));
  EXPECT_EQ(SnapshotSvg(Convoy(), again, 200), SnapshotSvg(Convoy(), ConvoyRun(), 200));
}

TEST(SimulationTest, IntrudersComeAndGo) {
  const SimulationResult& r = ConvoyRun();
  std::vector<std::string> events;
  for (const TickRecord& t : r.ticks)
    for (const std::string& e : t.events)
      if (e.rfind("detected", 0) == 0 || e.rfind("removed", 0) == 0) events.push_back(e);
  EXPECT_EQ(events.size(), 4u);
  EXPECT_EQ(r.ticks.back().tasks.size(), 2u);  // both intruders left
}

TEST(SimulationTest, ControllerReadsObservedStates) {
  // A bridge feeds states and reads goals: a stationary observation twice
  // gives the same goals, and every controlled vehicle gets one.
  Controller controller(Convoy());
  KinematicWorld world(Convoy());
  const TickRecord& first = controller.Step(world.State());
  EXPECT_EQ(first.realize_status, "realized");
  EXPECT_EQ(controller.goals().size(), 4u);
  for (const char* id : {"v2", "v3", "v4", "v7"}) EXPECT_TRUE(controller.goals().count(id));
}

TEST(SimulationTest, ControllerToleratesAVehicleMissingFromTheObservation) {
  // The header promises that entities missing from `observed` count as
  // absent: a bridge that has not yet heard from v3 must not crash the tick.
  Controller controller(Convoy());
  KinematicWorld world(Convoy());
  WorldState observed = world.State();
  observed.entities.erase(
      std::remove_if(observed.entities.begin(), observed.entities.end(),
                     [](const EntityState& e) { return e.id == "v3"; }),
      observed.entities.end());
  const TickRecord& record = controller.Step(observed);
  bool reported = false;
  for (const ConstraintReport& r : record.holds)
    if (r.kind == "observed") {
      reported = true;
      EXPECT_FALSE(r.satisfied);
    }
  EXPECT_TRUE(reported);
}

TEST(SimulationTest, SteeringRespectsTheModel) {
  VehicleModel model;
  EntityState s{"v", {0, 0}, 0.0, 12.0, true};
  for (int k = 0; k < 400; ++k) {
    const EntityState next = SteerTowards(s, model, {0, 500}, {0, 0}, 0.1);
    double turn = std::fabs(next.heading - s.heading);
    if (turn > M_PI) turn = 2 * M_PI - turn;
    EXPECT_LE(turn, model.max_turn_rate * 0.1 + 1e-12);
    EXPECT_GE(next.speed, model.min_speed);
    EXPECT_LE(next.speed, model.max_speed);
    s = next;
  }
  // It reached the goal and circles it (it cannot hover).
  EXPECT_LT(Norm(s.position - Vec2{0, 500}), model.loiter_radius * 1.5);
}

// The goals of issue 14 on the main job (OpenAMASE-true aircraft, orbit
// motion): summary.json's held fractions.
TEST(SimulationTest, HeldFractionsMeetTheGoals) {
  ASSERT_EQ(Convoy().vehicles[1].model.kind, VehicleKind::kAmase);
  ASSERT_EQ(Convoy().controller.motion, Motion::kOrbit);
  const std::vector<TaskHeld> held = HeldFractions(ConvoyRun().ticks);
  std::map<std::string, TaskHeld> by_id;
  for (const TaskHeld& t : held) by_id[t.id] = t;
  ASSERT_EQ(held.size(), 4u);
  EXPECT_GE(by_id["escort"].held_fraction(), 0.90) << by_id["escort"].held << "/" << by_id["escort"].ticks;
  EXPECT_GE(by_id["relay"].held_fraction(), 0.90) << by_id["relay"].held << "/" << by_id["relay"].ticks;
  for (const char* id : {"monitor-v5", "monitor-v6"}) {
    ASSERT_GT(by_id[id].ticks, 80) << id;  // while within 650 m of the convoy
    EXPECT_GE(by_id[id].held_fraction(), 0.85) << id << ": " << by_id[id].held << "/" << by_id[id].ticks;
  }
  // summary.json says the same.
  const std::string json = SummaryJson(held);
  EXPECT_NE(json.find("\"tasks\":[{"), std::string::npos) << json;
  EXPECT_NE(json.find("\"id\":\"escort\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"held_fraction\":"), std::string::npos) << json;
}

// The controller of issues 6 to 13 (goals, no orbits) under the same
// aircraft: they overshoot their goals and circle back through them, and the
// escort's centroid leaves its tolerance most of the time.  So the model can
// fail a controller.
TEST(SimulationTest, GoalControllerFailsWithAmaseAircraft) {
  SimulationConfig config = Convoy();
  config.controller.motion = Motion::kGoals;
  const SimulationResult result = RunSimulation(config, {});
  for (const TickRecord& t : result.ticks) EXPECT_TRUE(t.commands.empty());
  for (const TaskHeld& t : HeldFractions(result.ticks))
    if (t.id == "escort") {
      EXPECT_LT(t.held_fraction(), 0.5) << t.held << "/" << t.ticks;
    }
}

// Counted from the first tick the coalition met the task.
TEST(SimulationTest, HeldCounterStartsWhenTheTaskIsFirstMet) {
  auto tick = [](bool assigned, bool holds) {
    TickRecord t;
    TaskStatus s;
    s.id = "m";
    s.type = "monitor";
    if (assigned) s.robots = {"v2"};
    t.tasks.push_back(s);
    ConstraintReport r;
    r.task = "m";
    r.kind = "range";
    r.satisfied = holds;
    t.holds.push_back(r);
    return t;
  };
  const std::vector<TaskHeld> held =
      HeldFractions({tick(false, true), tick(true, false), tick(true, true), tick(true, false),
                     tick(true, true)});
  ASSERT_EQ(held.size(), 1u);
  EXPECT_EQ(held[0].ticks, 3);
  EXPECT_EQ(held[0].held, 2);
  EXPECT_NEAR(held[0].held_fraction(), 2.0 / 3.0, 1e-12);
}

// summary.json's additions (issue 28): accepted_at, each intruder's
// monitorable and monitored ticks, the closest approaches and the declined
// offers, from hand-made ticks.
SimulationConfig CoverageConfig() {
  SimulationConfig config;
  config.area = {{0, 0}, {1000, 1000}};
  VehicleSpec convoy;
  convoy.id = "c";
  convoy.controlled = false;
  convoy.radius = 5;
  VehicleSpec robot;
  robot.id = "r";
  robot.radius = 3;
  VehicleSpec intruder;
  intruder.id = "i";
  intruder.controlled = false;
  intruder.radius = 3;
  convoy.ground = true;
  VehicleSpec station;
  station.id = "s";
  station.controlled = false;
  station.ground = true;
  station.radius = 5;
  config.vehicles = {convoy, robot, intruder, station};
  TaskSpec escort;
  escort.id = "escort";
  escort.at_entity = "c";
  config.tasks = {escort};
  config.monitoring.targets = {"i"};
  config.monitoring.detection_range = 600;
  return config;
}

// One tick at `time`: the convoy at (100, 100), the robot at `robot`, the
// intruder at `intruder` (absent when not given), the station at (100, 90);
// the monitoring task exists when `monitor` is "assigned" or "pending" and
// its one constraint holds when `holds`.
TickRecord CoverageTick(double time, Vec2 robot, std::optional<Vec2> intruder,
                        const std::string& monitor, bool holds) {
  TickRecord t;
  t.time = time;
  t.observed.time = time;
  t.observed.entities = {{"c", {100, 100}, 0, 0, true},
                         {"r", robot, 0, 25, true},
                         {"i", intruder.value_or(Vec2{0, 0}), 0, 15, intruder.has_value()},
                         {"s", {100, 90}, 0, 0, true}};
  if (monitor != "none") {
    TaskStatus s;
    s.id = "monitor-i";
    s.type = "monitor";
    s.target = "i";
    if (monitor == "assigned") s.robots = {"r"};
    t.tasks.push_back(s);
    ConstraintReport r;
    r.task = "monitor-i";
    r.kind = "range";
    r.satisfied = holds;
    t.holds.push_back(r);
  }
  return t;
}

TEST(RunSummary, CoverageCountsFromTheFirstMonitorableTickNotFromTheFirstHeld) {
  const SimulationConfig config = CoverageConfig();
  std::vector<TickRecord> ticks = {
      CoverageTick(0.0, {300, 300}, std::nullopt, "none", false),     // absent
      CoverageTick(0.5, {300, 300}, Vec2{900, 900}, "none", false),   // 1131 m: too far
      CoverageTick(1.0, {300, 300}, Vec2{500, 100}, "none", false),   // monitorable, no task
      CoverageTick(1.5, {300, 300}, Vec2{500, 100}, "pending", true), // no coalition
      CoverageTick(2.0, {300, 300}, Vec2{500, 100}, "assigned", false),
      CoverageTick(2.5, {300, 300}, Vec2{500, 100}, "assigned", true),
      CoverageTick(3.0, {300, 300}, Vec2{1100, 100}, "assigned", true),  // outside the area
  };
  const RunSummary summary = Summarize(config, ticks);
  ASSERT_EQ(summary.intruders.size(), 1u);
  EXPECT_EQ(summary.intruders[0].target, "i");
  EXPECT_EQ(summary.intruders[0].monitorable_ticks, 4);
  EXPECT_EQ(summary.intruders[0].monitored_ticks, 1);
  EXPECT_NEAR(summary.intruders[0].coverage(), 0.25, 1e-12);
  // held_fraction keeps its definition: from the first tick it held.
  ASSERT_EQ(summary.tasks.size(), 1u);
  EXPECT_EQ(summary.tasks[0].ticks, 2);
  EXPECT_EQ(summary.tasks[0].held, 2);
  ASSERT_TRUE(summary.tasks[0].accepted_at.has_value());
  EXPECT_EQ(*summary.tasks[0].accepted_at, 2.0);
}

TEST(RunSummary, ClosestApproachNamesThePairAndTimeAndSkipsGroundVehiclesForAircraft) {
  const SimulationConfig config = CoverageConfig();
  const RunSummary summary =
      Summarize(config, {CoverageTick(0.0, {300, 300}, Vec2{320, 300}, "none", false),
                         CoverageTick(0.5, {300, 300}, Vec2{310, 300}, "none", false)});
  // Any two vehicles: the convoy and the station, 10 m apart less 5 + 5.
  ASSERT_TRUE(summary.closest_approach.has_value());
  EXPECT_EQ(*summary.closest_approach, (ClosestApproach{0.0, "c", "s", 0.0}));
  // Aircraft (not `ground`): the robot and the intruder at 0.5 s.
  ASSERT_TRUE(summary.closest_aircraft_approach.has_value());
  EXPECT_EQ(*summary.closest_aircraft_approach, (ClosestApproach{4.0, "r", "i", 0.5}));
  const std::string json = SummaryJson(summary);
  EXPECT_NE(json.find("\"closest_aircraft_approach\":{\"between\":[\"r\",\"i\"],\"clearance\":4.0,"
                      "\"time\":0.5}"),
            std::string::npos)
      << json;
  EXPECT_NE(json.find("\"monitorable_ticks\":2"), std::string::npos) << json;
}

TEST(RunSummary, DeclinedOffersGoToTheLogAndTheSummaryWithTheirTime) {
  TickRecord t = CoverageTick(7.5, {300, 300}, Vec2{500, 100}, "pending", false);
  t.declined = {{"monitor-i", "no robot can hold it with the escort"}};
  const std::string line = TickToJson(t);
  EXPECT_NE(line.find("\"declined\":[{\"reason\":\"no robot can hold it with the escort\","
                      "\"task\":\"monitor-i\"}]"),
            std::string::npos)
      << line;
  const RunSummary summary = Summarize(CoverageConfig(), {t});
  ASSERT_EQ(summary.declined.size(), 1u);
  EXPECT_EQ(summary.declined[0],
            (DeclinedAt{"monitor-i", 7.5, "no robot can hold it with the escort"}));
  const std::string json = SummaryJson(summary);
  EXPECT_NE(json.find("\"declined\":[{\"reason\":\"no robot can hold it with the escort\","
                      "\"task\":\"monitor-i\",\"time\":7.5}]"),
            std::string::npos)
      << json;
  // Never accepted: accepted_at is null.
  EXPECT_NE(json.find("\"accepted_at\":null"), std::string::npos) << json;
}

// The shipped convoy: every intruder is monitorable for a while and mostly
// monitored; the fields are in the file.
TEST(RunSummary, ConvoyIntrudersAreMonitoredMostOfTheTimeTheyMatter) {
  const RunSummary summary = Summarize(Convoy(), ConvoyRun().ticks);
  ASSERT_EQ(summary.intruders.size(), 2u);
  for (const IntruderCoverage& c : summary.intruders) {
    EXPECT_GT(c.monitorable_ticks, 40) << c;
    EXPECT_LE(c.monitored_ticks, c.monitorable_ticks) << c;
    EXPECT_GT(c.coverage(), 0.5) << c;
  }
  for (const TaskHeld& t : summary.tasks) EXPECT_TRUE(t.accepted_at.has_value()) << t;
  // The closest approach of aircraft is the metrics' smallest separation
  // margin (the convoy and the station are `ground`).
  ASSERT_TRUE(summary.closest_aircraft_approach.has_value());
  EXPECT_NEAR(summary.closest_aircraft_approach->clearance,
              ConvoyRun().metrics.min_separation_margin, 1e-9);
  ASSERT_TRUE(summary.closest_approach.has_value());
  EXPECT_GE(summary.closest_aircraft_approach->clearance, summary.closest_approach->clearance);
}

// OpenAMASE's KinematicFlight: the bank follows the heading error at most
// 60 deg/s up to max_bank, the turn rate is g tan(bank) / airspeed, the
// airspeed stays in [min_speed, max_speed].
TEST(AmaseModel, TurnsLikeKinematicFlight) {
  VehicleModel model;
  model.kind = VehicleKind::kAmase;
  model.min_speed = 15;
  model.nominal_speed = 25;
  model.max_speed = 40;
  model.max_bank = M_PI / 4;
  ASSERT_TRUE(model.IsValid(nullptr));
  EntityState s{"v", {0, 0}, 0.0, 25.0, true};
  AmaseFlight flight;
  flight.command_heading = M_PI / 2;  // a left turn of 90 degrees
  flight.command_speed = 50;          // above max_speed
  flight.initialized = true;
  double previous_bank = 0.0;
  double largest_rate = 0.0;
  const double h = VehicleModel::kAmaseFrame;
  for (int k = 0; k < 300; ++k) {
    const EntityState next = AmaseFrame(s, model, &flight, h);
    EXPECT_LE(std::abs(flight.bank), model.max_bank + 1e-12);
    EXPECT_LE(std::abs(flight.bank - previous_bank), VehicleModel::kAmaseMaxBankRate * h + 1e-12);
    EXPECT_LE(next.speed, model.max_speed);
    double turn = std::remainder(next.heading - s.heading, 2 * M_PI);
    EXPECT_NEAR(turn, 9.8 * std::tan(flight.bank) / s.speed * h, 1e-9);
    largest_rate = std::max(largest_rate, turn / h);
    previous_bank = flight.bank;
    s = next;
  }
  EXPECT_NEAR(s.heading, M_PI / 2, 0.01);
  EXPECT_DOUBLE_EQ(s.speed, 40.0);
  // The tightest turn: g tan(45 deg) / 25 m/s = 0.392 rad/s at most (the
  // speed grows while turning, so a little less).
  EXPECT_LE(largest_rate, 9.8 / 25.0 + 1e-9);
  EXPECT_GT(largest_rate, 0.3);
  EXPECT_NEAR(model.TurnRadius(25.0), 625.0 / 9.8, 1e-9);
}

// Given only a goal, AMASE's waypoint follower flies at it and cannot stop:
// it passes over, holds its heading out to two turn radii and turns back.
TEST(AmaseModel, WaypointFollowerOvershootsAndCirclesBack) {
  const std::string text =
      "simulation: {time_step: 0.5, duration: 120, area: {min: [-2000, -2000], max: [2000, 2000]}}\n"
      "vehicle_model: {type: amase, min_speed: 15, nominal_speed: 25, max_speed: 40, max_bank: 0.7854}\n"
      "vehicles:\n  - {id: a, start: [-800, 0], heading: 0, speed: 25}\n";
  Error error;
  const std::optional<SimulationConfig> config = ParseSimulationConfig(text, "t.yaml", &error);
  ASSERT_TRUE(config) << error;
  KinematicWorld world(*config);
  const std::map<std::string, Vec2> goals = {{"a", {0, 0}}};
  double nearest_late = 1e9, farthest_late = 0;
  for (int k = 0; k < 240; ++k) {
    world.Advance(goals, 0.5);
    const EntityState a = world.State().entities[0];
    EXPECT_GE(a.speed, 15.0 - 1e-9);
    if (k >= 80) {
      nearest_late = std::min(nearest_late, Norm(a.position));
      farthest_late = std::max(farthest_late, Norm(a.position));
    }
  }
  const double r = 625.0 / 9.8;  // turn radius at 25 m/s, 45 degrees
  EXPECT_LT(nearest_late, 0.5 * r);    // it keeps coming back over the goal
  EXPECT_GT(farthest_late, 2.0 * r);   // ... and goes out past two turn radii
  EXPECT_LT(farthest_late, 5.0 * r);
}

// command_delay: a tick's flight command acts that long after the tick;
// until then the aircraft flies the previous one (here: straight on).
TEST(AmaseModel, CommandDelayHoldsThePreviousCommand) {
  auto run = [](double delay) {
    const std::string text =
        "simulation: {time_step: 0.5, duration: 10, area: {min: [-2000, -2000], max: [2000, 2000]}}\n"
        "vehicle_model: {type: amase, min_speed: 15, nominal_speed: 25, max_speed: 40, "
        "max_bank: 0.7854, command_delay: " + std::to_string(delay) + "}\n"
        "vehicles:\n  - {id: a, start: [0, 0], heading: 0, speed: 25}\n";
    Error error;
    const std::optional<SimulationConfig> config = ParseSimulationConfig(text, "t.yaml", &error);
    EXPECT_TRUE(config) << error;
    KinematicWorld world(*config);
    std::vector<EntityState> states;
    // Tick 0: straight on; tick 1: turn left (north).
    world.Advance({}, {{"a", FlightCommand{0.0, 25.0}}}, 0.5);
    states.push_back(world.State().entities[0]);
    world.Advance({}, {{"a", FlightCommand{M_PI / 2, 25.0}}}, 0.5);
    states.push_back(world.State().entities[0]);
    world.Advance({}, {{"a", FlightCommand{M_PI / 2, 25.0}}}, 0.5);
    states.push_back(world.State().entities[0]);
    return states;
  };
  const std::vector<EntityState> at_once = run(0.0);
  const std::vector<EntityState> late = run(0.5);
  const std::vector<EntityState> frames = run(2.0 / 30.0);
  // At once: the turn starts in the second tick.
  EXPECT_GT(at_once[1].heading, 0.05);
  // Half a second late: the second tick still flies straight east, the
  // turn starts in the third.
  EXPECT_NEAR(late[1].heading, 0.0, 1e-12);
  EXPECT_NEAR(late[1].position.y, 0.0, 1e-9);
  EXPECT_NEAR(late[1].position.x, 25.0, 1e-9);
  EXPECT_GT(late[2].heading, 0.05);
  // Two frames late: in between.
  EXPECT_GT(frames[1].heading, 0.0);
  EXPECT_LT(frames[1].heading, at_once[1].heading);
  EXPECT_EQ(at_once[0], late[0]);  // the first command equals the initial course
  Error error;
  EXPECT_FALSE(ParseSimulationConfig(
      "simulation: {area: {min: [0, 0], max: [1, 1]}}\n"
      "vehicle_model: {type: agile, command_delay: 0.1}\nvehicles: [{id: a}]\n",
      "t.yaml", &error));
  EXPECT_NE(error.ToString().find("command_delay is a parameter of the amase model only"),
            std::string::npos)
      << error;
}

// The latency changes the main job's outcome: with the commands half a
// second late (the bridge's --tick next) the relay holds on fewer ticks
// than with the file's command_delay (the measured latency of --tick
// complete), so `mtmr simulate` no longer flatters a late bridge.
TEST(SimulationTest, LatencyChangesTheOutcome) {
  SimulationConfig late = Convoy();
  ASSERT_LT(late.vehicles[1].model.command_delay, 0.2);
  for (VehicleSpec& v : late.vehicles)
    if (v.controlled) v.model.command_delay = 0.5;
  const SimulationResult result = RunSimulation(late, {});
  std::map<std::string, TaskHeld> now, then;
  for (const TaskHeld& t : HeldFractions(ConvoyRun().ticks)) now[t.id] = t;
  for (const TaskHeld& t : HeldFractions(result.ticks)) then[t.id] = t;
  EXPECT_LT(then["relay"].held, now["relay"].held);
  EXPECT_FALSE(result.ticks.back().observed == ConvoyRun().ticks.back().observed);
}

// A transit whose straight way crosses an obstacle goes round it, over the
// corner of the shorter way; a clear way, or none at all, is straight.
TEST(Orbits, TransitGoesRoundObstacles) {
  Obstacle square;
  square.polygon = {{-100, -100}, {100, -100}, {100, 100}, {-100, 100}};
  const geometry::ObstacleMap map({{square.polygon, {}}});
  const std::vector<Vec2> corners = Inflate(square, 5.0).polygon;
  ASSERT_EQ(corners.size(), 4u);
  // Clear: straight at the goal.
  EXPECT_EQ(TransitWaypoint(map, corners, {-300, 200}, {300, 200}), (Vec2{300, 200}));
  // Blocked, the north side shorter: the first corner is the north-west one.
  const Vec2 via = TransitWaypoint(map, corners, {-300, 50}, {300, 50});
  EXPECT_NEAR(via.x, -105.0, 1e-6);
  EXPECT_NEAR(via.y, 105.0, 1e-6);
  EXPECT_FALSE(map.SegmentBlocked({-300, 50}, via, nullptr));
  // From the corner on, the next one (north-east), then the goal.
  const Vec2 next = TransitWaypoint(map, corners, via, {300, 50});
  EXPECT_NEAR(next.x, 105.0, 1e-6);
  EXPECT_NEAR(next.y, 105.0, 1e-6);
  EXPECT_EQ(TransitWaypoint(map, corners, next, {300, 50}), (Vec2{300, 50}));
  // From inside the obstacle there is no way round: straight.
  EXPECT_EQ(TransitWaypoint(map, corners, {0, 0}, {300, 50}), (Vec2{300, 50}));
}

// Accept only what can be held (issue 28): with the prediction on and a
// centre speed limit the monitoring escort cannot meet, the monitoring
// tasks are declined with a reason naming the robot and the speed, the
// decline is in the tick's record (log.jsonl, summary.json), and the task
// is offered again reoffer_period later.
TEST(SimulationTest, DeclinesAMonitoringTaskThatCannotBeHeldWithItsReason) {
  SimulationConfig config = Convoy();
  config.controller.prediction_horizon = 40.0;
  config.controller.prediction_centre_speed = 10.0;
  SimulationOptions options;
  options.seconds = 120.0;
  const SimulationResult result = RunSimulation(config, options);
  std::vector<std::pair<double, DeclinedTask>> declined;
  for (const TickRecord& tick : result.ticks)
    for (const DeclinedTask& d : tick.declined) declined.emplace_back(tick.time, d);
  ASSERT_GE(declined.size(), 2u);
  EXPECT_EQ(declined[0].second.task, "monitor-v5");
  EXPECT_NE(declined[0].second.reason.find("would move at"), std::string::npos)
      << declined[0].second.reason;
  EXPECT_NE(declined[0].second.reason.find("limit 10.0"), std::string::npos);
  // Offered again, reoffer_period later.
  for (size_t i = 1; i < declined.size(); ++i) {
    if (declined[i].second.task != declined[0].second.task) continue;
    EXPECT_NEAR(declined[i].first - declined[0].first, config.controller.reoffer_period, 1e-9);
    break;
  }
  // Without the prediction the same task is accepted at once.
  const SimulationResult plain = RunSimulation(Convoy(), options);
  for (const TickRecord& tick : plain.ticks) EXPECT_TRUE(tick.declined.empty()) << tick.time;
}

// A centre moving at 60 % of the maximum airspeed (24 m/s, straight, then
// turning) is tracked (issue 28): with CirclingSpeed's relative speed the
// orbit reference stays inside the airspeed band and TrackOrbit holds an
// AMASE aircraft, started 300 m off, within 25 m of its reference after
// 60 s of convergence.  At the constant orbit_speed (25 m/s relative: up
// to 49 m/s over ground) it falls behind.
TEST(Orbits, TracksACentreMovingAtSixtyPercentOfMaxSpeed) {
  VehicleModel model;
  model.kind = VehicleKind::kAmase;
  model.min_speed = 15.0;
  model.nominal_speed = 25.0;
  model.max_speed = 40.0;
  const double w = 0.6 * model.max_speed;
  auto worst_error = [&](double relative_speed, double turn) {
    EntityState state;
    state.id = "v2";
    state.position = {-300.0, 0.0};
    state.speed = 25.0;
    AmaseFlight flight;
    OrbitReference reference;
    reference.radius = 100.0;
    reference.omega = relative_speed / reference.radius;
    double course = 0.5, worst = 0.0;
    const double tick = 0.5;
    for (int k = 0; k < 480; ++k) {
      const double t = k * tick;
      reference.centre_velocity = {w * std::cos(course), w * std::sin(course)};
      const FlightCommand command =
          TrackOrbit(state, model, reference, t, tick, 0.25, 25.0);
      flight.command_heading = command.heading;
      flight.command_speed = command.speed;
      flight.initialized = true;
      for (int f = 0; f < 15; ++f) state = AmaseFrame(state, model, &flight, tick / 15.0);
      // The centre moves on; the reference is re-anchored every tick.
      reference.centre = reference.centre + tick * reference.centre_velocity;
      reference.time = t + tick;
      course += turn * tick;
      if (t + tick >= 60.0)
        worst = std::max(worst, Norm(state.position - reference.Position(t + tick)));
    }
    return worst;
  };
  const double adaptive = CirclingSpeed(w, model, 25.0, 2.0);
  EXPECT_GT(adaptive, 0.0);
  EXPECT_LT(adaptive, w - model.min_speed);
  for (const double turn : {0.0, 0.01}) {  // rad/s of the centre's course
    EXPECT_LT(worst_error(adaptive, turn), 25.0) << "turn " << turn;
    EXPECT_GT(worst_error(25.0, turn), 100.0) << "turn " << turn;
  }
}

void ExpectError(const std::string& text, const std::string& expected) {
  Error error;
  EXPECT_FALSE(ParseSimulationConfig(text, "bad.yaml", &error).has_value()) << text;
  EXPECT_NE(error.ToString().find(expected), std::string::npos) << error;
}

TEST(SimulationTest, BadConfigIsLocated) {
  const std::string head = "simulation: {area: {min: [0, 0], max: [10, 10]}}\n";
  ExpectError("", "bad.yaml: file is empty");
  ExpectError("simulation: [\n", "bad.yaml:");
  ExpectError(head + "vehicles:\n  - {id: v2, start: [1, 1], speed: fast}\n",
              "bad.yaml:3:36: speed of vehicle v2 must be a number");
  ExpectError(head + "vehicles:\n  - {id: v2, start: [1, 1]}\n  - {id: v2, start: [2, 2]}\n",
              "bad.yaml:4:10: id 'v2' is used twice");
  ExpectError(head + "vehicles:\n  - {id: v2, start: [1, 1]}\n"
                     "tasks:\n  - {id: e, type: centroid, at: v9, tolerance: 1}\n",
              "bad.yaml:5:33: at of task e: no vehicle 'v9'");
  ExpectError(head + "vehicles:\n  - {id: v2, start: [1, 1], colour: red, wings: 2}\n",
              "bad.yaml:3:42: vehicle: unknown key 'wings'");
  ExpectError(head + "vehicles:\n  - {id: v2, start: [1, 1]}\n"
                     "obstacles:\n  - {id: o, polygon: [[0, 0], [1, 1], [1, 0], [0, 1]]}\n",
              "bad.yaml:5:22: obstacle o: outer boundary is not simple");
  ExpectError(head + "vehicles:\n  - {id: v2, start: [1, 1]}\nmonitoring: {targets: [v2]}\n",
              "bad.yaml:4:24: monitoring target: vehicle 'v2' is controlled");
  ExpectError(head + "vehicles:\n  - {id: \"v 2\", start: [1, 1]}\n",
              "bad.yaml:3:10: vehicle id 'v 2' is not a valid id");
  ExpectError(head + "vehicles:\n  - {id: v2, start: [1, 1]}\n"
                     "tasks:\n  - {id: \"e/1\", type: centroid, at: [1, 1], tolerance: 1}\n",
              "bad.yaml:5:10: task id 'e/1' is not a valid id");
  ExpectError(head + "controller: {goal_speed_fraction: 1.5}\n",
              "goal_speed_fraction must be at most 1");
  ExpectError(head + "controller: {motion: hover}\n", "motion must be 'goals' or 'orbit'");
  ExpectError(head + "vehicle_model: {type: amase, loiter_radius: 30}\nvehicles: []\n",
              "loiter_radius is not a parameter of the amase model");
  ExpectError(head + "vehicle_model: {type: helicopter}\nvehicles: []\n",
              "vehicle model type must be 'agile' or 'amase'");
  Error error;
  EXPECT_FALSE(LoadSimulationConfig("/nonexistent/convoy.yaml", &error));
  EXPECT_NE(error.message.find("cannot read"), std::string::npos);
}

}  // namespace
}  // namespace sim
}  // namespace mtmr
