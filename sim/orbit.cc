// Phase-locked orbits and the tracking law (orbit.h).
#include "sim/orbit.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <vector>

namespace mtmr {
namespace sim {
namespace {

// Corners of the transit paths lie this far outside the grown obstacles, m.
constexpr double kCornerClearance = 5.0;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

constexpr double kPi = 3.14159265358979323846;

double WrapAngle(double a) { return std::remainder(a, 2.0 * kPi); }

double Cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

Vec2 Capped(Vec2 v, double length) {
  const double n = Norm(v);
  return n > length && n > 0.0 ? (length / n) * v : v;
}

}  // namespace

Vec2 OrbitReference::Position(double t) const {
  const double phase = omega * t + theta;
  return centre + (t - time) * centre_velocity +
         Vec2{radius * std::cos(phase), radius * std::sin(phase)};
}

Vec2 OrbitReference::Velocity(double t) const {
  const double phase = omega * t + theta;
  return centre_velocity + Vec2{-radius * omega * std::sin(phase), radius * omega * std::cos(phase)};
}

Vec2 OrbitReference::Acceleration(double t) const {
  const double phase = omega * t + theta;
  const double a = radius * omega * omega;
  return Vec2{-a * std::cos(phase), -a * std::sin(phase)};
}

FlightCommand TrackOrbit(const EntityState& state, const VehicleModel& model,
                         const OrbitReference& reference, double t, double hold, double gain,
                         double max_correction) {
  constexpr double kG = VehicleModel::kAmaseGravity;
  // Aim at the middle of the interval the command is held for.
  const double tau = 0.5 * hold;
  const Vec2 ahead = state.position + Vec2{tau * state.speed * std::cos(state.heading),
                                           tau * state.speed * std::sin(state.heading)};
  const Vec2 p = reference.Position(t + tau);
  const Vec2 v = reference.Velocity(t + tau);
  const Vec2 a = reference.Acceleration(t + tau);
  // Far from its reference (more than one radius behind it: a new, distant
  // goal) the aircraft transits instead of orbiting: the reference's
  // circling is faded out, so it flies straight at the reference instead of
  // adding the circle's velocity to its course and looping round a circle
  // that is not yet its own.  `far` is 0 within one radius of the reference
  // and 1 beyond two.
  const Vec2 lag = p - ahead;
  const double far =
      reference.radius > 0.0
          ? std::clamp((Norm(lag) - reference.radius) / reference.radius, 0.0, 1.0)
          : 0.0;
  const Vec2 circling = v - reference.centre_velocity;
  const Vec2 desired =
      reference.centre_velocity + (1.0 - far) * circling + Capped(gain * lag, max_correction);
  FlightCommand command;
  command.speed = std::clamp(Norm(desired), model.min_speed, model.max_speed);
  const double heading = Norm(desired) > 0.0 ? std::atan2(desired.y, desired.x) : state.heading;
  // The turn rate: the reference's own plus a correction of the heading
  // error, within what max_bank allows.
  const double feedforward = Dot(v, v) > 1.0 ? (1.0 - far) * Cross(v, a) / Dot(v, v) : 0.0;
  constexpr double kHeadingGain = 1.0;  // 1/s
  const double speed = std::max(state.speed, model.min_speed);
  const double max_rate = kG * std::tan(model.max_bank) / speed;
  const double rate = std::clamp(feedforward + kHeadingGain * WrapAngle(heading - state.heading),
                                 -max_rate, max_rate);
  // AMASE banks max_bank (1 - exp(-8 |error|)): the error that gives the
  // bank of this turn rate, plus half the turn the hold will make.
  const double bank = std::atan(std::abs(rate) * speed / kG);
  const double fraction = bank / model.max_bank;
  const double offset = fraction >= 0.97 ? 1.0
                                         : -std::log(1.0 - fraction) /
                                               VehicleModel::kAmaseHeadingGain;
  command.heading =
      WrapAngle(state.heading + (rate >= 0.0 ? 1.0 : -1.0) * (offset + 0.5 * std::abs(rate) * hold));
  return command;
}

Vec2 TransitWaypoint(const geometry::ObstacleMap& map, const std::vector<Vec2>& corners, Vec2 from,
                     Vec2 to) {
  if (map.empty() || !map.SegmentBlocked(from, to, nullptr)) return to;
  // Dijkstra over from (0), to (1) and the corners (2..): few nodes.
  std::vector<Vec2> nodes = {from, to};
  nodes.insert(nodes.end(), corners.begin(), corners.end());
  const size_t n = nodes.size();
  std::vector<double> distance(n, kInfinity);
  std::vector<int> previous(n, -1);
  std::vector<bool> done(n, false);
  distance[0] = 0.0;
  for (size_t round = 0; round < n; ++round) {
    int u = -1;
    for (size_t i = 0; i < n; ++i)
      if (!done[i] && distance[i] < kInfinity && (u < 0 || distance[i] < distance[u]))
        u = static_cast<int>(i);
    if (u < 0 || u == 1) break;
    done[u] = true;
    for (size_t v = 1; v < n; ++v) {
      if (done[v]) continue;
      const double d = distance[u] + Norm(nodes[v] - nodes[u]);
      if (d < distance[v] && !map.SegmentBlocked(nodes[u], nodes[v], nullptr)) {
        distance[v] = d;
        previous[v] = u;
      }
    }
  }
  if (previous[1] < 0) return to;  // no path: straight on
  int step = 1;
  while (previous[step] != 0) step = previous[step];
  return nodes[step];
}

OrbitPlanner::OrbitPlanner(const SimulationConfig& config)
    : config_(config), grown_([&] {
        std::vector<geometry::PolygonWithHoles> polygons;
        for (const Obstacle& o : config.obstacles)
          polygons.push_back({Inflate(o, config.controller.obstacle_plan_margin).polygon, {}});
        return polygons;
      }()) {
  for (const Obstacle& o : config.obstacles)
    for (Vec2 c : Inflate(o, config.controller.obstacle_plan_margin + kCornerClearance).polygon)
      corners_.push_back(c);
}

// The phase of a coalition's robot 0: that of a robot already locked to
// it, else the one that best fits where the robots are now (the mean of
// their angles about their centres less their slots 2 pi k / n).
double OrbitPlanner::Base(const std::string& key,
                          const std::map<std::string, std::pair<std::string, int>>& lock, int n,
                          const WorldState& observed, const std::map<std::string, Vec2>& centres,
                          double now_phase) const {
  for (const auto& [id, orbit] : orbits_) {
    const auto l = lock.find(id);
    if (orbit.locked_to == key && l != lock.end() && l->second.first == key)
      return orbit.theta - 2.0 * kPi * l->second.second / n;
  }
  Vec2 sum{0.0, 0.0};
  for (const auto& [id, l] : lock) {
    if (l.first != key) continue;
    const EntityState* state = observed.Find(id);
    const auto centre = centres.find(id);
    if (state == nullptr || centre == centres.end()) continue;
    const Vec2 away = state->position - centre->second;
    if (Norm(away) <= 0.0) continue;
    const double angle = std::atan2(away.y, away.x) - now_phase - 2.0 * kPi * l.second / n;
    sum = sum + Vec2{std::cos(angle), std::sin(angle)};
  }
  return Norm(sum) > 0.0 ? std::atan2(sum.y, sum.x) : 0.0;
}

std::map<std::string, FlightCommand> OrbitPlanner::Commands(
    const WorldState& observed, const std::vector<Task>& tasks,
    const std::map<std::string, Vec2>& centres) {
  const ControllerOptions& o = config_.controller;
  const double t = observed.time;
  const double omega = o.orbit_speed / o.orbit_radius;
  // Phase locks: the k-th robot of a centroid task of n robots at 2 pi k / n.
  std::map<std::string, std::pair<std::string, int>> lock;  // robot -> (key, k)
  std::map<std::string, int> size;
  for (const Task& task : tasks) {
    if (task.type != TaskType::kCentroid) continue;
    std::string key = task.id;
    for (const std::string& r : task.robots) key += "/" + r;
    size[key] = static_cast<int>(task.robots.size());
    for (size_t k = 0; k < task.robots.size(); ++k)
      lock.try_emplace(task.robots[k], key, static_cast<int>(k));
  }
  std::map<std::string, double> base;  // key -> theta of robot 0
  std::map<std::string, FlightCommand> commands;
  for (const VehicleSpec& spec : config_.vehicles) {
    if (!spec.controlled || spec.model.kind != VehicleKind::kAmase) continue;
    const EntityState* state = observed.Find(spec.id);
    const auto centre = centres.find(spec.id);
    if (state == nullptr || centre == centres.end()) continue;
    auto [it, fresh] = orbits_.try_emplace(spec.id);
    Orbit& orbit = it->second;
    if (fresh) {
      orbit.centre = centre->second;
    } else if (t > orbit.last_time) {
      const Vec2 velocity = (1.0 / (t - orbit.last_time)) * (centre->second - orbit.centre);
      orbit.velocity = Capped(0.5 * (orbit.velocity + velocity), 0.6 * o.orbit_speed);
      orbit.centre = centre->second;
    }
    orbit.last_time = t;
    const Vec2 away = state->position - orbit.centre;
    const double own = (Norm(away) > 0.0 ? std::atan2(away.y, away.x) : 0.0) - omega * t;
    const auto locked = lock.find(spec.id);
    const std::string key = locked == lock.end() ? "" : locked->second.first;
    if (fresh || orbit.locked_to != key) {
      if (key.empty()) {
        orbit.theta = own;
      } else {
        // The coalition's phase: kept from a robot already locked to it,
        // else fitted to where its robots are now (Base); once per tick.
        auto b = base.find(key);
        if (b == base.end())
          b = base.emplace(key, Base(key, lock, size[key], observed, centres, omega * t)).first;
        orbit.theta = b->second + 2.0 * kPi * locked->second.second / size[key];
      }
      orbit.locked_to = key;
    }
    // Far from its orbit (more than two radii from the centre) an aircraft
    // whose straight way to the centre crosses an obstacle (grown by
    // obstacle_plan_margin) flies round it, at the first corner of the
    // shortest way, instead: over an obstacle it would see nothing.
    if (Norm(state->position - orbit.centre) > 2.0 * o.orbit_radius) {
      const Vec2 via = TransitWaypoint(grown_, corners_, state->position, orbit.centre);
      if (!(via == orbit.centre)) {
        OrbitReference transit;
        transit.centre = via;
        transit.time = t;
        transit.radius = 0.0;
        transit.omega = omega;
        // At orbit_speed towards the corner (gain 1/s: full speed until
        // within orbit_speed metres of it).
        commands[spec.id] =
            TrackOrbit(*state, spec.model, transit, t, config_.time_step, 1.0, o.orbit_speed);
        continue;
      }
    }
    OrbitReference reference;
    reference.centre = orbit.centre;
    reference.time = t;
    reference.centre_velocity = orbit.velocity;
    reference.radius = o.orbit_radius;
    reference.omega = omega;
    reference.theta = orbit.theta;
    commands[spec.id] = TrackOrbit(*state, spec.model, reference, t, config_.time_step,
                                   o.orbit_gain, o.orbit_speed);
  }
  return commands;
}

}  // namespace sim
}  // namespace mtmr
