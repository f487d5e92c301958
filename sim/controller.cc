// The per-tick loop without the world (docs/simulation.md, "The tick"):
// tasks appear and vanish, new ones are assigned with synergy, Realize()
// turns the current tasks at the current positions into goals.
#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <tuple>
#include <limits>
#include <optional>
#include <set>
#include <utility>

#include "geometry/geometry.h"
#include "mtmr/assignment.h"
#include "mtmr/info.h"
#include "mtmr/simulation.h"
#include "sim/avoidance.h"
#include "sim/orbit.h"
#include "sim/velocity.h"

namespace mtmr {
namespace sim {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

double SegmentSegmentDistance(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  auto cross = [](Vec2 u, Vec2 v) { return u.x * v.y - u.y * v.x; };
  const Vec2 r = b - a;
  const Vec2 s = d - c;
  const double denominator = cross(r, s);
  if (denominator != 0.0) {
    const double t = cross(c - a, s) / denominator;
    const double u = cross(c - a, r) / denominator;
    if (t >= 0.0 && t <= 1.0 && u >= 0.0 && u <= 1.0) return 0.0;
  }
  auto point_segment = [](Vec2 p, Vec2 a0, Vec2 b0) {
    const Vec2 ab = b0 - a0;
    const double l2 = Dot(ab, ab);
    const double t = l2 > 0.0 ? std::clamp(Dot(p - a0, ab) / l2, 0.0, 1.0) : 0.0;
    return Norm(p - (a0 + t * ab));
  };
  return std::min({point_segment(a, c, d), point_segment(b, c, d), point_segment(c, a, b),
                   point_segment(d, a, b)});
}

// The fractions f for which |b + f o| <= s: an interval (every f when o is
// zero and |b| <= s), or nullopt when there is none.  Goal pacing's speed
// windows.
std::optional<std::pair<double, double>> FractionsWithin(Vec2 o, Vec2 b, double s) {
  const double aa = Dot(o, o), ab = Dot(o, b), bb = Dot(b, b);
  if (aa <= 1e-12) {
    if (bb > s * s) return std::nullopt;
    return std::make_pair(-kInfinity, kInfinity);
  }
  const double discriminant = ab * ab - aa * (bb - s * s);
  if (discriminant < 0.0) return std::nullopt;
  const double root_d = std::sqrt(discriminant);
  return std::make_pair((-ab - root_d) / aa, (-ab + root_d) / aa);
}

std::vector<geometry::PolygonWithHoles> Polygons(const std::vector<Obstacle>& obstacles) {
  std::vector<geometry::PolygonWithHoles> polygons;
  for (const Obstacle& o : obstacles) polygons.push_back({o.polygon, o.holes});
  return polygons;
}

// Sight margin of segment a-b: its distance from the nearest obstacle
// boundary when clear, minus the blocking depth when blocked.
double SightMargin(const geometry::ObstacleMap& map, const std::vector<Obstacle>& obstacles,
                   Vec2 a, Vec2 b) {
  if (map.empty()) return kInfinity;
  if (map.SegmentBlocked(a, b, nullptr)) return -map.SightViolation(a, b, nullptr, nullptr);
  double best = kInfinity;
  for (const Obstacle& o : obstacles) {
    auto ring = [&](const std::vector<Vec2>& points) {
      for (size_t i = 0; i < points.size(); ++i)
        best = std::min(best, SegmentSegmentDistance(a, b, points[i],
                                                     points[(i + 1) % points.size()]));
    };
    ring(o.polygon);
    for (const auto& h : o.holes) ring(h);
  }
  return best;
}

ConstraintReport Report(const std::string& task, const std::string& kind, double margin,
                        const std::string& detail) {
  ConstraintReport r;
  r.task = task;
  r.kind = kind;
  r.margin = margin;
  r.satisfied = margin >= 0.0;
  r.detail = detail;
  return r;
}

std::vector<ConstraintReport> Evaluate(const Scenario& scenario, const SimulationConfig& config,
                                       const WorldState& state,
                                       const geometry::ObstacleMap& map) {
  std::vector<ConstraintReport> reports;
  auto position = [&](const std::string& id) {
    const EntityState* e = state.Find(id);
    assert(e != nullptr && "a task refers to an absent entity");
    return e->position;
  };
  for (const Task& task : scenario.tasks) {
    // A task over an entity the observation lacks cannot hold (a bridge may
    // not have heard from every vehicle yet).
    std::vector<std::string> referents = task.robots;
    referents.insert(referents.end(), task.between.begin(), task.between.end());
    if (!task.target.empty()) referents.push_back(task.target);
    if (!task.at_entity.empty()) referents.push_back(task.at_entity);
    std::string missing;
    for (const std::string& id : referents)
      if (state.Find(id) == nullptr && missing.empty()) missing = id;
    if (!missing.empty()) {
      reports.push_back(Report(task.id, "observed", -kInfinity, missing + " is not observed"));
      continue;
    }
    if (task.type == TaskType::kMonitor) {
      const Vec2 v = position(task.robots[0]);
      const Vec2 t = position(task.target);
      const double d = Norm(v - t);
      reports.push_back(Report(task.id, "range", task.range.value_or(kInfinity) - d,
                               task.robots[0] + "-" + task.target));
      if (task.line_of_sight)
        reports.push_back(Report(task.id, "sight", SightMargin(map, scenario.obstacles, v, t),
                                 task.robots[0] + "-" + task.target));
    } else if (task.type == TaskType::kCentroid) {
      Vec2 mean{0.0, 0.0};
      for (const std::string& r : task.robots) mean = mean + position(r);
      mean = (1.0 / task.robots.size()) * mean;
      const Vec2 at = task.at_point ? *task.at_point : position(task.at_entity);
      reports.push_back(Report(task.id, "centroid",
                               task.tolerance.value_or(0.0) - Norm(mean - at),
                               task.at_point ? "point" : task.at_entity));
    } else if (task.type == TaskType::kRelay) {
      const Vec2 r = position(task.robots[0]);
      for (const std::string& end : task.between) {
        const Vec2 e = position(end);
        reports.push_back(Report(task.id, "relay_range", task.range.value_or(kInfinity) - Norm(r - e),
                                 task.robots[0] + "-" + end));
        if (task.line_of_sight)
          reports.push_back(Report(task.id, "relay_sight",
                                   SightMargin(map, scenario.obstacles, r, e),
                                   task.robots[0] + "-" + end));
      }
    }
  }
  // Separation of every present aircraft from its nearest present
  // neighbour (ground entities are flown over).
  for (size_t i = 0; i < config.vehicles.size(); ++i) {
    const EntityState* a = state.Find(config.vehicles[i].id);
    if (a == nullptr || config.vehicles[i].ground) continue;
    double best = kInfinity;
    std::string other;
    for (size_t j = 0; j < config.vehicles.size(); ++j) {
      if (j == i || config.vehicles[j].ground) continue;
      const EntityState* b = state.Find(config.vehicles[j].id);
      if (b == nullptr) continue;
      const double m = Norm(a->position - b->position) - config.vehicles[i].radius -
                       config.vehicles[j].radius;
      if (m < best) {
        best = m;
        other = b->id;
      }
    }
    if (!other.empty())
      reports.push_back(Report("", "separation", best, a->id + "-" + other));
  }
  return reports;
}

// The obstacle grown by `margin` (mitred vertex offsets), for planning: goals
// keep their sight lines and clearances that far from the real obstacle.
// Falls back to the obstacle itself when the grown polygon is not simple.
}  // namespace

Obstacle Inflate(const Obstacle& obstacle, double margin) {
  if (margin <= 0.0) return obstacle;
  const std::vector<Vec2>& p = obstacle.polygon;
  const size_t n = p.size();
  double area = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const Vec2 a = p[i], b = p[(i + 1) % n];
    area += a.x * b.y - b.x * a.y;
  }
  const double orientation = area > 0.0 ? 1.0 : -1.0;  // counter-clockwise: +1
  Obstacle grown = obstacle;
  grown.holes.clear();
  for (size_t i = 0; i < n; ++i) {
    const Vec2 prev = p[(i + n - 1) % n], here = p[i], next = p[(i + 1) % n];
    auto outward = [&](Vec2 a, Vec2 b) {
      const Vec2 d = b - a;
      const double l = Norm(d);
      return Vec2{orientation * d.y / l, -orientation * d.x / l};
    };
    const Vec2 n1 = outward(prev, here), n2 = outward(here, next);
    const Vec2 bisector = n1 + n2;
    const double c = Dot(bisector, n1);
    // Mitre length margin / cos(half angle), capped at 3 x margin.
    const double scale = c > 1e-9 ? std::min(margin / c, 3.0 * margin / Norm(bisector)) : 0.0;
    grown.polygon[i] = here + scale * bisector;
  }
  geometry::PolygonProblem problem;
  if (!geometry::ValidatePolygon({grown.polygon, {}}, &problem)) return obstacle;
  return grown;
}

namespace {

}  // namespace

const char* MotionName(Motion motion) { return motion == Motion::kOrbit ? "orbit" : "goals"; }

RealizeOptions ControllerOptions::DefaultRealizeOptions() {
  RealizeOptions options;
  options.symbolic_cross_check = false;
  // The plan follows the orbit centres (each robot's start), which move
  // toward the last plan every tick: the previous answer is only the first
  // iterate (a held answer would sit until a margin breaks, then jump:
  // escort 293/401 ticks on the convoy against 401/401).
  options.hold_warm_start = false;
  // Stopped by count, never by the clock: same bytes on any machine.
  options.max_starts = 4;
  return options;
}

bool ControllerOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& message) {
    if (error) *error = message;
    return false;
  };
  if (!(range_plan_fraction > 0.0 && range_plan_fraction <= 1.0))
    return fail("range_plan_fraction must lie in (0, 1]");
  if (!(tolerance_plan_fraction > 0.0 && tolerance_plan_fraction <= 1.0))
    return fail("tolerance_plan_fraction must lie in (0, 1]");
  if (!(obstacle_plan_margin >= 0.0) || !std::isfinite(obstacle_plan_margin))
    return fail("obstacle_plan_margin must not be negative");
  if (!(goal_rate >= 0.0) || !std::isfinite(goal_rate))
    return fail("goal_rate must not be negative");
  if (offer_max_starts < 0) return fail("offer_max_starts must not be negative");
  if (!(free_orbit_radius >= 0.0) || !std::isfinite(free_orbit_radius) ||
      !(free_orbit_speed >= 0.0) || !std::isfinite(free_orbit_speed) ||
      (free_orbit_radius > 0.0) != (free_orbit_speed > 0.0))
    return fail("free_orbit_radius and free_orbit_speed must both be positive or both 0");
  if (!(transit_speed >= 0.0) || !std::isfinite(transit_speed) || !(offer_reach >= 0.0) ||
      !std::isfinite(offer_reach))
    return fail("transit_speed and offer_reach must not be negative");
  if (!(slow_turn_angle >= 0.0 && slow_turn_angle <= 3.1415927))
    return fail("slow_turn_angle must lie in [0, pi]");
  if (!(relaxed_range_plan_fraction >= 0.0 && relaxed_range_plan_fraction <= 1.0))
    return fail("relaxed_range_plan_fraction must lie in [0, 1]");
  if (!(relaxed_obstacle_plan_margin >= 0.0) || !std::isfinite(relaxed_obstacle_plan_margin))
    return fail("relaxed_obstacle_plan_margin must not be negative");
  if (!(goal_jump_speed >= 0.0) || !std::isfinite(goal_jump_speed) ||
      !(plan_centre_speed >= 0.0) || !std::isfinite(plan_centre_speed))
    return fail("goal_jump_speed and plan_centre_speed must not be negative");
  if (!(goal_speed_fraction >= 0.0 && goal_speed_fraction <= 1.0))
    return fail("goal_speed_fraction must lie in [0, 1]");
  if (!(reoffer_period > 0.0) || !std::isfinite(reoffer_period))
    return fail("reoffer_period must be positive");
  if (!(monitor_offer_range >= 0.0) || !std::isfinite(monitor_offer_range) ||
      !(monitor_release_range >= 0.0) || !std::isfinite(monitor_release_range))
    return fail("monitor_offer_range and monitor_release_range must not be negative");
  if (monitor_release_range > 0.0 && monitor_release_range < monitor_offer_range)
    return fail("monitor_release_range must not be below monitor_offer_range");
  if (!(prediction_horizon >= 0.0) || !std::isfinite(prediction_horizon))
    return fail("prediction_horizon must not be negative");
  for (double v : {separation_distance, avoidance_margin, avoidance_intruder_margin,
                   avoidance_intruder_turn_rate})
    if (!(v >= 0.0) || !std::isfinite(v))
      return fail(
          "separation_distance, avoidance_margin, avoidance_intruder_margin and "
          "avoidance_intruder_turn_rate must not be negative");
  if (!(avoidance_horizon > 0.0 && avoidance_horizon <= 30.0))
    return fail("avoidance_horizon must lie in (0, 30] seconds");
  if (!(prediction_step > 0.0) || !std::isfinite(prediction_step) ||
      !(prediction_centre_speed > 0.0) || !std::isfinite(prediction_centre_speed))
    return fail("prediction_step and prediction_centre_speed must be positive");
  for (double v : {orbit_radius, orbit_speed, orbit_gain})
    if (!(v > 0.0) || !std::isfinite(v))
      return fail("orbit_radius, orbit_speed and orbit_gain must be positive");
  std::string realize_error;
  if (!realize.IsValid(&realize_error)) return fail("realize: " + realize_error);
  return true;
}

bool operator==(const TaskStatus& a, const TaskStatus& b) {
  return a.id == b.id && a.type == b.type && a.robots == b.robots && a.target == b.target &&
         a.since == b.since;
}

bool operator==(const DeclinedTask& a, const DeclinedTask& b) {
  return a.task == b.task && a.reason == b.reason;
}

bool operator==(const TickRecord& a, const TickRecord& b) {
  return a.tick == b.tick && a.time == b.time && a.tasks == b.tasks && a.events == b.events &&
         a.declined == b.declined &&
         a.compatible == b.compatible && a.realize_status == b.realize_status &&
         a.violated == b.violated && a.reason == b.reason && a.goals_kept == b.goals_kept && a.goals_kept_by == b.goals_kept_by &&
         a.plan_bound == b.plan_bound &&
         a.goals == b.goals && a.commands == b.commands && a.avoided == b.avoided && a.observed == b.observed && a.holds == b.holds &&
         a.realize_solves == b.realize_solves;
}

std::vector<ConstraintReport> EvaluateConstraints(const Scenario& scenario,
                                                  const SimulationConfig& config,
                                                  const WorldState& state) {
  const geometry::ObstacleMap map(Polygons(scenario.obstacles));
  return Evaluate(scenario, config, state, map);
}

struct Controller::Impl {
  // A current task.
  struct Held {
    std::string id;
    TaskType type = TaskType::kCentroid;
    const TaskSpec* spec = nullptr;  // standing tasks
    std::string target;              // monitoring tasks
    int size = 1;
    std::vector<int> coalition;      // robot indices; empty = unassigned
    double since = 0.0;
    double next_offer = 0.0;
  };

  explicit Impl(const SimulationConfig& c)
      : orbits(c), avoidance(c), config(c), map(Polygons(c.obstacles)) {
    for (const VehicleSpec& v : config.vehicles) {
      (v.controlled ? robots : targets).push_back(v.id);
    }
    // Synergy with the exact test; targets join the team when first seen.
    AssignmentOptions options;
    options.rule = AssignmentRule::kSynergy;
    options.test = SettingTest::kExact;
    options.preference = CoalitionPreference::kLeastLoaded;
    if (config.controller.numeric_offer_test)
      options.extra_test = [this](const Scenario& setting) { return Realizable(setting); };
    Team team = MakeTeam(robots);
    if (config.controller.single_tasking) team.max_tasks.assign(robots.size(), 1);
    assigner = std::make_unique<Assigner>(std::move(team), options);
    base.file = config.file;
    base.domain = BuiltinUavDomain();
    base.obstacles = config.obstacles;
    for (Obstacle& o : base.obstacles) o = Inflate(o, config.controller.obstacle_plan_margin);
    base.workspace = config.area;
    base_relaxed = base;
    base_relaxed.obstacles = config.obstacles;
    for (Obstacle& o : base_relaxed.obstacles)
      o = Inflate(o, config.controller.relaxed_obstacle_plan_margin);
  }

  int RobotIndex(const std::string& id) const {
    for (size_t i = 0; i < robots.size(); ++i)
      if (robots[i] == id) return static_cast<int>(i);
    return -1;
  }

  // Orbiting vehicles fly up to orbit_radius from their goals.
  double OrbitMargin() const {
    return config.controller.motion == Motion::kOrbit ? config.controller.orbit_radius : 0.0;
  }

  // The range fraction of plans: range_plan_fraction, or with `relaxed`
  // relaxed_range_plan_fraction (the last try of a tick with no plan).
  double RangeFraction(bool relaxed) const {
    return relaxed ? config.controller.relaxed_range_plan_fraction
                   : config.controller.range_plan_fraction;
  }

  // The offer `held` is; ranges and tolerances scaled by the plan fractions
  // when `plan` (the relaxed ones with `relaxed`).
  TaskOffer MakeOffer(const Held& held, bool plan, bool relaxed = false) const {
    const ControllerOptions& o = config.controller;
    TaskOffer offer;
    offer.id = held.id;
    offer.coalition_size = held.size;
    offer.location = held.spec ? held.spec->location : Location{config.file, 0, 0};
    if (held.spec != nullptr) offer.robots = held.spec->robots;
    if (held.type == TaskType::kMonitor) {
      offer.kind = OfferKind::kMonitoring;
      offer.coalition_size = 1;
      offer.target = held.target;
      offer.range = config.monitoring.range * (plan ? RangeFraction(relaxed) : 1.0) -
                    (plan ? OrbitMargin() : 0.0);
      offer.line_of_sight = config.monitoring.line_of_sight;
    } else if (held.type == TaskType::kCentroid) {
      offer.kind = OfferKind::kCentroid;
      offer.at_entity = held.spec->at_entity;
      offer.at_point = held.spec->at_point;
      offer.tolerance = held.spec->tolerance * (plan ? o.tolerance_plan_fraction : 1.0);
    } else {
      offer.kind = OfferKind::kRelay;
      offer.between = held.spec->between;
      offer.range = held.spec->range * (plan ? RangeFraction(relaxed) : 1.0) -
                    (plan ? OrbitMargin() : 0.0);
      offer.line_of_sight = held.spec->line_of_sight;
    }
    return offer;
  }

  // The task `held` becomes with `coalition` (see MakeOffer).
  Task MakeTask(const Held& held, const std::vector<int>& coalition, bool plan,
                bool relaxed = false) const {
    return mtmr::MakeTask(MakeOffer(held, plan, relaxed), assigner->team(), coalition);
  }

  // The scenario of the assigned tasks (plus `extra`) at the observed
  // positions; with `relaxed`, planned with the relaxed margins.
  Scenario MakeScenario(const WorldState& observed, bool plan, const Held* extra,
                        const std::vector<int>* extra_coalition, bool relaxed = false) const {
    Scenario s = relaxed ? base_relaxed : base;
    for (const VehicleSpec& v : config.vehicles) {
      const EntityState* e = observed.Find(v.id);
      if (v.controlled) {
        Robot r;
        r.id = v.id;
        r.start = e ? e->position : v.start;
        // Orbiting vehicles are planned from their orbit centres (the last
        // goals), not from where they are on the orbit.
        if (config.controller.motion == Motion::kOrbit) {
          if (goals.count(v.id)) {
            r.start = goals.at(v.id);
          } else if (e != nullptr) {
            // First tick: the centre of the counter-clockwise orbit the
            // vehicle is on if its heading is tangent to it.
            const double radius = config.controller.orbit_radius;
            r.start = e->position +
                      Vec2{-radius * std::sin(e->heading), radius * std::cos(e->heading)};
          }
        }
        r.radius = v.radius;
        s.robots.push_back(r);
      } else if (e != nullptr) {
        Target t;
        t.id = v.id;
        t.position = e->position;
        s.targets.push_back(t);
      }
    }
    for (const Held& h : tasks)
      if (!h.coalition.empty()) s.tasks.push_back(MakeTask(h, h.coalition, plan, relaxed));
    if (extra != nullptr) s.tasks.push_back(MakeTask(*extra, *extra_coalition, plan, relaxed));
    return s;
  }

  // `plan` without the tasks below its highest priority, whose robots'
  // movement is then measured from their targets (so they still close in);
  // *dropped says whether any task was left out.
  Scenario Standing(const Scenario& plan, bool* dropped) const {
    Scenario s = plan;
    *dropped = false;
    int top = std::numeric_limits<int>::min();
    for (const Held& h : tasks)
      if (!h.coalition.empty()) top = std::max(top, Priority(h));
    s.tasks.clear();
    for (const Task& task : plan.tasks) {
      const int index = Find(task.id);
      if (index < 0 || Priority(tasks[index]) >= top) {
        s.tasks.push_back(task);
        continue;
      }
      *dropped = true;
      // A dropped monitoring task still pulls its robot towards its
      // target: the movement cost is measured from there.
      const int robot = task.robots.size() == 1 ? s.FindRobot(task.robots[0]) : -1;
      const int target = task.target.empty() ? -1 : s.FindTarget(task.target);
      if (robot >= 0 && target >= 0) s.robots[robot].start = s.targets[target].position;
    }
    return s;
  }

  // `s` with the position of every robot of a centroid task of `plan` (a
  // phase-locked orbit) bound to within `reach` of its last goal (a
  // monitoring-like task to a point there; a robot of its own, such as the
  // relay aircraft, flies its transits freely).
  Scenario Reachable(Scenario s, const Scenario& plan, double reach) const {
    std::set<std::string> locked;  // the robots of centroid tasks
    for (const Task& task : plan.tasks)
      if (task.type == TaskType::kCentroid) locked.insert(task.robots.begin(), task.robots.end());
    for (size_t i = 0; i < plan.robots.size(); ++i) {
      const Robot& robot = plan.robots[i];
      const auto goal = goals.find(robot.id);
      if (goal == goals.end() || !locked.count(robot.id)) continue;
      Target point;
      point.id = "reach:" + robot.id;
      point.position = goal->second;
      s.targets.push_back(point);
      TaskOffer offer;
      offer.id = point.id;
      offer.kind = OfferKind::kMonitoring;
      offer.target = point.id;
      offer.range = reach;
      offer.line_of_sight = false;
      offer.location = Location{config.file, 0, 0};
      s.tasks.push_back(mtmr::MakeTask(offer, assigner->team(), {static_cast<int>(i)}));
    }
    return s;
  }

  // The numeric offer test: the setting's last task (the candidate) with the
  // tasks held now, realizable at the observed positions.
  bool Realizable(const Scenario& setting) {
    assert(offering.observed != nullptr && !setting.tasks.empty());
    std::vector<int> coalition;
    for (const std::string& id : setting.tasks.back().robots) coalition.push_back(RobotIndex(id));
    Scenario candidate = MakeScenario(*offering.observed, true, offering.held, &coalition);
    RealizeSummary summary;
    RealizeOptions options = config.controller.realize;
    if (config.controller.offer_max_starts > 0) options.max_starts = config.controller.offer_max_starts;
    Realization r = Realize(candidate, options, &summary);
    offering.record->realize_solves += summary.solves;
    // A standing task (the relay) is also accepted when it is realizable
    // with the relaxed margins (full ranges, obstacles grown by
    // relaxed_obstacle_plan_margin), which the tick's last plan uses: a
    // relay the 90 m growth of the plans cuts everywhere (generated
    // evaluation mission 1003) is then held on the relaxed plans rather
    // than never accepted.  So is any task while the held ones are planned
    // with them (the last tick's plan was relaxed): the candidate is tested
    // against the margins the tasks it joins are planned with.
    if (!r && (offering.held->spec != nullptr || last_plan_relaxed) &&
        config.controller.relaxed_range_plan_fraction > 0.0) {
      Scenario relaxed = MakeScenario(*offering.observed, true, offering.held, &coalition, true);
      Realization rr = Realize(relaxed, options, &summary);
      offering.record->realize_solves += summary.solves;
      if (rr) {
        candidate = std::move(relaxed);
        r = std::move(rr);
      }
    }
    std::string who;
    for (int i : coalition) who += (who.empty() ? "" : "+") + robots[i];
    if (!r) {
      offering.reasons.push_back(who + ": not realizable now (" + RealizeStatusName(r.status) + ")");
      return false;
    }
    const double reach = config.controller.offer_reach;
    if (reach > 0.0 && offering.held->spec == nullptr && !goals.empty()) {
      // A monitoring task is accepted only when its formation is near: the
      // orbit centres of phase-locked robots within offer_reach of their
      // goals (the reachable plans would otherwise drop it tick after tick).
      Realization near = Realize(Reachable(candidate, candidate, reach), options, &summary);
      offering.record->realize_solves += summary.solves;
      if (!near) {
        char text[96];
        std::snprintf(text, sizeof text, "not reachable within %.0f m (%s)", reach,
                      RealizeStatusName(near.status));
        offering.reasons.push_back(who + ": " + text);
        return false;
      }
    }
    const std::string why = PredictHold(candidate, r, *offering.held);
    if (!why.empty()) {
      offering.reasons.push_back(who + ": " + why);
      return false;
    }
    return true;
  }

  // Whether the candidate setting `now` (realized as `plan`) can be held
  // over ControllerOptions::prediction_horizon: "" if so, else why not.
  std::string PredictHold(const Scenario& now, const Realization& plan, const Held& held) {
    const ControllerOptions& o = config.controller;
    if (o.prediction_horizon <= 0.0) return "";
    Scenario s = now;
    // Tasks of lower priority than the candidate do not restrict it.
    const int priority = Priority(held);
    s.tasks.erase(std::remove_if(s.tasks.begin(), s.tasks.end(),
                                 [&](const Task& task) {
                                   const int index = Find(task.id);
                                   return index >= 0 && Priority(tasks[index]) < priority;
                                 }),
                  s.tasks.end());
    std::map<std::string, Vec2> previous = plan.positions;
    std::map<std::string, Vec2> origin;
    for (const Target& t : s.targets)
      if (t.position) origin[t.id] = *t.position;
    Realization last = plan;
    for (double d = o.prediction_step; d <= o.prediction_horizon + 1e-9; d += o.prediction_step) {
      bool left = false;
      for (Target& t : s.targets) {
        t.position = origin[t.id] + d * velocities.Velocity(t.id);
        if (t.id == held.target && !InArea(*t.position)) left = true;
      }
      if (left) break;  // the task would end before: held so far
      for (Robot& r : s.robots)
        if (previous.count(r.id)) r.start = previous.at(r.id);
      RealizeSummary summary;
      Realization next = Realize(s, o.realize, last, &summary);
      offering.record->realize_solves += summary.solves;
      char text[160];
      if (!next) {
        std::snprintf(text, sizeof text, "not realizable in %.0f s (%s)", d,
                      RealizeStatusName(next.status));
        return text;
      }
      for (const auto& [id, p] : next.positions) {
        const auto old = previous.find(id);
        if (old == previous.end()) continue;
        const double speed = Norm(p - old->second) / o.prediction_step;
        if (speed > o.prediction_centre_speed) {
          std::snprintf(text, sizeof text,
                        "the orbit centre of %s would move at %.1f m/s in %.0f-%.0f s "
                        "(limit %.1f)",
                        id.c_str(), speed, d - o.prediction_step, d, o.prediction_centre_speed);
          return text;
        }
      }
      previous = next.positions;
      last = std::move(next);
    }
    return "";
  }

  int Priority(const Held& held) const {
    return held.spec != nullptr ? held.spec->priority : config.monitoring.priority;
  }

  // Makes every target seen for the first time known to the assigner.
  void AddSeenTargets(const WorldState& observed) {
    for (const std::string& id : targets) {
      if (known_targets.count(id) || observed.Find(id) == nullptr) continue;
      Target target;
      target.id = id;
      assigner->AddTarget(target);
      known_targets.insert(id);
    }
  }

  void Offer(Held* held, const WorldState& observed, TickRecord* record) {
    offering = {&observed, held, record, {}};
    const OfferDecision& decision = assigner->Offer(MakeOffer(*held, true));
    const std::vector<std::string> reasons = std::move(offering.reasons);
    offering = {};
    if (decision.accepted) {
      held->coalition = decision.coalition;
      std::string who;
      for (int r : held->coalition) who += (who.empty() ? "" : ", ") + robots[r];
      record->events.push_back("assigned " + held->id + " to " + who);
      return;
    }
    held->next_offer = observed.time + config.controller.reoffer_period;
    std::string reason;
    for (const std::string& r : reasons) reason += (reason.empty() ? "" : "; ") + r;
    if (reason.empty()) reason = "no compatible coalition";
    record->events.push_back("declined " + held->id + " (" + reason + ")");
    record->declined.push_back({held->id, reason});
  }

  void Remove(size_t index, TickRecord* record, const std::string& why) {
    Held& h = tasks[index];
    if (!h.coalition.empty()) assigner->Remove(h.id);
    record->events.push_back("removed " + h.id + " (" + why + ")");
    tasks.erase(tasks.begin() + static_cast<long>(index));
  }

  int Find(const std::string& id) const {
    for (size_t i = 0; i < tasks.size(); ++i)
      if (tasks[i].id == id) return static_cast<int>(i);
    return -1;
  }

  bool InArea(Vec2 p) const {
    return p.x >= config.area.min.x && p.x <= config.area.max.x && p.y >= config.area.min.y &&
           p.y <= config.area.max.y;
  }

  // The distance from p to the nearest protected entity (ControllerOptions::
  // monitor_offer_range): the `at` entities of the centroid tasks, or every
  // controlled vehicle when there are none.  Infinity when none is observed.
  double ProtectedDistance(const WorldState& observed, Vec2 p) const {
    double best = kInfinity;
    bool any_centroid = false;
    for (const TaskSpec& spec : config.tasks) {
      if (spec.type != TaskType::kCentroid || spec.at_entity.empty()) continue;
      any_centroid = true;
      if (const EntityState* e = observed.Find(spec.at_entity))
        best = std::min(best, Norm(e->position - p));
    }
    if (any_centroid) return best;
    for (const std::string& r : robots)
      if (const EntityState* v = observed.Find(r)) best = std::min(best, Norm(v->position - p));
    return best;
  }

  void UpdateTasks(const WorldState& observed, TickRecord* record) {
    const double t = observed.time;
    // Standing tasks.
    for (const TaskSpec& spec : config.tasks) {
      bool active = t >= spec.start_time - 1e-9 && (!spec.end_time || t < *spec.end_time);
      if (!spec.at_entity.empty() && observed.Find(spec.at_entity) == nullptr) active = false;
      for (const std::string& end : spec.between)
        if (observed.Find(end) == nullptr) active = false;
      const int index = Find(spec.id);
      if (active && index < 0) {
        Held h;
        h.id = spec.id;
        h.type = spec.type;
        h.spec = &spec;
        h.size = spec.coalition_size;
        h.since = t;
        h.next_offer = t;
        tasks.push_back(h);
        record->events.push_back("task " + spec.id + " appears");
      } else if (!active && index >= 0) {
        Remove(index, record, "ended");
      }
    }
    // Monitoring tasks.
    for (const std::string& target : config.monitoring.targets) {
      const std::string id = "monitor-" + target;
      const int index = Find(id);
      const EntityState* e = observed.Find(target);
      const bool inside = e != nullptr && InArea(e->position);
      if (index >= 0 && !inside) {
        Remove(index, record, target + " left the area");
        continue;
      }
      const double release = config.controller.monitor_release_range;
      if (index >= 0 && release > 0.0 && ProtectedDistance(observed, e->position) > release) {
        Remove(index, record, target + " is beyond monitor_release_range");
        continue;
      }
      if (index >= 0 || !inside) continue;
      const double offer = config.controller.monitor_offer_range;
      if (offer > 0.0 && ProtectedDistance(observed, e->position) > offer) continue;
      bool detected = false;
      for (const std::string& r : robots) {
        const EntityState* v = observed.Find(r);
        if (v && Norm(v->position - e->position) <= config.monitoring.detection_range)
          detected = true;
      }
      if (!detected) continue;
      Held h;
      h.id = id;
      h.type = TaskType::kMonitor;
      h.target = target;
      h.since = t;
      h.next_offer = t;
      tasks.push_back(h);
      record->events.push_back("detected " + target);
    }
  }

  // Goal pacing: when the task set changed this tick (or the last tick was
  // not realized), every robot gets an offset from the new plan to its
  // previous goal; goals are the plan plus the offset, and the offsets of
  // each group of robots sharing tasks shrink by one common factor so that
  // the largest shrinks by goal_rate * time_step per tick.  A coalition thus
  // moves to a new formation in step (its centroid stays put) instead of
  // each robot racing to its own far goal; between changes the goals follow
  // the plan (and the convoy) exactly.
  std::map<std::string, Vec2> Pace(const Scenario& plan, const std::map<std::string, Vec2>& target,
                                   bool changed, const Realization* previous) {
    const double step = config.controller.goal_rate * tick_dt;
    if (step <= 0.0) return target;
    // Groups: union-find over robot indices of the plan's tasks.
    std::vector<int> parent(plan.robots.size());
    for (size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int>(i);
    std::function<int(int)> root = [&](int i) {
      return parent[i] == i ? i : parent[i] = root(parent[i]);
    };
    auto index = [&](const std::string& id) {
      for (size_t i = 0; i < plan.robots.size(); ++i)
        if (plan.robots[i].id == id) return static_cast<int>(i);
      assert(false && "a task robot missing from the plan");
      return 0;
    };
    for (const Task& task : plan.tasks)
      for (size_t k = 1; k < task.robots.size(); ++k)
        parent[root(index(task.robots[k]))] = root(index(task.robots[0]));
    if (changed) {
      offsets.clear();
      for (const auto& [id, p] : target) {
        const auto old = feasible_goals.find(id);
        if (old != feasible_goals.end()) offsets[id] = old->second - p;
      }
    } else if (config.controller.goal_jump_speed > 0.0 && previous != nullptr) {
      // A re-plan that moves robots of a group relative to the group's mean
      // motion faster than goal_jump_speed: the relative part is absorbed
      // into the offsets, so the goals move with the group and then pace.
      std::map<int, std::pair<Vec2, int>> mean;  // group -> (sum of motions, count)
      std::map<std::string, Vec2> motion;
      for (const auto& [id, p] : target) {
        const auto old = previous->positions.find(id);
        if (old == previous->positions.end()) continue;
        motion[id] = p - old->second;
        auto& m = mean[root(index(id))];
        m.first = m.first + motion[id];
        ++m.second;
      }
      std::set<int> jumped;
      for (auto& [id, d] : motion) {
        const auto& m = mean[root(index(id))];
        d = d - (1.0 / m.second) * m.first;  // relative to the group's mean
        if (Norm(d) > config.controller.goal_jump_speed * tick_dt) jumped.insert(root(index(id)));
      }
      for (const auto& [id, relative] : motion)
        if (jumped.count(root(index(id)))) offsets[id] = offsets[id] - relative;
    }
    if (offsets.empty()) return target;
    std::map<int, double> largest;  // group -> largest offset
    for (const auto& [id, offset] : offsets) {
      double& l = largest[root(index(id))];
      l = std::max(l, Norm(offset));
    }
    // The common factor of each group: at least goal_rate (the largest
    // offset shrinks by `step`), and as small as the speed budget allows.
    std::map<int, double> factor;
    for (const auto& [group, l] : largest) factor[group] = l > step ? (l - step) / l : 0.0;
    if (config.controller.goal_speed_fraction > 0.0) {
      // Robot i's goal moves from its last goal g to p + f o (p: the plan,
      // o: its offset); |p - g + f o| <= s holds on an interval of f.  The
      // group's smallest f inside every robot's interval is the fastest
      // convergence all of them can fly.  Robots that cannot keep up with
      // their plan at any f do not restrict the group.
      std::map<int, std::pair<double, double>> window;  // group -> [lo, hi]
      for (const auto& [id, o] : offsets) {
        const auto last = goals.find(id);
        const auto p = target.find(id);
        if (last == goals.end() || p == target.end()) continue;
        const VehicleSpec& spec = config.vehicles[config.FindVehicle(id)];
        const double s =
            config.controller.goal_speed_fraction * spec.model.max_speed * tick_dt;
        if (Dot(o, o) <= 1e-12) continue;
        const auto within = FractionsWithin(o, p->second - last->second, s);
        if (!within) continue;
        auto& w = window.try_emplace(root(index(id)), -kInfinity, kInfinity).first->second;
        w.first = std::max(w.first, within->first);
        w.second = std::min(w.second, within->second);
      }
      for (const auto& [group, w] : window) {
        if (w.first > w.second || w.second < 0.0) continue;
        factor[group] = std::min(factor[group], std::max(0.0, w.first));
      }
    }
    if (config.controller.plan_centre_speed > 0.0) {
      // Reachable plans: the common fraction of a group also grows (slower
      // pacing) as far as needed for no goal to move more than
      // plan_centre_speed x time_step in the world frame, where some
      // fraction allows it for every robot of the group.
      const double s = config.controller.plan_centre_speed * tick_dt;
      std::map<int, std::pair<double, double>> window;  // group -> [lo, hi]
      for (const auto& [id, o] : offsets) {
        const auto last = goals.find(id);
        const auto p = target.find(id);
        if (last == goals.end() || p == target.end()) continue;
        auto& w = window.try_emplace(root(index(id)), 0.0, 1.0).first->second;
        const auto within = FractionsWithin(o, p->second - last->second, s);
        if (!within) {
          w = {1.0, 0.0};  // no fraction helps
          continue;
        }
        w.first = std::max(w.first, within->first);
        w.second = std::min(w.second, within->second);
      }
      for (const auto& [group, w] : window) {
        if (w.first > w.second) continue;
        factor[group] = std::clamp(factor[group], w.first, w.second);
      }
    }
    std::map<std::string, Vec2> paced = target;
    for (auto it = offsets.begin(); it != offsets.end();) {
      const int group = root(index(it->first));
      const double f = factor[group];
      if (f * largest[group] <= 1e-6) {
        it = offsets.erase(it);
        continue;
      }
      it->second = f * it->second;
      if (paced.count(it->first)) paced[it->first] = paced[it->first] + it->second;
      ++it;
    }
    return paced;
  }

  // The time since the last tick (observed times), time_step on the first
  // tick or when the clock did not move forward: live, AMASE's ticks come
  // 0.50-0.53 s apart, and per-tick speeds must follow the real clock.
  double tick_dt = 0.0;
  std::optional<double> last_tick_time;
  std::map<std::string, Vec2> offsets;  // goal pacing
  OrbitPlanner orbits;
  CollisionAvoidance avoidance;  // filters `commands` (ControllerOptions::avoidance)
  std::map<std::string, FlightCommand> commands;
  bool last_failed = false;
  bool last_plan_relaxed = false;  // the last tick's plan had the relaxed margins
  const SimulationConfig& config;
  geometry::ObstacleMap map;
  std::vector<std::string> robots;   // controlled, config order
  std::vector<std::string> targets;  // uncontrolled, config order
  std::unique_ptr<Assigner> assigner;
  std::set<std::string> known_targets;  // targets the assigner knows
  // What the numeric offer test reads while an offer is decided.
  struct Offering {
    const WorldState* observed = nullptr;
    const Held* held = nullptr;
    TickRecord* record = nullptr;
    std::vector<std::string> reasons;  // of the coalitions declined
  } offering;
  VelocityEstimator velocities;  // of every entity, from its positions
  std::vector<Held> tasks;
  Scenario base;
  Scenario base_relaxed;  // obstacles grown by relaxed_obstacle_plan_margin
  Scenario scenario;                 // real ranges, of the last Step
  std::optional<Realization> last;   // last Realize result (warm start)
  std::map<std::string, Vec2> feasible_goals;
  std::map<std::string, Vec2> goals;
  TickRecord record;
  int tick = 0;
};

Controller::Controller(const SimulationConfig& config) {
  std::string error;
  assert(config.controller.IsValid(&error));
  impl_ = std::make_unique<Impl>(config);
}
Controller::~Controller() = default;
Controller::Controller(Controller&&) noexcept = default;
Controller& Controller::operator=(Controller&&) noexcept = default;

const std::map<std::string, Vec2>& Controller::goals() const { return impl_->goals; }
const std::map<std::string, FlightCommand>& Controller::commands() const {
  return impl_->commands;
}
const Scenario& Controller::scenario() const { return impl_->scenario; }

const TickRecord& Controller::Step(const WorldState& observed) {
  Impl& m = *impl_;
  TickRecord record;
  record.tick = m.tick++;
  record.time = observed.time;
  record.observed = observed;
  m.tick_dt = m.config.time_step;
  if (m.last_tick_time && observed.time > *m.last_tick_time)
    m.tick_dt = std::min(observed.time - *m.last_tick_time, 4.0 * m.config.time_step);
  m.last_tick_time = observed.time;
  m.velocities.Observe(observed);
  m.AddSeenTargets(observed);
  m.UpdateTasks(observed, &record);
  for (Impl::Held& h : m.tasks)
    if (h.coalition.empty() && observed.time >= h.next_offer - 1e-9) m.Offer(&h, observed, &record);
  record.compatible = m.assigner->compatible();
  for (const Impl::Held& h : m.tasks) {
    TaskStatus status;
    status.id = h.id;
    status.type = h.type == TaskType::kMonitor ? "monitor" : TaskTypeName(h.type);
    for (int r : h.coalition) status.robots.push_back(m.robots[r]);
    status.target = h.target;
    status.since = h.since;
    record.tasks.push_back(status);
  }

  const Scenario plan = m.MakeScenario(observed, true, nullptr, nullptr);
  m.scenario = m.MakeScenario(observed, false, nullptr, nullptr);
  if (plan.tasks.empty()) {
    // Nothing to do: every vehicle circles where it is.
    record.realize_status = "none";
    m.goals.clear();
    for (const Robot& r : plan.robots) m.goals[r.id] = *r.start;
    m.feasible_goals = m.goals;
    m.last.reset();
    m.last_plan_relaxed = false;
  } else {
    RealizeSummary summary;
    auto solve = [&](const Scenario& s) {
      Realization out = m.last ? Realize(s, m.config.controller.realize, *m.last, &summary)
                               : Realize(s, m.config.controller.realize, &summary);
      record.realize_solves += summary.solves;
      return out;
    };
    Realization r;
    bool solved = false;
    if (m.config.controller.plan_centre_speed > 0.0 && !m.goals.empty()) {
      const double reach = m.config.controller.plan_centre_speed * m.tick_dt;
      r = solve(m.Reachable(plan, plan, reach));
      record.plan_bound = "reachable";
      bool dropped = false;
      if (!r) {
        const Scenario standing = m.Standing(plan, &dropped);
        if (dropped) {
          r = solve(m.Reachable(standing, plan, reach));
          record.plan_bound = "standing";
        }
      }
      solved = static_cast<bool>(r);
      if (!solved) record.plan_bound = "unbounded";
    }
    if (!solved) r = solve(plan);
    m.last_plan_relaxed = false;
    if (!r && m.config.controller.relaxed_range_plan_fraction > 0.0) {
      // The last try: the relay and monitoring ranges planned with the
      // relaxed fraction (still less the orbit radius).
      Realization attempt = solve(m.MakeScenario(observed, true, nullptr, nullptr, true));
      if (attempt) {
        r = std::move(attempt);
        record.plan_bound += record.plan_bound.empty() ? "relaxed" : "+relaxed";
        m.last_plan_relaxed = true;
      }
    }
    record.realize_status = RealizeStatusName(r.status);
    if (r) {
      // Pacing restarts when the plan's tasks changed; a decline (one event
      // and one entry in `declined`, Offer) changes nothing.
      const bool changed = record.events.size() > record.declined.size();
      m.goals = m.Pace(plan, r.positions, changed || m.last_failed, m.last ? &*m.last : nullptr);
      m.last_failed = false;
      m.feasible_goals = m.goals;
      m.last = std::move(r);
    } else {
      record.violated = r.ViolatedConstraints();
      record.reason = r.reason;
      record.goals_kept = true;
      m.last_failed = true;
      // The vehicles of the failing constraints keep their last feasible
      // goals; the others follow the best attempt, in which every constraint
      // of theirs holds (so one blocked relay does not freeze the escort).
      std::set<std::string> failing;
      for (const ConstraintReport& c : r.constraints) {
        if (c.satisfied) continue;
        if (c.task.empty()) {
          failing.insert(c.detail.substr(0, c.detail.find_first_of(": ")));
        } else {
          for (const Task& task : plan.tasks)
            if (task.id == c.task) failing.insert(task.robots.begin(), task.robots.end());
        }
      }
      // With plan_centre_speed, the others get a bounded plan of the tasks
      // that did not fail (or the attempt where it is within reach), so
      // that a blocked relay does not make the escort jump either.
      const double reach = m.config.controller.plan_centre_speed * m.tick_dt;
      std::map<std::string, Vec2> bounded;
      if (reach > 0.0 && !m.goals.empty()) {
        std::set<std::string> failed_tasks;
        for (const ConstraintReport& c : r.constraints)
          if (!c.satisfied && !c.task.empty()) failed_tasks.insert(c.task);
        Scenario rest = plan;
        rest.tasks.clear();
        for (const Task& task : plan.tasks)
          if (!failed_tasks.count(task.id)) rest.tasks.push_back(task);
        if (!rest.tasks.empty() && !failed_tasks.empty()) {
          Realization b = solve(m.Reachable(rest, rest, reach));
          if (!b) b = solve(rest);
          if (b) bounded = b.positions;
        }
      }
      m.goals.clear();
      for (const Robot& robot : plan.robots) {
        const auto it = m.feasible_goals.find(robot.id);
        const auto attempt = r.positions.find(robot.id);
        const bool within =
            attempt != r.positions.end() &&
            (reach <= 0.0 || it == m.feasible_goals.end() || Norm(attempt->second - it->second) <= reach);
        if (!failing.count(robot.id) && bounded.count(robot.id)) {
          m.goals[robot.id] = bounded.at(robot.id);
          m.feasible_goals[robot.id] = m.goals[robot.id];
        } else if (!failing.count(robot.id) && within) {
          m.goals[robot.id] = attempt->second;
        } else {
          m.goals[robot.id] = it != m.feasible_goals.end() ? it->second : *robot.start;
        }
      }
      record.goals_kept_by.assign(failing.begin(), failing.end());
      // Warm start the next tick from the goals kept, not the failed attempt.
      if (m.last) m.last->positions = m.goals;
    }
  }
  record.goals = m.goals;
  if (m.config.controller.motion == Motion::kOrbit)
    m.commands = m.orbits.Commands(observed, plan.tasks, m.goals);
  if (m.config.controller.avoidance)
    record.avoided = m.avoidance.Filter(observed, m.velocities, m.orbits.guidance(), &m.commands);
  record.commands = m.commands;
  record.holds = Evaluate(m.scenario, m.config, observed, m.map);
  m.record = std::move(record);
  return m.record;
}

}  // namespace sim
}  // namespace mtmr
