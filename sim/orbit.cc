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

// The heading command that turns an AMASE aircraft at `state` onto
// `heading`: the turn rate is `feedforward` (rad/s, the path's own) plus a
// correction of the heading error, within what max_bank allows; AMASE banks
// max_bank (1 - exp(-8 |error|)), so the command is the error that gives
// the bank of that rate, plus half the turn the hold will make.
double HeadingForRate(const EntityState& state, const VehicleModel& model, double feedforward,
                      double heading, double hold) {
  constexpr double kG = VehicleModel::kAmaseGravity;
  constexpr double kHeadingGain = 1.0;  // 1/s
  const double speed = std::max(state.speed, model.min_speed);
  const double max_rate = kG * std::tan(model.max_bank) / speed;
  const double rate = std::clamp(feedforward + kHeadingGain * WrapAngle(heading - state.heading),
                                 -max_rate, max_rate);
  const double bank = std::atan(std::abs(rate) * speed / kG);
  const double fraction = bank / model.max_bank;
  const double offset = fraction >= 0.97 ? 1.0
                                         : -std::log(1.0 - fraction) /
                                               VehicleModel::kAmaseHeadingGain;
  return WrapAngle(state.heading +
                   (rate >= 0.0 ? 1.0 : -1.0) * (offset + 0.5 * std::abs(rate) * hold));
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
                         double max_correction, double slow_turn_angle) {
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
  command.heading = HeadingForRate(state, model, feedforward, heading, hold);
  // Slow turns: a heading error beyond slow_turn_angle brings the airspeed
  // down towards min_speed (all the way 60 degrees further), so that the
  // aircraft turns round on a small circle instead of a 160 m one at 40 m/s.
  if (slow_turn_angle > 0.0) {
    const double error = std::abs(WrapAngle(heading - state.heading));
    const double f = std::clamp((error - slow_turn_angle) / (kPi / 3.0), 0.0, 1.0);
    command.speed -= f * (command.speed - model.min_speed);
  }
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

double CirclingSpeed(double centre_speed, const VehicleModel& model, double preferred,
                     double margin) {
  // Flying below min_speed upwind only runs the aircraft a little ahead of
  // its reference, which comes round to it; above max_speed downwind it
  // falls behind for good.  So the fast branch may undershoot by kSlack.
  constexpr double kSlack = 5.0;  // m/s
  const double w = centre_speed;
  const double lo = model.min_speed + margin, hi = model.max_speed - margin;
  const double fast = std::min(preferred, hi - w);
  if (fast - w >= lo - kSlack) return fast;
  const double slow = std::min({preferred, w - lo, hi - w});
  if (slow > 0.0) return slow;
  return std::max(fast, 0.0);
}

std::vector<double> CancellingSlots(std::vector<double> r) {
  const size_t n = r.size();
  std::vector<double> slots(n, 0.0);
  if (n <= 1) return slots;
  if (n == 3) {
    const size_t longest = static_cast<size_t>(std::max_element(r.begin(), r.end()) - r.begin());
    const double others = r[0] + r[1] + r[2] - r[longest];
    r[longest] = std::min(r[longest], others);
    // v0 + v1 + v2 = 0 with |v0| = a along angle 0: |v0 + v1| = c fixes v1's
    // angle, counter-clockwise.
    const double a = r[0], b = r[1], c = r[2];
    if (a > 0.0 && b > 0.0) {
      const double cosine = std::clamp((c * c - a * a - b * b) / (2.0 * a * b), -1.0, 1.0);
      slots[1] = std::acos(cosine);
      const Vec2 sum{a + b * std::cos(slots[1]), b * std::sin(slots[1])};
      slots[2] = Norm(sum) > 0.0 ? std::atan2(-sum.y, -sum.x) : slots[1] + kPi;
      if (slots[2] < 0.0) slots[2] += 2.0 * kPi;
    } else {
      slots = {0.0, 2.0 * kPi / 3.0, 4.0 * kPi / 3.0};
    }
    return slots;
  }
  const double shortest = *std::min_element(r.begin(), r.end());
  for (size_t k = 0; k < n; ++k) {
    r[k] = shortest;
    slots[k] = 2.0 * kPi * static_cast<double>(k) / static_cast<double>(n);
  }
  return slots;
}

std::map<std::string, FlightCommand> OrbitPlanner::Commands(
    const WorldState& observed, const std::vector<Task>& tasks,
    const std::map<std::string, Vec2>& centres) {
  const ControllerOptions& o = config_.controller;
  const double t = observed.time;
  const double base_omega = o.orbit_speed / o.orbit_radius;
  // Phase groups: the robots of a centroid task, phase-locked in task
  // order; every other aircraft is a group of its own.
  std::map<std::string, std::vector<std::string>> groups;  // key -> robots
  std::map<std::string, std::string> group_of;
  for (const Task& task : tasks) {
    if (task.type != TaskType::kCentroid) continue;
    std::string key = task.id;
    for (const std::string& r : task.robots) key += "/" + r;
    for (const std::string& r : task.robots) {
      if (group_of.count(r)) continue;
      group_of[r] = key;
      groups[key].push_back(r);
    }
  }
  // Each aircraft's centre, its velocity (from successive centres,
  // smoothed, at most 60 % of max_speed) and the relative speed at which it
  // can circle it (CirclingSpeed).
  struct Aircraft {
    const VehicleSpec* spec = nullptr;
    const EntityState* state = nullptr;
    Orbit* orbit = nullptr;
    double speed = 0.0;   // relative to the centre
    double radius = 0.0;
    double slot = 0.0;
  };
  std::map<std::string, Aircraft> aircraft;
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
      orbit.velocity = Capped(0.5 * (orbit.velocity + velocity), 0.6 * spec.model.max_speed);
      orbit.centre = centre->second;
    }
    orbit.last_time = t;
    Aircraft& a = aircraft[spec.id];
    a.spec = &spec;
    a.state = state;
    a.orbit = &orbit;
    a.speed = o.adaptive_circling
                  ? CirclingSpeed(Norm(orbit.velocity), spec.model, o.orbit_speed, 2.0)
                  : o.orbit_speed;
    if (!group_of.count(spec.id)) {
      group_of[spec.id] = "/" + spec.id;
      groups["/" + spec.id].push_back(spec.id);
    }
  }
  // Per group: one angular rate (the fastest member's relative speed on
  // orbit_radius, at least orbit_speed's), radii of each member's speed at
  // that rate, slots at which the radii cancel (so the centroid of the
  // aircraft is that of the centres), and the phase clock.
  std::map<std::string, Clock> clocks;
  std::map<std::string, double> omegas;
  for (auto& [key, members] : groups) {
    std::vector<std::string> present;
    for (const std::string& id : members)
      if (aircraft.count(id)) present.push_back(id);
    if (present.empty()) continue;
    double omega = base_omega;
    for (const std::string& id : present) omega = std::max(omega, aircraft[id].speed / o.orbit_radius);
    std::vector<double> radii;
    for (const std::string& id : present) radii.push_back(aircraft[id].speed / omega);
    // An aircraft of no centroid task (the relay aircraft) is not
    // phase-locked: with free_orbit_radius it circles tighter and slower.
    if (key[0] == '/' && o.free_orbit_radius > 0.0) {
      omega = o.free_orbit_speed / o.free_orbit_radius;
      radii = {o.free_orbit_radius};
    }
    const std::vector<double> slots = CancellingSlots(radii);
    for (size_t k = 0; k < present.size(); ++k) {
      aircraft[present[k]].radius = radii[k];
      aircraft[present[k]].slot = slots[k];
    }
    const auto old = clocks_.find(key);
    Clock clock;
    if (old != clocks_.end()) {
      clock = old->second;
      clock.phase = WrapAngle(clock.phase + omega * (t - clock.last_time));
    } else {
      // A new group: the phase that best fits where its aircraft are now
      // (the mean of their angles about their centres less their slots).
      Vec2 sum{0.0, 0.0};
      for (const std::string& id : present) {
        const Aircraft& a = aircraft[id];
        const Vec2 away = a.state->position - a.orbit->centre;
        if (Norm(away) <= 0.0) continue;
        const double angle = std::atan2(away.y, away.x) - a.slot;
        sum = sum + Vec2{std::cos(angle), std::sin(angle)};
      }
      clock.phase = Norm(sum) > 0.0 ? std::atan2(sum.y, sum.x) : 0.0;
    }
    clock.last_time = t;
    clocks[key] = clock;
    omegas[key] = omega;
  }
  clocks_ = std::move(clocks);
  std::map<std::string, FlightCommand> commands;
  guidance_.clear();
  for (const auto& [id, a] : aircraft) {
    const std::string& key = group_of.at(id);
    const Orbit& orbit = *a.orbit;
    const EntityState& state = *a.state;
    // Transits: beyond two radii of its orbit from the centre the tracking
    // correction's cap grows from orbit_speed to transit_speed (reached at
    // three radii), so that a far goal is reached at up to transit_speed.
    double correction = o.orbit_speed;
    if (o.transit_speed > o.orbit_speed && a.radius > 0.0) {
      const double away = Norm(state.position - orbit.centre);
      const double f = std::clamp((away - 2.0 * a.radius) / a.radius, 0.0, 1.0);
      correction += f * (o.transit_speed - o.orbit_speed);
    }
    // Far from its orbit (more than two radii from the centre) an aircraft
    // whose straight way to the centre crosses an obstacle (grown by
    // obstacle_plan_margin) flies round it, at the first corner of the
    // shortest way, instead: over an obstacle it would see nothing.
    if (Norm(state.position - orbit.centre) > 2.0 * o.orbit_radius) {
      const Vec2 via = TransitWaypoint(grown_, corners_, state.position, orbit.centre);
      if (!(via == orbit.centre)) {
        OrbitReference transit;
        transit.centre = via;
        transit.time = t;
        transit.radius = 0.0;
        transit.omega = base_omega;
        // At `correction` (orbit_speed, or up to transit_speed) towards the
        // corner (gain 1/s: full speed until within that many metres of it).
        commands[id] =
            TrackOrbit(state, a.spec->model, transit, t, config_.time_step, 1.0, correction,
                       o.slow_turn_angle);
        guidance_[id] = {transit, 1.0, correction, o.slow_turn_angle};
        continue;
      }
    }
    OrbitReference reference;
    reference.centre = orbit.centre;
    reference.time = t;
    reference.centre_velocity = orbit.velocity;
    reference.radius = a.radius;
    reference.omega = omegas.at(key);
    reference.theta = clocks_.at(key).phase + a.slot - reference.omega * t;
    commands[id] = TrackOrbit(state, a.spec->model, reference, t, config_.time_step,
                              o.orbit_gain, correction, o.slow_turn_angle);
    guidance_[id] = {reference, o.orbit_gain, correction, o.slow_turn_angle};
  }
  return commands;
}

}  // namespace sim
}  // namespace mtmr
