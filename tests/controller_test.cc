// The controller's motion options of issue 28 (docs/simulation.md,
// "Reachable plans", "Monitoring range", "Pacing"): plans bounded by what
// the orbits can follow, monitoring tasks only while their intruder is near
// the convoy, re-plan jumps absorbed by the pacing, and the offer test's
// own start count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "mtmr/mission.h"
#include "generated_mission.h"
#include "mtmr/simulation.h"
#include "sim/orbit.h"

namespace mtmr {
namespace sim {
namespace {

const std::string kConvoy = std::string(MTMR_SOURCE_DIR) + "/data/scenarios/convoy.yaml";

// The motion options off: the controller of convoy.yaml before issue 28's
// reachable plans.
void MotionOptionsOff(ControllerOptions* o) {
  o->plan_centre_speed = 0.0;
  o->goal_jump_speed = 0.0;
  o->monitor_offer_range = 0.0;
  o->monitor_release_range = 0.0;
  o->offer_max_starts = 0;
  o->relaxed_range_plan_fraction = 0.0;
  o->slow_turn_angle = 0.0;
  o->free_orbit_radius = 0.0;
  o->free_orbit_speed = 0.0;
  o->transit_speed = 0.0;
  o->offer_reach = 0.0;
}

// The robots the relay is assigned to after the first tick of `config`.
std::vector<std::string> RelayRobotsAtFirstTick(const SimulationConfig& config) {
  SimulationOptions options;
  options.seconds = 0.5;
  const SimulationResult result = RunSimulation(config, options);
  for (const TaskStatus& task : result.ticks.front().tasks)
    if (task.id == "relay") return task.robots;
  return {};
}

const EntityState& Observed(const TickRecord& tick, const std::string& id) {
  const EntityState* e = tick.observed.Find(id);
  EXPECT_NE(e, nullptr) << id << " at " << tick.time;
  static const EntityState kNone;
  return e ? *e : kNone;
}

TEST(ControllerOptions, IsValidRejectsAReleaseRangeBelowTheOfferRangeAndNegativeValues) {
  ControllerOptions o;
  std::string error;
  EXPECT_TRUE(o.IsValid(&error)) << error;
  o.monitor_offer_range = 600;
  o.monitor_release_range = 650;
  EXPECT_TRUE(o.IsValid(&error)) << error;
  o.monitor_release_range = 500;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_EQ(error, "monitor_release_range must not be below monitor_offer_range");
  o.monitor_release_range = 0;  // off: any offer range
  EXPECT_TRUE(o.IsValid(&error)) << error;
  o.plan_centre_speed = -1;
  EXPECT_FALSE(o.IsValid(&error));
  o.plan_centre_speed = 16;
  o.offer_max_starts = -2;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_EQ(error, "offer_max_starts must not be negative");
}

TEST(ControllerOptions, AReleaseRangeBelowTheOfferRangeIsLocatedInTheFile) {
  const std::string text =
      "simulation: {area: {min: [0, 0], max: [10, 10]}}\n"
      "controller:\n"
      "  monitor_offer_range: 600\n"
      "  monitor_release_range: 500\n";
  Error error;
  EXPECT_FALSE(ParseSimulationConfig(text, "bad.yaml", &error));
  EXPECT_EQ(error.ToString(),
            "bad.yaml:4:26: monitor_release_range must not be below monitor_offer_range");
  EXPECT_FALSE(ParseSimulationConfig(
      "simulation: {area: {min: [0, 0], max: [10, 10]}}\ncontroller: {offer_max_starts: 2.5}\n",
      "bad.yaml", &error));
  EXPECT_EQ(error.ToString(), "bad.yaml:2:32: offer_max_starts must be an integer, not '2.5'");
  // 0 turns the relaxed plans off; above 1 is an error.
  EXPECT_TRUE(ParseSimulationConfig(
      "simulation: {area: {min: [0, 0], max: [10, 10]}}\n"
      "controller: {relaxed_range_plan_fraction: 0, relaxed_obstacle_plan_margin: 0}\n"
      "vehicles: [{id: a, start: [1, 1]}]\n",
      "ok.yaml", &error))
      << error;
  EXPECT_FALSE(ParseSimulationConfig(
      "simulation: {area: {min: [0, 0], max: [10, 10]}}\ncontroller: {relaxed_range_plan_fraction: 1.5}\n",
      "bad.yaml", &error));
  EXPECT_EQ(error.ToString(), "bad.yaml:2:43: relaxed_range_plan_fraction must be at most 1");
}

// A monitoring task exists only while its intruder is within the release
// range of the convoy, and is created only within the offer range; the
// removal is an event with its reason.
TEST(MonitoringRange, TasksExistOnlyWhileTheIntruderIsNearTheConvoy) {
  SimulationConfig config = Generated(1);
  config.controller.monitor_offer_range = 600;
  config.controller.monitor_release_range = 650;
  const SimulationResult result = RunSimulation(config, {});
  std::set<std::string> previous;
  int created = 0, released = 0;
  for (const TickRecord& tick : result.ticks) {
    std::set<std::string> now;
    const Vec2 convoy = Observed(tick, "v1").position;
    for (const TaskStatus& task : tick.tasks) {
      if (task.type != "monitor") continue;
      now.insert(task.id);
      const double d = Norm(Observed(tick, task.target).position - convoy);
      EXPECT_LE(d, 650.0) << task.id << " at " << tick.time;
      if (!previous.count(task.id)) {
        ++created;
        EXPECT_LE(d, 600.0) << task.id << " created at " << tick.time;
      }
    }
    for (const std::string& event : tick.events)
      released += event.find("is beyond monitor_release_range") != std::string::npos;
    previous = now;
  }
  EXPECT_GE(created, 2);
  EXPECT_GE(released, 1);
  // Off, a task lives from detection (by any aircraft) until its intruder
  // leaves the area: somewhere it is farther than 650 m from the convoy.
  MotionOptionsOff(&config.controller);
  const SimulationResult off = RunSimulation(config, {});
  double farthest = 0.0;
  for (const TickRecord& tick : off.ticks)
    for (const TaskStatus& task : tick.tasks)
      if (task.type == "monitor")
        farthest = std::max(farthest, Norm(Observed(tick, task.target).position -
                                           Observed(tick, "v1").position));
  EXPECT_GT(farthest, 650.0);
}

// With plan_centre_speed every centre of a centroid task's robot in a
// "reachable" or "standing" plan is within plan_centre_speed x time_step of
// its last goal, so its goal (the
// plan plus the pacing offset, which shrinks by at most goal_rate x
// time_step, or within the goal_speed_fraction budget) moves at most
// (plan_centre_speed + goal_rate) x time_step or the budget per tick.
// Without it, goals jump further.
TEST(ReachablePlans, MoveNoGoalFasterThanTheBoundAllows) {
  SimulationConfig config = Generated(1);
  config.controller.plan_centre_speed = 16;
  SimulationOptions options;
  options.seconds = 120.0;
  const double dt = config.time_step;
  auto largest_step = [&](const SimulationResult& result, int* bounded) {
    double largest = 0.0;
    for (size_t k = 1; k < result.ticks.size(); ++k) {
      const TickRecord& tick = result.ticks[k];
      if (tick.plan_bound != "reachable" && tick.plan_bound != "standing") continue;
      if (tick.goals_kept) continue;
      ++*bounded;
      for (const TaskStatus& task : tick.tasks) {
        if (task.type != "centroid") continue;  // only phase-locked robots are bound
        for (const std::string& id : task.robots) {
          const auto g = tick.goals.find(id);
          const auto old = result.ticks[k - 1].goals.find(id);
          if (g != tick.goals.end() && old != result.ticks[k - 1].goals.end())
            largest = std::max(largest, Norm(g->second - old->second));
        }
      }
    }
    return largest;
  };
  const SimulationResult bounded_run = RunSimulation(config, options);
  int bounded = 0;
  const double bound =
      std::max((config.controller.plan_centre_speed + config.controller.goal_rate) * dt,
               config.controller.goal_speed_fraction * 40.0 * dt) +
      1e-6;
  EXPECT_LE(largest_step(bounded_run, &bounded), bound);
  EXPECT_GE(bounded, static_cast<int>(0.8 * bounded_run.ticks.size()));
  // The same mission without the bound: some goal moves more in one tick.
  config.controller.plan_centre_speed = 0;
  config.controller.relaxed_range_plan_fraction = 0;
  const SimulationResult free_run = RunSimulation(config, options);
  double largest = 0.0;
  for (size_t k = 1; k < free_run.ticks.size(); ++k) {
    EXPECT_EQ(free_run.ticks[k].plan_bound, "");
    for (const auto& [id, g] : free_run.ticks[k].goals) {
      const auto old = free_run.ticks[k - 1].goals.find(id);
      if (old != free_run.ticks[k - 1].goals.end())
        largest = std::max(largest, Norm(g - old->second));
    }
  }
  EXPECT_GT(largest, bound);
}

// goal_jump_speed: a re-plan that moves a robot relative to its group's
// mean motion by more than goal_jump_speed x time_step is absorbed into
// the pacing offsets, so within a coalition no goal moves relative to the
// others' mean by more than (goal_jump_speed + 2 goal_rate) x time_step per
// tick (pacing at goal_rate only: goal_speed_fraction 0).
TEST(Pacing, AbsorbsReplanJumpsWithinACoalition) {
  SimulationConfig config = Generated(1);
  MotionOptionsOff(&config.controller);
  config.controller.goal_speed_fraction = 0;
  config.controller.goal_jump_speed = 10;
  SimulationOptions options;
  options.seconds = 150.0;
  const double dt = config.time_step;
  auto largest_relative = [&](const SimulationResult& result) {
    double largest = 0.0;
    for (size_t k = 1; k < result.ticks.size(); ++k) {
      const TickRecord& tick = result.ticks[k];
      const TickRecord& last = result.ticks[k - 1];
      // Only ticks without task changes (pacing restarts there).
      if (tick.events.size() > tick.declined.size() || tick.goals_kept || last.goals_kept) continue;
      for (const TaskStatus& task : tick.tasks) {
        if (task.type != "centroid" || task.robots.size() < 2) continue;
        Vec2 mean{0, 0};
        std::map<std::string, Vec2> step;
        for (const std::string& r : task.robots) {
          if (!tick.goals.count(r) || !last.goals.count(r)) continue;
          step[r] = tick.goals.at(r) - last.goals.at(r);
          mean = mean + step[r];
        }
        if (step.empty()) continue;
        mean = (1.0 / step.size()) * mean;
        for (const auto& [r, s] : step) largest = std::max(largest, Norm(s - mean));
      }
    }
    return largest;
  };
  // A relative plan motion under the threshold passes, and the offsets of
  // two robots shrink by up to goal_rate x time_step each, in any direction.
  const double bound =
      (config.controller.goal_jump_speed + 2.0 * config.controller.goal_rate) * dt + 1e-6;
  EXPECT_LE(largest_relative(RunSimulation(config, options)), bound);
  config.controller.goal_jump_speed = 0;
  EXPECT_GT(largest_relative(RunSimulation(config, options)), bound);
}

// Generated mission 5: at the first tick the relay aircraft v7's candidate
// setting is found realizable only with more starts; with the controller's
// 4 the relay goes to escort v3, 750 m from the convoy, and the escort is
// lost for most of the mission.  (With the relaxed margins on, the offer
// test's relaxed retry finds v7's setting even with 4 starts; they are off
// here so that the starts alone decide.)
TEST(OfferTest, MoreStartsGiveTheRelayToTheFreeAircraft) {
  SimulationConfig config = Generated(5);
  config.controller.relaxed_range_plan_fraction = 0.0;
  config.controller.offer_max_starts = 16;
  auto relay_robots = [&]() { return RelayRobotsAtFirstTick(config); };
  EXPECT_EQ(relay_robots(), std::vector<std::string>{"v7"});
  config.controller.offer_max_starts = 0;
  ASSERT_EQ(config.controller.realize.max_starts, 4);
  EXPECT_EQ(relay_robots(), std::vector<std::string>{"v3"});
}

// relaxed_range_plan_fraction / relaxed_obstacle_plan_margin: on generated
// mission 12 the relay has no plan on about a quarter of the ticks under
// the planning margins (range x 0.9 less the orbit, obstacles grown by 90 m,
// which swallow the convoy's road near o3); the relaxed last try plans
// those ticks, and the relay holds on more of them.
TEST(RelaxedPlans, PlanTheTicksTheMarginsLeaveWithout) {
  SimulationConfig config = Generated(12);
  config.controller.relaxed_range_plan_fraction = 0;
  auto run = [&](int* unplanned, int* relaxed) {
    const SimulationResult result = RunSimulation(config, {});
    *unplanned = *relaxed = 0;
    for (const TickRecord& tick : result.ticks) {
      *unplanned += tick.realize_status != "realized";
      if (tick.plan_bound.size() >= 7 &&
          tick.plan_bound.compare(tick.plan_bound.size() - 7, 7, "relaxed") == 0) {
        ++*relaxed;
        EXPECT_EQ(tick.realize_status, "realized") << tick.time;
      }
    }
    for (const TaskHeld& t : HeldFractions(result.ticks))
      if (t.id == "relay") return t.held;
    return -1;
  };
  int unplanned_off = 0, relaxed_off = 0;
  const int held_off = run(&unplanned_off, &relaxed_off);
  EXPECT_EQ(relaxed_off, 0);
  EXPECT_GT(unplanned_off, 80);
  config.controller.relaxed_range_plan_fraction = 1.0;
  config.controller.relaxed_obstacle_plan_margin = 30;
  int unplanned_on = 0, relaxed_on = 0;
  const int held_on = run(&unplanned_on, &relaxed_on);
  EXPECT_GT(relaxed_on, 50);
  EXPECT_LT(unplanned_on, unplanned_off - 50);
  EXPECT_GT(held_on, held_off);
}

// The relaxed margins in the offer test: on generated mission 43 the relay
// is proven infeasible with the plan margins (obstacles grown by 90 m) for
// its first 40 s, so it was declined every 5 s; with the relaxed margins
// (obstacles grown by 30 m, full ranges) the offer test accepts it on the
// first tick, for the free aircraft v7.  Without the relaxed plans both
// stay off: the relay is declined.
TEST(RelaxedPlans, AcceptARelayOnlyTheRelaxedMarginsReach) {
  SimulationConfig config = Generated(43);
  ASSERT_EQ(config.controller.relaxed_range_plan_fraction, 1.0);
  auto relay_robots = [&]() { return RelayRobotsAtFirstTick(config); };
  EXPECT_EQ(relay_robots(), std::vector<std::string>{"v7"});
  config.controller.relaxed_range_plan_fraction = 0.0;
  EXPECT_EQ(relay_robots(), std::vector<std::string>{});
}

// ... and while the held tasks are planned with the relaxed margins, a
// monitoring task is offer-tested with them too: on mission 43 the relay
// then holds only on relaxed plans, and monitor-v6 is accepted at 29 s
// (against the plan margins every coalition is proven infeasible, so it
// was declined until 94 s).
TEST(RelaxedPlans, OfferMonitoringWithTheMarginsTheHeldTasksArePlannedWith) {
  SimulationConfig config = Generated(43);
  SimulationOptions options;
  options.seconds = 40.0;
  const SimulationResult result = RunSimulation(config, options);
  std::string previous_bound;
  double accepted_at = -1.0;
  for (const TickRecord& tick : result.ticks) {
    for (const std::string& e : tick.events)
      if (e.rfind("assigned monitor-v6", 0) == 0 && accepted_at < 0.0) {
        accepted_at = tick.time;
        EXPECT_EQ(previous_bound, "unbounded+relaxed");
      }
    previous_bound = tick.plan_bound;
  }
  EXPECT_GE(accepted_at, 0.0);
  EXPECT_LT(accepted_at, 40.0);
}

// offer_reach: on generated mission 1 intruder v5's monitoring task first
// comes up at 71.5 s, when every coalition's formation lies more than 350 m
// from the escorts' goals: it is declined with that reason and accepted on
// a later offer, when v5 is nearer.  Without offer_reach it is accepted at
// once.
TEST(OfferTest, DeclinesAMonitoringFormationOutOfReach) {
  SimulationConfig config = Generated(1);
  ASSERT_EQ(config.controller.offer_reach, 350.0);
  SimulationOptions options;
  options.seconds = 110.0;
  auto first = [&](std::string* reason) {
    const SimulationResult result = RunSimulation(config, options);
    for (const TickRecord& tick : result.ticks) {
      for (const DeclinedTask& d : tick.declined)
        if (d.task == "monitor-v5" && reason->empty()) *reason = d.reason;
      for (const std::string& e : tick.events)
        if (e.rfind("assigned monitor-v5", 0) == 0) return tick.time;
    }
    return -1.0;
  };
  std::string reason;
  const double with_reach = first(&reason);
  EXPECT_NE(reason.find("not reachable within 350 m"), std::string::npos) << reason;
  EXPECT_GT(with_reach, 71.5);
  config.controller.offer_reach = 0.0;
  reason.clear();
  EXPECT_DOUBLE_EQ(first(&reason), 71.5);
  EXPECT_EQ(reason, "");
}

// Per-tick speeds follow the observed clock, not time_step: live, AMASE's
// ticks come 0.50-0.53 s apart.  Driven at 1 s ticks (the file says 0.5 s),
// the convoy moves 12 m per tick, more than plan_centre_speed x time_step
// (8 m): with the bound taken from time_step no plan of the escort would be
// reachable; with the observed 1 s nearly all are.
TEST(ReachablePlans, FollowTheObservedClock) {
  Error error;
  const std::optional<SimulationConfig> config = LoadSimulationConfig(kConvoy, &error);
  ASSERT_TRUE(config) << error;
  ASSERT_EQ(config->time_step, 0.5);
  ASSERT_GT(config->controller.plan_centre_speed * 1.0, 12.0);
  ASSERT_LT(config->controller.plan_centre_speed * config->time_step, 12.0);
  KinematicWorld world(*config);
  Controller controller(*config);
  int reachable = 0, ticks = 0;
  for (int k = 0; k < 60; ++k) {
    const TickRecord& tick = controller.Step(world.State());
    ++ticks;
    reachable += tick.plan_bound == "reachable";
    world.Advance(controller.goals(), controller.commands(), 1.0);
  }
  EXPECT_GE(reachable, ticks * 8 / 10) << reachable << " of " << ticks;
}

// free_orbit_radius / free_orbit_speed: the relay aircraft v7 of convoy.yaml
// (no centroid task, so not phase-locked) circles its centre on 50 m
// instead of orbit_radius (100 m): the median distance to its goal over
// 40-120 s is near each.
TEST(FreeOrbits, TheRelayAircraftCirclesOnTheFreeRadius) {
  Error error;
  std::optional<SimulationConfig> config = LoadSimulationConfig(kConvoy, &error);
  ASSERT_TRUE(config) << error;
  ASSERT_EQ(config->controller.free_orbit_radius, 50.0);
  SimulationOptions options;
  options.seconds = 120.0;
  auto median_distance = [&]() {
    const SimulationResult result = RunSimulation(*config, options);
    std::vector<double> d;
    for (const TickRecord& tick : result.ticks) {
      if (tick.time < 40.0 || !tick.goals.count("v7")) continue;
      d.push_back(Norm(Observed(tick, "v7").position - tick.goals.at("v7")));
    }
    EXPECT_FALSE(d.empty());
    if (d.empty()) return 0.0;
    std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
    return d[d.size() / 2];
  };
  const double free_radius = median_distance();
  EXPECT_NEAR(free_radius, 50.0, 15.0);
  config->controller.free_orbit_radius = 0;
  config->controller.free_orbit_speed = 0;
  const double locked_radius = median_distance();
  EXPECT_NEAR(locked_radius, 100.0, 15.0);
}

// transit_speed: an OpenAMASE aircraft 1500 m from its orbit centre (a
// relay aircraft whose link was cut) closes at up to transit_speed, not
// orbit_speed: in 20 s it covers more than 650 m with 40 m/s and less than
// 560 m without (the tracking correction capped at orbit_speed, 25 m/s).
TEST(Transits, AFarGoalIsReachedAtTransitSpeed) {
  SimulationConfig config;
  config.file = "transit.yaml";
  config.area = {{-2000, -2000}, {3000, 2000}};
  config.duration = 60.0;
  VehicleSpec v;
  v.id = "v7";
  v.start = {0, 0};
  v.heading = 0.0;
  v.speed = 25.0;
  v.radius = 3.0;
  v.model = MissionGeneratorOptions::ConvoyAircraft();
  config.vehicles = {v};
  config.controller = MissionGeneratorOptions::ConvoyController();
  ASSERT_EQ(config.controller.transit_speed, 40.0);
  const Vec2 centre{1500, 0};
  auto closed_in_20_s = [&]() {
    KinematicWorld world(config);
    OrbitPlanner orbits(config);
    for (double t = 0.0; t < 20.0 - 1e-9; t += config.time_step) {
      const std::map<std::string, Vec2> goals = {{"v7", centre}};
      world.Advance(goals, orbits.Commands(world.State(), {}, goals), config.time_step);
    }
    const EntityState* e = world.State().Find("v7");
    EXPECT_NE(e, nullptr);
    return e ? 1500.0 - Norm(e->position - centre) : 0.0;
  };
  const double fast = closed_in_20_s();
  config.controller.transit_speed = 0.0;
  const double slow = closed_in_20_s();
  EXPECT_GT(fast, 650.0);
  EXPECT_LT(slow, 560.0);
  std::printf("closed in 20 s: %.1f m with transit_speed 40, %.1f m without\n", fast, slow);
}

// Slow turns: an aircraft at 40 m/s whose reference is behind it is
// commanded min_speed with slow_turn_angle, and keeps a high airspeed
// without it; a small heading error changes nothing.
TEST(SlowTurns, AnAircraftTurningRoundSlowsDown) {
  VehicleModel model;
  model.kind = VehicleKind::kAmase;
  model.min_speed = 15;
  model.max_speed = 40;
  EntityState state;
  state.id = "v2";
  state.position = {0, 0};
  state.heading = 0.0;  // east
  state.speed = 40;
  OrbitReference behind;
  behind.centre = {-400, 0};  // west
  behind.radius = 100;
  behind.omega = 0.25;
  const double kAngle = 0.2618;
  EXPECT_NEAR(TrackOrbit(state, model, behind, 0.0, 0.5, 0.25, 25.0, kAngle).speed, 15.0, 1e-9);
  EXPECT_GE(TrackOrbit(state, model, behind, 0.0, 0.5, 0.25, 25.0, 0.0).speed, 25.0);
  OrbitReference ahead = behind;
  ahead.centre = {400, 0};
  ahead.theta = -1.5707963;  // the reference point south of the centre, ahead
  EXPECT_EQ(TrackOrbit(state, model, ahead, 0.0, 0.5, 0.25, 25.0, kAngle).speed,
            TrackOrbit(state, model, ahead, 0.0, 0.5, 0.25, 25.0, 0.0).speed);
}

}  // namespace
}  // namespace sim
}  // namespace mtmr
