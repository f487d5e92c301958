// Value types of the simulation and our own world: scripted paths and the
// fixed-wing guidance law (docs/simulation.md, "Vehicle model").
#include <algorithm>
#include <cassert>
#include <cmath>
#include <sstream>

#include "mtmr/simulation.h"

namespace mtmr {
namespace sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

double WrapAngle(double a) {
  while (a > kPi) a -= 2.0 * kPi;
  while (a < -kPi) a += 2.0 * kPi;
  return a;
}

Vec2 Scaled(Vec2 v, double length) {
  const double n = Norm(v);
  if (n == 0.0) return {0.0, 0.0};
  return (length / n) * v;
}

}  // namespace

const char* VehicleKindName(VehicleKind kind) {
  return kind == VehicleKind::kAmase ? "amase" : "agile";
}

double VehicleModel::TurnRadius(double speed) const {
  if (kind == VehicleKind::kAmase) return speed * speed / (kAmaseGravity * std::tan(max_bank));
  return speed / max_turn_rate;
}

bool VehicleModel::IsValid(std::string* error) const {
  auto fail = [error](const std::string& message) {
    if (error) *error = message;
    return false;
  };
  for (double v : {max_speed, min_speed, max_turn_rate, max_acceleration, loiter_radius,
                   approach_gain, nominal_speed, max_bank})
    if (!std::isfinite(v) || v <= 0.0) return fail("every vehicle model parameter must be positive");
  if (max_speed <= min_speed) return fail("max_speed must exceed min_speed");
  if (kind == VehicleKind::kAmase) {
    if (nominal_speed < min_speed || nominal_speed > max_speed)
      return fail("nominal_speed must lie between min_speed and max_speed");
    if (max_bank > 1.4) return fail("max_bank must be at most 1.4 rad (80 degrees)");
    if (!(command_delay >= 0.0 && command_delay <= 10.0))
      return fail("command_delay must lie in [0, 10] seconds");
    return true;
  }
  if (loiter_radius < min_speed / max_turn_rate)
    return fail("loiter_radius must be at least min_speed / max_turn_rate");
  return true;
}

bool operator==(const FlightCommand& a, const FlightCommand& b) {
  return a.heading == b.heading && a.speed == b.speed;
}
std::ostream& operator<<(std::ostream& os, const FlightCommand& c) {
  return os << "heading " << c.heading << " speed " << c.speed;
}

bool operator==(const VehicleModel& a, const VehicleModel& b) {
  return a.kind == b.kind && a.nominal_speed == b.nominal_speed && a.max_bank == b.max_bank &&
         a.command_delay == b.command_delay &&
         a.max_speed == b.max_speed && a.min_speed == b.min_speed &&
         a.max_turn_rate == b.max_turn_rate && a.max_acceleration == b.max_acceleration &&
         a.loiter_radius == b.loiter_radius && a.approach_gain == b.approach_gain;
}
bool operator==(const Route& a, const Route& b) {
  return a.speed == b.speed && a.waypoints == b.waypoints;
}
bool operator==(const VehicleSpec& a, const VehicleSpec& b) {
  return a.id == b.id && a.controlled == b.controlled && a.radius == b.radius &&
         a.colour == b.colour && a.start == b.start && a.heading == b.heading &&
         a.speed == b.speed && a.model == b.model && a.route == b.route &&
         a.appear_time == b.appear_time && a.vanish_at_end == b.vanish_at_end &&
         a.ground == b.ground;
}
bool operator==(const TaskSpec& a, const TaskSpec& b) {
  return a.id == b.id && a.type == b.type && a.coalition_size == b.coalition_size &&
         a.robots == b.robots && a.at_entity == b.at_entity && a.at_point == b.at_point &&
         a.tolerance == b.tolerance && a.between == b.between && a.range == b.range &&
         a.line_of_sight == b.line_of_sight && a.start_time == b.start_time &&
         a.end_time == b.end_time && a.priority == b.priority;
}
bool operator==(const MonitoringSpec& a, const MonitoringSpec& b) {
  return a.targets == b.targets && a.detection_range == b.detection_range &&
         a.range == b.range && a.line_of_sight == b.line_of_sight && a.priority == b.priority;
}
bool operator==(const EntityState& a, const EntityState& b) {
  return a.id == b.id && a.position == b.position && a.heading == b.heading &&
         a.speed == b.speed && a.present == b.present;
}
std::ostream& operator<<(std::ostream& os, const EntityState& s) {
  return os << s.id << " at " << s.position << " heading " << s.heading << " speed " << s.speed
            << (s.present ? "" : " (absent)");
}
bool operator==(const WorldState& a, const WorldState& b) {
  return a.time == b.time && a.entities == b.entities;
}
const EntityState* WorldState::Find(const std::string& id) const {
  for (const EntityState& e : entities)
    if (e.id == id) return e.present ? &e : nullptr;
  return nullptr;
}

int SimulationConfig::FindVehicle(const std::string& id) const {
  for (size_t i = 0; i < vehicles.size(); ++i)
    if (vehicles[i].id == id) return static_cast<int>(i);
  return -1;
}

EntityState SteerTowards(const EntityState& state, const VehicleModel& model, Vec2 goal,
                         Vec2 goal_velocity, double seconds) {
  const Vec2 to_goal = goal - state.position;
  const double distance = Norm(to_goal);
  // Track the goal's motion plus a closing term proportional to the distance.
  Vec2 desired = goal_velocity + Scaled(to_goal, std::min(model.max_speed,
                                                          model.approach_gain * distance));
  if (Norm(desired) < model.min_speed) {
    // Too slow to fly: circle the goal (a Lyapunov-style vector field that
    // converges to the loiter circle, counter-clockwise), on top of the
    // goal's own motion.
    const Vec2 away = state.position - goal;
    const double r = std::max(Norm(away), 1e-9);
    const double R = model.loiter_radius;
    const Vec2 radial = (1.0 / r) * away;
    const Vec2 tangent{-radial.y, radial.x};
    const Vec2 field = tangent + ((R - r) / R) * radial;
    desired = goal_velocity + Scaled(field, model.min_speed);
  }
  const double desired_speed = std::clamp(Norm(desired), model.min_speed, model.max_speed);
  const double desired_heading =
      Norm(desired) > 0.0 ? std::atan2(desired.y, desired.x) : state.heading;
  EntityState next = state;
  const double turn = std::clamp(WrapAngle(desired_heading - state.heading),
                                 -model.max_turn_rate * seconds, model.max_turn_rate * seconds);
  next.heading = WrapAngle(state.heading + turn);
  next.speed = state.speed + std::clamp(desired_speed - state.speed,
                                        -model.max_acceleration * seconds,
                                        model.max_acceleration * seconds);
  next.speed = std::clamp(next.speed, model.min_speed, model.max_speed);
  // Move along the mean heading of the step (exact for a constant turn to
  // first order).
  const double mean_heading = state.heading + 0.5 * turn;
  const double step = 0.5 * (state.speed + next.speed) * seconds;
  next.position = state.position + Vec2{step * std::cos(mean_heading),
                                        step * std::sin(mean_heading)};
  return next;
}

// KinematicFlight.step (OpenAMASE), level flight, no wind.  AMASE's angles
// are clockwise from north; ours counter-clockwise from +x, so a positive
// (right) AMASE bank is a negative one here and the formulas carry over with
// the sign of the heading error.
EntityState AmaseFrame(const EntityState& state, const VehicleModel& model, AmaseFlight* flight,
                       double seconds) {
  assert(model.kind == VehicleKind::kAmase);
  constexpr double kG = VehicleModel::kAmaseGravity;
  if (!flight->initialized) {
    flight->command_heading = state.heading;
    flight->command_speed = state.speed;
    flight->initialized = true;
  }
  EntityState next = state;
  const double speed = state.speed;
  // Bank set by the heading error, limited to max_bank and to the roll rate.
  const double error = WrapAngle(flight->command_heading - state.heading);
  const double target_bank =
      model.max_bank * (1.0 - std::exp(-VehicleModel::kAmaseHeadingGain * std::abs(error))) *
      (error > 0.0 ? 1.0 : error < 0.0 ? -1.0 : 0.0);
  const double roll = std::clamp(target_bank - flight->bank,
                                 -VehicleModel::kAmaseMaxBankRate * seconds,
                                 VehicleModel::kAmaseMaxBankRate * seconds);
  flight->bank += roll;
  // The coordinated turn: heading rate g tan(bank) / airspeed.
  if (flight->bank != 0.0 && speed > 0.0)
    next.heading = WrapAngle(state.heading + kG * std::tan(flight->bank) / speed * seconds);
  // Airspeed towards the command (a first-order lag, at most 10 m/s^2),
  // clamped to the configuration's range.
  const double du = std::clamp(flight->command_speed - speed,
                               -VehicleModel::kAmaseMaxAcceleration,
                               VehicleModel::kAmaseMaxAcceleration);
  next.speed = std::clamp(speed + du * seconds, model.min_speed, model.max_speed);
  // AMASE moves with the frame's starting airspeed along the new heading.
  next.position = state.position + Vec2{speed * seconds * std::cos(next.heading),
                                        speed * seconds * std::sin(next.heading)};
  return next;
}

namespace {

// WaypointFollower (OpenAMASE) on a one-waypoint mission whose waypoint is
// its own successor, the bridge's `--command waypoint`: within two turn
// radii of the waypoint it keeps switching to the same waypoint and holds
// its commanded heading; farther away it commands the bearing to it.
void AmaseWaypoint(const EntityState& state, const VehicleModel& model, Vec2 goal,
                   AmaseFlight* flight) {
  if (!flight->initialized) {
    flight->command_heading = state.heading;
    flight->initialized = true;
  }
  flight->command_speed = model.nominal_speed;
  const Vec2 to_goal = goal - state.position;
  if (Norm(to_goal) >= 2.0 * model.TurnRadius(state.speed))
    flight->command_heading = std::atan2(to_goal.y, to_goal.x);
}

}  // namespace

KinematicWorld::KinematicWorld(const SimulationConfig& config) : config_(&config) {
  for (const VehicleSpec& spec : config.vehicles) {
    Vehicle v;
    v.spec = &spec;
    v.state.id = spec.id;
    v.state.position = spec.start;
    v.state.heading = spec.heading;
    v.state.speed = spec.speed;
    vehicles_.push_back(v);
    Script(&vehicles_.back());
  }
}

WorldState KinematicWorld::State() const {
  WorldState state;
  state.time = time_;
  for (const Vehicle& v : vehicles_) state.entities.push_back(v.state);
  return state;
}

// Places an uncontrolled entity where its script has it at time_.
void KinematicWorld::Script(Vehicle* v) const {
  const VehicleSpec& spec = *v->spec;
  if (spec.controlled) return;
  v->state.present = time_ >= spec.appear_time - 1e-9;
  if (!spec.route) {
    v->state.position = spec.start;
    v->state.speed = 0.0;
    return;
  }
  const Route& route = *spec.route;
  double along = std::max(0.0, time_ - spec.appear_time) * route.speed;
  for (size_t i = 0; i + 1 < route.waypoints.size(); ++i) {
    const Vec2 a = route.waypoints[i];
    const Vec2 b = route.waypoints[i + 1];
    const double length = Norm(b - a);
    if (along <= length && length > 0.0) {
      v->state.position = a + (along / length) * (b - a);
      v->state.heading = std::atan2(b.y - a.y, b.x - a.x);
      v->state.speed = route.speed;
      return;
    }
    along -= length;
  }
  v->state.position = route.waypoints.back();
  v->state.speed = 0.0;
  if (spec.vanish_at_end) v->state.present = false;
}

// Collision avoidance (the rules of the air): when another present vehicle
// will pass closer than both radii plus kSafety within kHorizon seconds at
// the current velocities, steer 60 degrees to the right of the current
// heading.  Both vehicles of a head-on pair turn right and pass each other.
std::optional<Vec2> KinematicWorld::Evasion(const Vehicle& v) const {
  constexpr double kHorizon = 6.0;
  constexpr double kSafety = 15.0;
  const Vec2 p = v.state.position;
  const Vec2 vel{v.state.speed * std::cos(v.state.heading), v.state.speed * std::sin(v.state.heading)};
  for (const Vehicle& other : vehicles_) {
    if (&other == &v || !other.state.present) continue;
    const Vec2 dp = other.state.position - p;
    const Vec2 dv = Vec2{other.state.speed * std::cos(other.state.heading),
                         other.state.speed * std::sin(other.state.heading)} - vel;
    const double dv2 = Dot(dv, dv);
    const double t = dv2 > 0.0 ? std::clamp(-Dot(dp, dv) / dv2, 0.0, kHorizon) : 0.0;
    const double miss = Norm(dp + t * dv);
    if (miss < v.spec->radius + other.spec->radius + kSafety && Norm(dp) < 200.0) {
      const double heading = v.state.heading - kPi / 3.0;
      return p + Vec2{100.0 * std::cos(heading), 100.0 * std::sin(heading)};
    }
  }
  return std::nullopt;
}

void KinematicWorld::Advance(const std::map<std::string, Vec2>& goals,
                             const std::map<std::string, FlightCommand>& commands,
                             double seconds) {
  assert(seconds > 0.0);
  // OpenAMASE's aircraft: frames of 1/30 s (or fewer, shorter ones), no
  // collision avoidance (AMASE has none).
  const int frames = static_cast<int>(std::ceil(seconds / VehicleModel::kAmaseFrame - 1e-9));
  for (Vehicle& v : vehicles_) {
    if (!v.spec->controlled || v.spec->model.kind != VehicleKind::kAmase) continue;
    const auto command = commands.find(v.state.id);
    const auto goal = goals.find(v.state.id);
    // The tick's command acts model.command_delay after the tick (at once
    // when 0); until then the previous one flies.
    if (command != commands.end())
      v.pending.emplace_back(time_ + v.spec->model.command_delay, command->second);
    for (int k = 0; k < frames; ++k) {
      const double frame_time = time_ + k * (seconds / frames);
      while (!v.pending.empty() && v.pending.front().first <= frame_time + 1e-6) {
        v.flight.command_heading = v.pending.front().second.heading;
        v.flight.command_speed = v.pending.front().second.speed;
        v.flight.initialized = true;
        v.pending.pop_front();
      }
      if (command == commands.end() && goal != goals.end())
        AmaseWaypoint(v.state, v.spec->model, goal->second, &v.flight);
      v.state = AmaseFrame(v.state, v.spec->model, &v.flight, seconds / frames);
    }
  }
  const int substeps = std::max(1, config_->world_substeps);
  const double h = seconds / substeps;
  for (Vehicle& v : vehicles_) {
    if (!v.spec->controlled || v.spec->model.kind == VehicleKind::kAmase) continue;
    const auto it = goals.find(v.state.id);
    if (it == goals.end()) {
      // No goal: keep the course.
      for (int k = 0; k < substeps; ++k) {
        const Vec2 ahead = v.state.position +
                           Vec2{100.0 * std::cos(v.state.heading), 100.0 * std::sin(v.state.heading)};
        v.state = SteerTowards(v.state, v.spec->model, ahead, {0.0, 0.0}, h);
      }
      continue;
    }
    // The goal's velocity, estimated from the previous tick's goal (clamped
    // to the vehicle's top speed; zero on the first tick).
    if (v.last_goal) {
      const Vec2 velocity = (1.0 / seconds) * (it->second - *v.last_goal);
      v.goal_velocity = Norm(velocity) > v.spec->model.max_speed
                            ? Scaled(velocity, v.spec->model.max_speed)
                            : velocity;
    }
    v.last_goal = it->second;
  }
  // Step all controlled vehicles together so that each sees the others.
  for (int k = 0; k < substeps; ++k) {
    std::vector<EntityState> next;
    for (const Vehicle& v : vehicles_) {
      if (!v.spec->controlled || v.spec->model.kind == VehicleKind::kAmase || !v.last_goal ||
          !goals.count(v.state.id)) {
        next.push_back(v.state);
        continue;
      }
      const Vec2 goal = *v.last_goal + (k * h) * v.goal_velocity;
      if (const std::optional<Vec2> evade = Evasion(v)) {
        next.push_back(SteerTowards(v.state, v.spec->model, *evade, {0.0, 0.0}, h));
      } else {
        next.push_back(SteerTowards(v.state, v.spec->model, goal, v.goal_velocity, h));
      }
    }
    for (size_t i = 0; i < vehicles_.size(); ++i) vehicles_[i].state = next[i];
  }
  time_ += seconds;
  for (Vehicle& v : vehicles_) Script(&v);
}

}  // namespace sim
}  // namespace mtmr
