// Collision avoidance by sampled, rolled-out commands (avoidance.h).
#include "sim/avoidance.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <deque>
#include <limits>
#include <utility>

namespace mtmr {
namespace sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Seconds between predicted positions (3 AMASE frames).
constexpr double kStep = 0.1;
// The bank levels tried, as changes of the guidance's bank in fractions of
// max_bank (clamped to [-1, 1]; negative = to the right, clockwise): small
// changes first, right before left, so that ties go to the gentlest, right
// turn.
constexpr double kBankChanges[] = {-0.25, 0.25, -0.5, 0.5, -1.0, 1.0, -2.0, 2.0};
// Turns onto a heading this far (rad) right and left of the guidance's
// command, held.
constexpr double kHeadingChanges[] = {-0.6, 0.6, -1.2, 1.2};
// Airspeed changes tried, m/s (clamped to the model's range), and the
// model's min_speed and max_speed.
constexpr double kSpeedChanges[] = {-5.0, 5.0};
// How long a manoeuvre is flown before the guidance takes over again, in
// ticks (the whole horizon when the guidance is not known).
constexpr int kDurations[] = {1, 3, 6};
// A nominal heading error at least this large (rad; AMASE banks 94 % of
// max_bank there) is a turn onto a new heading, predicted as such, not a
// bank held for ever (when the guidance is not known).
constexpr double kTurnOntoHeading = 0.35;
// Verification rounds with full responsibility.
constexpr int kRounds = 3;
// Cost, in metres of mean deviation, of a turn to the left of the
// guidance's: right of way on ties.
constexpr double kLeftBias = 0.01;
// Cost, in metres, of avoiding to the other side than on the last tick: an
// avoidance does not swing from one side to the other.
constexpr double kSwitchCost = 3.0;
// An uncontrolled aircraft's track restarts after a gap of this many
// seconds, or a step faster than kTrackJump m/s (a new track).
constexpr double kTrackGap = 5.0;
constexpr double kTrackJump = 200.0;
// Below this speed (m/s) a step's heading means nothing: no turn rate.
constexpr double kTurnMinSpeed = 1.0;
// The largest observed turn rate predicted on, rad/s.
constexpr double kMaxObservedTurnRate = 1.0;
// Seconds over which an uncontrolled aircraft's turns are predicted.
constexpr double kTurnHorizon = 4.0;
// A smaller observed turn rate (rad/s) is straight on.
constexpr double kMinObservedTurnRate = 1e-3;

// An uncontrolled aircraft flies its route at constant speed, turning
// at its corners at once (up to 1.75 rad in generated missions).  A last
// step this much shorter than the one before (a fraction) is the chord of a
// corner; two steps this close in length and heading (rad) are a straight
// leg.
constexpr double kCornerDeficit = 0.01;
constexpr double kSteadyAngle = 0.01;
// Its sharp turns: at once, this far (rad) right and left of its last
// step's heading, then straight on, over kSharpHorizon seconds.  Coming
// closer to them than required costs kSharpWeight metres of deviation per
// metre; they do not make a conflict of their own (kSharpConflict).
constexpr double kSharpTurn = 0.5 * kPi;
constexpr double kSharpHorizon = 3.0;
constexpr double kSharpWeight = 0.25;
constexpr bool kSharpConflict = false;

double WrapAngle(double a) { return std::remainder(a, 2.0 * kPi); }

// `v` turned by `a` rad (counter-clockwise).
Vec2 Rotate(Vec2 v, double a) {
  return {v.x * std::cos(a) - v.y * std::sin(a), v.x * std::sin(a) + v.y * std::cos(a)};
}

// The heading error (command - heading) at which AMASE banks `fraction` of
// max_bank (bank = max_bank (1 - exp(-8 |error|))); a right angle for a
// full bank.
double ErrorForBank(double fraction) {
  const double f = std::abs(fraction);
  if (f <= 0.0) return 0.0;
  const double e = f >= 0.999 ? 0.5 * kPi : -std::log(1.0 - f) / VehicleModel::kAmaseHeadingGain;
  return fraction > 0.0 ? e : -e;
}

// The inverse: the fraction of max_bank AMASE banks at heading error `error`.
double BankForError(double error) {
  const double f = 1.0 - std::exp(-VehicleModel::kAmaseHeadingGain * std::abs(error));
  return error >= 0.0 ? f : -f;
}

// The smallest |a + s (b - a)| over s in [0, 1].
double SegmentMinimum(Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double dd = Dot(d, d);
  const double s = dd > 0.0 ? std::clamp(-Dot(a, d) / dd, 0.0, 1.0) : 0.0;
  return Norm(a + s * d);
}

using Path = std::vector<Vec2>;
// Distances (or shortfalls) against the straight futures, the turning ones
// and the sharp turns of an uncontrolled aircraft.
struct Gaps {
  double sure = 0.0;
  double turning = 0.0;
  double sharp = 0.0;
};  // positions at 0, kStep, 2 kStep, ...

// The path from `p` at constant speed |v|, the heading of `v` changing at
// `rate` rad/s (0: straight on), at 0, kStep, ..., steps kStep.
Path Extrapolate(Vec2 p, Vec2 v, double rate, int steps) {
  Path path;
  path.reserve(steps + 1);
  const double u = Norm(v);
  const double h = std::atan2(v.y, v.x);
  for (int k = 0; k <= steps; ++k) {
    const double t = k * kStep;
    if (std::abs(rate) < 1e-9 || u <= 0.0) {
      path.push_back(p + t * v);
    } else {
      const double r = u / rate;
      path.push_back({p.x + r * (std::sin(h + rate * t) - std::sin(h)),
                      p.y - r * (std::cos(h + rate * t) - std::cos(h))});
    }
  }
  return path;
}

// The smallest distance between two paths from kStep on (the present is
// what it is), the positions between samples interpolated linearly.
double PathDistance(const Path& a, const Path& b) {
  double best = kInfinity;
  const size_t size = std::min(a.size(), b.size());
  for (size_t k = 1; k + 1 < size; ++k)
    best = std::min(best, SegmentMinimum(a[k] - b[k], a[k + 1] - b[k + 1]));
  return best;
}

// One manoeuvre: a heading error held (a bank) and an airspeed; or, with
// `fixed_heading`, the command heading heading0 + error held (a turn onto
// it, then straight on); flown for `ticks` ticks, then the guidance again
// (0 = the guidance's own command).
struct Manoeuvre {
  double error = 0.0;
  double speed = 0.0;
  bool fixed_heading = false;
  int ticks = 0;
};

bool operator==(const Manoeuvre& a, const Manoeuvre& b) {
  return a.error == b.error && a.speed == b.speed && a.fixed_heading == b.fixed_heading &&
         a.ticks == b.ticks;
}

// The side of the guidance's command a manoeuvre turns to: -1 right, +1
// left, 0 neither (a change of speed only, or the guidance itself).
int Side(const Manoeuvre& m, double guidance_error) {
  if (m.ticks == 0) return 0;
  if (m.error > guidance_error + 1e-9) return 1;
  if (m.error < guidance_error - 1e-9) return -1;
  return 0;
}

// What a prediction starts from.
struct Start {
  const EntityState* state = nullptr;
  const VehicleModel* model = nullptr;
  double bank = 0.0;
  FlightCommand acting;  // flying until the delay has passed
  double time = 0.0;     // of the observation
  double hold = 0.0;     // s, one tick
  const OrbitGuidance* guidance = nullptr;  // null: not known
  FlightCommand nominal;                    // the guidance's command now
};

// The path of an AMASE aircraft flying manoeuvre `m` from `start` for
// `steps` steps of kStep: the command acting now until command_delay has
// passed, then the manoeuvre's command each tick for m.ticks ticks (the
// first tick heading0 + error held; then, unless fixed_heading, the
// heading + error of each step: the bank held), then the guidance's command
// of each tick (TrackOrbit on its reference; not known: the manoeuvre goes
// on).  m.ticks == 0 is the guidance's own command, then the guidance.
Path Predict(const Start& start, const Manoeuvre& m, int steps) {
  const VehicleModel& model = *start.model;
  const double delay = model.command_delay;
  const double hold = start.hold;
  Path path;
  path.reserve(steps + 1);
  path.push_back(start.state->position);
  EntityState s = *start.state;
  AmaseFlight flight;
  flight.bank = start.bank;
  flight.initialized = true;
  flight.command_heading = start.acting.heading;
  flight.command_speed = start.acting.speed;
  // The command issued on the current tick and when it acts.
  FlightCommand issued = start.acting;
  double acts = 0.0;
  int tick = -1;
  bool following = m.ticks == 0;  // the guidance's commands
  const bool guided = start.guidance != nullptr;
  auto step = [&](double seconds) {
    s = AmaseFrame(s, model, &flight, seconds);
  };
  for (int k = 0; k < steps; ++k) {
    const double t = k * kStep;
    const int this_tick = static_cast<int>(std::floor(t / hold + 1e-9));
    if (this_tick != tick) {
      // A tick: a new command, acting after the delay.
      tick = this_tick;
      if (tick == 0) {
        issued = m.ticks == 0 ? start.nominal
                              : FlightCommand{WrapAngle(s.heading + m.error), m.speed};
      } else if (following || (guided && tick >= m.ticks)) {
        following = true;
        if (guided) {
          const OrbitGuidance& g = *start.guidance;
          issued = TrackOrbit(s, model, g.reference, start.time + t, hold, g.gain,
                              g.max_correction, g.slow_turn_angle);
        } else if (m.ticks == 0) {
          // Not known: the guidance's turn continued (a bank held), or its
          // new heading held.
          const double e = WrapAngle(start.nominal.heading - start.state->heading);
          if (std::abs(e) < kTurnOntoHeading) issued.heading = WrapAngle(s.heading + e);
        }
      }
      acts = start.time + tick * hold + delay;
    }
    // Within a manoeuvre that holds its bank, the command follows the
    // heading every step once its first tick is over.
    if (!following && tick >= 1 && !m.fixed_heading) {
      issued.heading = WrapAngle(s.heading + m.error);
      issued.speed = m.speed;
    }
    const double now = start.time + t;
    if (acts > now + 1e-9 && acts < now + kStep - 1e-9) {
      step(acts - now);  // the previous command until the new one acts
      flight.command_heading = issued.heading;
      flight.command_speed = issued.speed;
      step(now + kStep - acts);
    } else {
      if (acts <= now + 1e-9) {
        flight.command_heading = issued.heading;
        flight.command_speed = issued.speed;
      }
      step(kStep);
    }
    path.push_back(s.position);
  }
  return path;
}

// One vehicle the filter sees.
struct Body {
  const VehicleSpec* spec = nullptr;
  const EntityState* state = nullptr;
  bool steerable = false;  // a controlled AMASE aircraft with a command
  Start start;             // steerable
  Vec2 velocity;           // others: extrapolated
  double extra = 0.0;      // uncontrolled: avoidance_intruder_margin
  double reach = 0.0;      // the farthest it can fly over the horizon, m
  Path nominal_path;       // the guidance's command (others: extrapolated)
  Path path;               // the chosen one
  // Uncontrolled: the other paths it may fly (CollisionAvoidance::Futures):
  // straight on (kept as `path` is) and turning (kept when possible).
  std::vector<Path> sure;
  std::vector<Path> turning;
  std::vector<Path> sharp;
  std::vector<Manoeuvre> candidates;  // steerable, [0] = the guidance's
  std::vector<Path> paths;            // their paths, computed on demand
  double guidance_error = 0.0;        // heading error of the guidance's command
  int chosen = 0;
  int last_side = 0;  // the side it avoided to on the last tick (Side)
};

}  // namespace

CollisionAvoidance::CollisionAvoidance(const SimulationConfig& config) : config_(config) {}

double CollisionAvoidance::EstimateBank(const VehicleSpec& spec, const EntityState& now,
                                        double time, FlightCommand* acting) const {
  const auto it = memory_.find(spec.id);
  const double dt = it == memory_.end() ? 0.0 : time - it->second.time;
  if (it == memory_.end() || !(dt > 0.0) || dt > 5.0) {
    // First seen (or a gap): level, flying its present heading and speed,
    // as an AMASE autopilot before its first command.
    acting->heading = now.heading;
    acting->speed = now.speed;
    return 0.0;
  }
  // The last tick again, frame by frame, as the world flew it.
  const Memory& m = it->second;
  const double delay = spec.model.command_delay;
  EntityState s = m.state;
  AmaseFlight flight;
  flight.bank = m.bank;
  flight.initialized = true;
  const int frames = static_cast<int>(std::ceil(dt / VehicleModel::kAmaseFrame - 1e-9));
  for (int k = 0; k < frames; ++k) {
    const bool sent = k * (dt / frames) >= delay - 1e-6;
    const FlightCommand& c = sent ? m.sent : m.acting;
    flight.command_heading = c.heading;
    flight.command_speed = c.speed;
    s = AmaseFrame(s, spec.model, &flight, dt / frames);
  }
  *acting = delay < dt ? m.sent : m.acting;
  return flight.bank;
}

void CollisionAvoidance::Futures(const std::string& id, int steps, double turn_rate,
                                 std::vector<std::vector<Vec2>>* sure,
                                 std::vector<std::vector<Vec2>>* turning,
                                 std::vector<std::vector<Vec2>>* sharp, double* speed,
                                 Vec2* velocity, bool* known) const {
  *speed = 0.0;
  const auto it = tracks_.find(id);
  if (it == tracks_.end() || it->second.size() < 2) return;
  const auto& track = it->second;
  const size_t n = track.size();
  const double dt1 = track[n - 1].first - track[n - 2].first;
  const Vec2 v1 = (1.0 / dt1) * (track[n - 1].second - track[n - 2].second);
  *speed = Norm(v1);
  const Vec2 now = track[n - 1].second;
  *known = false;
  // Its velocity from now, when the last two steps tell it: a corner in the
  // last step, a corner in the step before (the last one is on the new
  // leg), or two equal steps.  Then the velocity fitted over 2 s, which lags
  // a corner, and the last step, a chord of the corner, are only possible.
  if (n >= 3) {
    const double dt0 = track[n - 2].first - track[n - 3].first;
    const Vec2 v0 = (1.0 / dt0) * (track[n - 2].second - track[n - 3].second);
    const double s0 = Norm(v0), s1 = Norm(v1);
    if (s0 > kTurnMinSpeed && s1 > kTurnMinSpeed) {
      if (s1 < s0 * (1.0 - kCornerDeficit)) {
        // A corner within the last step at constant speed s0: the step is
        // s0 dt1 (tau u + (1 - tau) w), u the heading before, w after.
        const Vec2 c = (1.0 / s0) * v1;
        const Vec2 u = (1.0 / s0) * v0;
        const double cc = Dot(c, c), cu = Dot(c, u);
        if (1.0 - cu > 1e-9) {
          const double tau = (1.0 - cc) / (2.0 * (1.0 - cu));
          if (tau > 0.0 && tau < 1.0) {
            const Vec2 w = (1.0 / (1.0 - tau)) * (c - tau * u);
            *velocity = (s0 / Norm(w)) * w;
            *known = true;
            *speed = s0;
          }
        }
      } else if (s0 < s1 * (1.0 - kCornerDeficit)) {
        *velocity = v1;  // the corner was in the step before: on as now
        *known = true;
      } else if (std::abs(s1 - s0) <= kCornerDeficit * s1 &&
                 std::abs(WrapAngle(std::atan2(v1.y, v1.x) - std::atan2(v0.y, v0.x))) <
                     kSteadyAngle) {
        *velocity = v1;  // two equal steps: straight on
        *known = true;
      }
    }
  }
  // Straight on at its last step's velocity (a turn is seen one tick after
  // it began, not when the fitted velocity has caught up with it), unless
  // the velocity is known.
  if (*known) {
    if (Norm(*velocity - v1) > 1e-6) turning->push_back(Extrapolate(now, v1, 0.0, steps));
  } else {
    sure->push_back(Extrapolate(now, v1, 0.0, steps));
  }
  if (*speed <= kTurnMinSpeed) return;
  // Turning right and left at turn_rate from its last step's heading.
  // The turns are predicted over kTurnHorizon at most: farther out they
  // sweep wide (61 m abeam after 6 s at 0.2 rad/s and 17 m/s), where the
  // next ticks see the turn in time.
  const int turn_steps = std::min(steps, static_cast<int>(std::lround(kTurnHorizon / kStep)));
  if (turn_rate > 0.0) {
    turning->push_back(Extrapolate(now, v1, -turn_rate, turn_steps));
    turning->push_back(Extrapolate(now, v1, turn_rate, turn_steps));
  }
  // Turning sharply at once, as at a corner of its route.
  if (kSharpWeight > 0.0) {
    const int sharp_steps = std::min(steps, static_cast<int>(std::lround(kSharpHorizon / kStep)));
    for (const double a : {-kSharpTurn, kSharpTurn}) {
      sharp->push_back(Extrapolate(now, Rotate(v1, a), 0.0, sharp_steps));
    }
  }
  if (n < 3) return;
  const double dt0 = track[n - 2].first - track[n - 3].first;
  const Vec2 v0 = (1.0 / dt0) * (track[n - 2].second - track[n - 3].second);
  if (Norm(v0) <= kTurnMinSpeed) return;
  // On at its observed turn rate (the heading change between its last two
  // steps, at most kMaxObservedTurnRate), from its heading now.
  const double rate = std::clamp(
      WrapAngle(std::atan2(v1.y, v1.x) - std::atan2(v0.y, v0.x)) / (0.5 * (dt0 + dt1)),
      -kMaxObservedTurnRate, kMaxObservedTurnRate);
  if (std::abs(rate) <= kMinObservedTurnRate) return;
  const double a = 0.5 * rate * dt1;  // from the middle of the last step to now
  turning->push_back(Extrapolate(now, Rotate(v1, a), rate, turn_steps));
}

std::vector<std::string> CollisionAvoidance::Filter(
    const WorldState& observed, const VelocityEstimator& velocities,
    const std::map<std::string, OrbitGuidance>& guidance,
    std::map<std::string, FlightCommand>* commands) {
  assert(commands != nullptr);
  const ControllerOptions& o = config_.controller;
  const double horizon = o.avoidance_horizon;
  const int steps = std::max(2, static_cast<int>(std::ceil(horizon / kStep - 1e-9)));
  const int horizon_ticks = static_cast<int>(std::ceil(horizon / config_.time_step));
  const double required = o.separation_distance + o.avoidance_margin;

  // The last positions of the uncontrolled aircraft.
  for (const VehicleSpec& spec : config_.vehicles) {
    if (spec.controlled || spec.ground) continue;
    const EntityState* state = observed.Find(spec.id);
    if (state == nullptr) {
      tracks_.erase(spec.id);
      continue;
    }
    std::deque<std::pair<double, Vec2>>& track = tracks_[spec.id];
    if (!track.empty()) {
      const double dt = observed.time - track.back().first;
      if (!(dt > 0.0)) continue;
      if (dt > kTrackGap || Norm(state->position - track.back().second) > kTrackJump * dt)
        track.clear();
    }
    track.emplace_back(observed.time, state->position);
    while (track.size() > 3) track.pop_front();
  }

  // The aircraft present (ground entities are flown over).
  std::vector<Body> bodies;
  for (const VehicleSpec& spec : config_.vehicles) {
    if (spec.ground) continue;
    const EntityState* state = observed.Find(spec.id);
    if (state == nullptr) continue;
    Body b;
    b.spec = &spec;
    b.state = state;
    const auto command = commands->find(spec.id);
    b.steerable =
        spec.controlled && spec.model.kind == VehicleKind::kAmase && command != commands->end();
    if (b.steerable) {
      Start& start = b.start;
      start.state = state;
      start.model = &spec.model;
      start.bank = EstimateBank(spec, *state, observed.time, &start.acting);
      start.time = observed.time;
      start.hold = config_.time_step;
      const auto g = guidance.find(spec.id);
      start.guidance = g != guidance.end() ? &g->second : nullptr;
      start.nominal = command->second;
      b.reach = std::max(spec.model.max_speed, state->speed) * horizon;
      b.guidance_error = WrapAngle(start.nominal.heading - state->heading);
      // Candidates: the guidance's command, then each speed (the
      // guidance's, a little slower and faster, the extremes) with the
      // guidance's heading, banks changed and headings changed, each flown
      // for a few ticks (known guidance) or throughout.
      const VehicleModel& model = spec.model;
      std::vector<double> speeds = {start.nominal.speed};
      auto add_speed = [&](double u) {
        u = std::clamp(u, model.min_speed, model.max_speed);
        for (double v : speeds)
          if (std::abs(u - v) < 1.0) return;
        speeds.push_back(u);
      };
      for (double du : kSpeedChanges) add_speed(start.nominal.speed + du);
      add_speed(model.min_speed);
      add_speed(model.max_speed);
      const double bank = BankForError(b.guidance_error);
      std::vector<Manoeuvre> manoeuvres;
      for (double u : speeds) {
        if (u != start.nominal.speed) manoeuvres.push_back({b.guidance_error, u, true, 0});
        for (double df : kBankChanges)
          manoeuvres.push_back({ErrorForBank(std::clamp(bank + df, -1.0, 1.0)), u, false, 0});
        for (double dh : kHeadingChanges)
          manoeuvres.push_back({std::clamp(b.guidance_error + dh, -3.0, 3.0), u, true, 0});
      }
      b.candidates.push_back(Manoeuvre{});
      for (const int ticks : kDurations) {
        if (start.guidance == nullptr && ticks != kDurations[0]) continue;
        for (Manoeuvre m : manoeuvres) {
          m.ticks = start.guidance != nullptr ? ticks : horizon_ticks + 1;
          if (std::find(b.candidates.begin(), b.candidates.end(), m) == b.candidates.end())
            b.candidates.push_back(m);
        }
      }
      const auto last = memory_.find(spec.id);
      if (last != memory_.end()) b.last_side = last->second.side;
      b.nominal_path = Predict(start, b.candidates[0], steps);
    } else {
      // Controlled but not commanded: on as it flies; uncontrolled: at the
      // velocity of its observed positions, and its other futures.
      b.velocity = spec.controlled ? Vec2{state->speed * std::cos(state->heading),
                                          state->speed * std::sin(state->heading)}
                                   : velocities.Velocity(spec.id);
      b.reach = Norm(b.velocity) * horizon;
      b.nominal_path = Extrapolate(state->position, b.velocity, 0.0, steps);
      if (!spec.controlled) {
        b.extra = o.avoidance_intruder_margin;
        double speed = 0.0;
        Vec2 velocity;
        bool known = false;
        Futures(spec.id, steps, o.avoidance_intruder_turn_rate, &b.sure, &b.turning, &b.sharp,
                &speed, &velocity, &known);
        if (known) {
          b.turning.push_back(b.nominal_path);
          b.nominal_path = Extrapolate(state->position, velocity, 0.0, steps);
        }
        b.reach = std::max(b.reach, speed * horizon);
      }
    }
    b.path = b.nominal_path;
    bodies.push_back(std::move(b));
  }
  const size_t n = bodies.size();

  // Pairs that can come near within the horizon, and those predicted too
  // close on the guidance's commands.
  std::vector<std::vector<bool>> near(n, std::vector<bool>(n, false));
  std::vector<std::vector<bool>> conflict(n, std::vector<bool>(n, false));
  bool any = false;
  // Beyond the radii: the separation, the margin, and against an
  // uncontrolled aircraft the intruder margin.
  auto clearance = [&](size_t i, size_t j) {
    return bodies[i].spec->radius + bodies[j].spec->radius + required + bodies[i].extra +
           bodies[j].extra;
  };
  // The closest path `p` comes to body j's path `q` and its other straight
  // futures (.first), and to its turning ones (.second; infinity: none).
  auto apart = [&](const Path& p, size_t j, const Path& q) {
    Gaps d{PathDistance(p, q), kInfinity, kInfinity};
    for (const Path& f : bodies[j].sure) d.sure = std::min(d.sure, PathDistance(p, f));
    for (const Path& f : bodies[j].turning) d.turning = std::min(d.turning, PathDistance(p, f));
    for (const Path& f : bodies[j].sharp) d.sharp = std::min(d.sharp, PathDistance(p, f));
    return d;
  };
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 1; j < n; ++j) {
      if (!bodies[i].steerable && !bodies[j].steerable) continue;
      const double gap = Norm(bodies[i].state->position - bodies[j].state->position);
      if (gap > bodies[i].reach + bodies[j].reach + clearance(i, j)) continue;
      near[i][j] = near[j][i] = true;
      const Gaps d = bodies[i].steerable
                         ? apart(bodies[i].nominal_path, j, bodies[j].nominal_path)
                         : apart(bodies[j].nominal_path, i, bodies[i].nominal_path);
      if (std::min({d.sure, d.turning, kSharpConflict ? d.sharp : kInfinity}) <
          clearance(i, j)) {
        conflict[i][j] = conflict[j][i] = true;
        any = true;
      }
    }
  }

  auto path_of = [&](Body& b, int c) -> const Path& {
    if (b.paths.empty()) b.paths.resize(b.candidates.size());
    if (c == 0) return b.nominal_path;
    Path& p = b.paths[c];
    if (p.empty()) p = Predict(b.start, b.candidates[c], steps);
    return p;
  };
  // The shortfall of aircraft i's path `p` against the others (negative:
  // closer than required somewhere), reciprocal against the controlled
  // aircraft of a predicted conflict: its deviation from the guidance's path
  // doubled against their guidance paths.  .first against the paths the
  // others fly straight on, .second against the uncontrolled ones' turns.
  auto shortfall = [&](size_t i, const Path& p, bool reciprocal) {
    Gaps worst{kInfinity, kInfinity, kInfinity};
    Path doubled;
    for (size_t j = 0; j < n; ++j) {
      if (!near[i][j]) continue;
      Gaps d{kInfinity, kInfinity, kInfinity};
      if (reciprocal && bodies[j].steerable && conflict[i][j]) {
        if (doubled.empty()) {
          doubled.resize(p.size());
          for (size_t k = 0; k < p.size(); ++k)
            doubled[k] = p[k] + (p[k] - bodies[i].nominal_path[k]);
        }
        d.sure = PathDistance(doubled, bodies[j].nominal_path);
      } else {
        d = apart(p, j, reciprocal ? bodies[j].nominal_path : bodies[j].path);
      }
      worst.sure = std::min(worst.sure, d.sure - clearance(i, j));
      worst.turning = std::min(worst.turning, d.turning - clearance(i, j));
      worst.sharp = std::min(worst.sharp, d.sharp - clearance(i, j));
    }
    return worst;
  };
  // The candidate nearest the guidance's among those that keep the
  // separation from the others' straight paths and from the turns of the
  // uncontrolled; or, when none does, the one that comes least close to the
  // straight paths, and among those least close to the turns.
  auto choose = [&](size_t i, bool reciprocal, double* chosen_cost = nullptr) {
    Body& b = bodies[i];
    int best = 0;
    std::pair<double, double> best_short{-kInfinity, -kInfinity};
    double best_cost = kInfinity;
    for (int c = 0; c < static_cast<int>(b.candidates.size()); ++c) {
      const Path& p = path_of(b, c);
      const Gaps g = shortfall(i, p, reciprocal);
      const std::pair<double, double> s{std::min(0.0, g.sure), std::min(0.0, g.turning)};
      // Lexicographic, each within 1e-9.
      const int order = s.first < best_short.first - 1e-9    ? -1
                        : s.first > best_short.first + 1e-9  ? 1
                        : s.second < best_short.second - 1e-9 ? -1
                        : s.second > best_short.second + 1e-9 ? 1
                                                               : 0;
      if (order < 0) continue;
      double cost = 0.0;
      for (size_t k = 1; k < p.size(); ++k) cost += Norm(p[k] - b.nominal_path[k]);
      cost /= static_cast<double>(p.size() - 1);
      const int side = Side(b.candidates[c], b.guidance_error);
      if (side > 0) cost += kLeftBias;
      if (side != 0 && side == -b.last_side) cost += kSwitchCost;
      cost += kSharpWeight * std::max(0.0, -g.sharp);
      if (order > 0 || cost < best_cost) {
        best = c;
        best_short = s;
        best_cost = cost;
      }
    }
    if (chosen_cost != nullptr) *chosen_cost = best_cost;
    return best;
  };

  if (any) {
    if (o.avoidance_reciprocal) {
      // Shared responsibility: each aircraft in a predicted conflict
      // against the others' guidance paths, its deviation doubled.
      std::vector<int> choice(n, 0);
      for (size_t i = 0; i < n; ++i) {
        if (!bodies[i].steerable) continue;
        bool involved = false;
        for (size_t j = 0; j < n; ++j) involved = involved || conflict[i][j];
        if (involved) choice[i] = choose(i, true);
      }
      for (size_t i = 0; i < n; ++i) {
        if (!bodies[i].steerable) continue;
        bodies[i].chosen = choice[i];
        bodies[i].path = path_of(bodies[i], choice[i]);
      }
    }
    // The aircraft that can keep the separation at the smallest cost (its
    // best candidate against the others' present paths) goes first.
    std::vector<double> fix(n, 0.0);
    for (size_t i = 0; i < n; ++i) {
      bool involved = false;
      for (size_t j = 0; j < n; ++j) involved = involved || conflict[i][j];
      if (bodies[i].steerable && involved) choose(i, false, &fix[i]);
    }
    std::vector<size_t> order;
    for (size_t i = 0; i < n; ++i) order.push_back(i);
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return fix[a] < fix[b]; });
    // Whoever is too close to another's chosen path (the guidance's, until
    // it chose another) chooses again, taking all of it.
    for (int round = 0; round < kRounds; ++round) {
      bool changed = false;
      for (size_t i : order) {
        Body& b = bodies[i];
        if (!b.steerable) continue;
        const Gaps s = shortfall(i, b.path, false);
        if (s.sure >= 0.0 && s.turning >= 0.0 && (!kSharpConflict || s.sharp >= 0.0)) continue;
        const int c = choose(i, false);
        if (c == b.chosen) continue;
        b.chosen = c;
        b.path = path_of(b, c);
        changed = true;
      }
      if (!changed) break;
    }
  }

  std::vector<std::string> avoided;
  for (const Body& b : bodies) {
    if (!b.steerable) continue;
    FlightCommand sent = b.start.nominal;
    if (b.chosen != 0) {
      const Manoeuvre& m = b.candidates[b.chosen];
      sent.heading = WrapAngle(b.state->heading + m.error);
      sent.speed = m.speed;
      (*commands)[b.spec->id] = sent;
      avoided.push_back(b.spec->id);
    }
    Memory& memory = memory_[b.spec->id];
    memory.state = *b.state;
    memory.time = observed.time;
    memory.bank = b.start.bank;
    memory.acting = b.start.acting;
    memory.sent = sent;
    memory.side = b.chosen != 0 ? Side(b.candidates[b.chosen], b.guidance_error) : 0;
  }
  return avoided;
}

}  // namespace sim
}  // namespace mtmr
