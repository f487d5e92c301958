// The OpenAMASE bridge: AMASE states in, controller ticks, rate-limited
// commands out (bridge.h).
#include "amase/bridge.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <system_error>
#include <thread>
#include <utility>

#include <nlohmann/json.hpp>

#include "core/file_util.h"
#include "lmcp/cmasi.h"
#include "lmcp/schema.h"
#include "lmcp/tcp.h"
#include "sim/velocity.h"

namespace mtmr {
namespace amase {

using lmcp::AirVehicleConfiguration;
using lmcp::AirVehicleState;
using lmcp::AltitudeType;
using lmcp::As;
using lmcp::CommandStatusType;
using lmcp::EntityConfiguration;
using lmcp::EntityState;
using lmcp::FromObject;
using lmcp::LmcpConnection;
using lmcp::Location3D;
using lmcp::LoiterAction;
using lmcp::LoiterDirection;
using lmcp::LoiterType;
using lmcp::MakeMessage;
using lmcp::Message;
using lmcp::MissionCommand;
using lmcp::Object;
using lmcp::ReadError;
using lmcp::ReadResult;
using lmcp::SessionStatus;
using lmcp::SimulationStatusType;
using lmcp::SpeedType;
using lmcp::ToObject;
using lmcp::TurnType;
using lmcp::VehicleActionCommand;
using lmcp::Waypoint;
using lmcp::kAirVehicleConfigurationType;
using lmcp::kAirVehicleStateType;
using lmcp::kEntityConfigurationType;
using lmcp::kEntityStateType;
using lmcp::kSessionStatusType;
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTimeEpsilon = 1e-9;
// At most this many warnings of one kind (bad frames, mismatches).
constexpr int kMaxWarnings = 5;
// Times later than this past options.duration are out of range.
constexpr double kMaxLateSeconds = 60.0;

// Where a scripted uncontrolled vehicle is at time 0.
Vec2 InitialPosition(const sim::VehicleSpec& spec) {
  if (spec.route && !spec.route->waypoints.empty()) return spec.route->waypoints.front();
  return spec.start;
}

std::string FormatSeconds(double seconds) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", seconds);
  return buffer;
}

std::string FormatMetres(double metres) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.0f", metres);
  return buffer;
}

std::string FormatPoint(Vec2 p) { return "(" + FormatMetres(p.x) + ", " + FormatMetres(p.y) + ")"; }

}  // namespace

// ---------------------------------------------------------------- mapping --

Scenario SimulationScenario(const sim::SimulationConfig& config) {
  Scenario scenario;
  scenario.file = config.file;
  for (const sim::VehicleSpec& v : config.vehicles) {
    if (!v.controlled) continue;
    Robot robot;
    robot.id = v.id;
    robot.start = v.start;
    robot.radius = v.radius;
    robot.location = v.location;
    scenario.robots.push_back(robot);
  }
  for (const sim::VehicleSpec& v : config.vehicles) {
    if (v.controlled) continue;
    Target target;
    target.id = v.id;
    target.position = InitialPosition(v);
    target.location = v.location;
    scenario.targets.push_back(target);
  }
  scenario.obstacles = config.obstacles;
  scenario.workspace = config.area;
  return scenario;
}

bool ExportSimulationScenario(const sim::SimulationConfig& config,
                              const AmaseExportOptions& options, AmaseExport* out, Error* error) {
  // What the world moves, moved by AMASE: the robots' models, headings and
  // speeds; the targets' routes and appearance times (AmaseEntities order).
  std::vector<AmaseMotion> motions;
  for (bool controlled : {true, false})
    for (const sim::VehicleSpec& v : config.vehicles) {
      if (v.controlled != controlled) continue;
      AmaseMotion motion;
      motion.heading = v.heading;
      motion.speed = v.speed;
      if (controlled) motion.model = &v.model;
      if (v.route) motion.route = &*v.route;
      motion.appear_time = v.appear_time;
      motions.push_back(motion);
    }
  return ExportAmaseScenario(SimulationScenario(config), motions, options, out, error);
}

bool ParseHostPort(const std::string& text, int default_port, std::string* host, int* port,
                   std::string* error) {
  assert(host != nullptr && port != nullptr && error != nullptr);
  std::string host_part;
  std::string port_part;
  bool has_port = false;
  if (!text.empty() && text[0] == '[') {
    const size_t close = text.find(']');
    if (close == std::string::npos) {
      *error = "'" + text + "': missing ']' after the IPv6 address (expected [ADDRESS]:PORT)";
      return false;
    }
    host_part = text.substr(1, close - 1);
    const std::string rest = text.substr(close + 1);
    if (!rest.empty()) {
      if (rest[0] != ':') {
        *error = "'" + text + "': expected ':PORT' after ']'";
        return false;
      }
      has_port = true;
      port_part = rest.substr(1);
    }
  } else {
    const size_t colon = text.rfind(':');
    if (colon != std::string::npos && text.find(':') != colon) {
      *error = "'" + text + "': an IPv6 address must be written in brackets ([ADDRESS]:PORT)";
      return false;
    }
    host_part = text.substr(0, colon);
    if (colon != std::string::npos) {
      has_port = true;
      port_part = text.substr(colon + 1);
    }
  }
  if (host_part.empty()) {
    *error = "'" + text + "': the host is empty (expected HOST:PORT, e.g. localhost:5555)";
    return false;
  }
  int value = default_port;
  if (has_port) {
    if (port_part.empty() || port_part.size() > 5 ||
        port_part.find_first_not_of("0123456789") != std::string::npos) {
      *error = "'" + text + "': the port '" + port_part +
               "' is not a number (expected HOST:PORT, e.g. localhost:5555)";
      return false;
    }
    value = std::stoi(port_part);
  }
  if (value < 1 || value > 65535) {
    *error = "'" + text + "': the port " + std::to_string(value) + " is not in 1..65535";
    return false;
  }
  *host = host_part;
  *port = value;
  return true;
}

double HeadingFromAmase(double degrees) {
  double radians = (90.0 - degrees) * kPi / 180.0;
  radians = std::remainder(radians, 2.0 * kPi);
  return radians <= -kPi ? radians + 2.0 * kPi : radians;
}

double HeadingToAmase(double radians) {
  double degrees = 90.0 - radians * 180.0 / kPi;
  degrees = std::fmod(degrees, 360.0);
  return degrees < 0.0 ? degrees + 360.0 : degrees;
}

const char* BridgeCommandKindName(BridgeCommandKind kind) {
  switch (kind) {
    case BridgeCommandKind::kFlight: return "flight";
    case BridgeCommandKind::kWaypoint: return "waypoint";
    case BridgeCommandKind::kLoiter: return "loiter";
  }
  return "?";
}

const char* BridgeTickTimingName(BridgeTickTiming timing) {
  switch (timing) {
    case BridgeTickTiming::kComplete: return "complete";
    case BridgeTickTiming::kNextInstant: return "next";
  }
  return "?";
}

const char* UncontrolledSourceName(UncontrolledSource source) {
  switch (source) {
    case UncontrolledSource::kAmase: return "amase";
    case UncontrolledSource::kScript: return "script";
    case UncontrolledSource::kAuto: return "auto";
  }
  return "?";
}

const char* BridgeStopName(BridgeStop stop) {
  switch (stop) {
    case BridgeStop::kNone: return "none";
    case BridgeStop::kScenarioEnd: return "scenario end";
    case BridgeStop::kSessionStopped: return "session stopped";
    case BridgeStop::kMaxTicks: return "tick limit";
    case BridgeStop::kConnectFailed: return "connection failed";
    case BridgeStop::kNoAnswer: return "no answer";
    case BridgeStop::kConnectionClosed: return "connection closed";
    case BridgeStop::kIdleTimeout: return "idle timeout";
    case BridgeStop::kLogFailed: return "log failed";
    case BridgeStop::kScenarioMismatch: return "scenario mismatch";
    case BridgeStop::kInterrupted: return "interrupted";
  }
  return "?";
}

bool BridgeOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& message) {
    if (error) *error = message;
    return false;
  };
  if (host.empty()) return fail("the host is empty");
  if (port < 1 || port > 65535) return fail("the port must be in 1..65535");
  if (!std::isfinite(frame.origin_latitude) || std::fabs(frame.origin_latitude) > 80.0)
    return fail("the origin latitude must be within +-80 degrees");
  if (!std::isfinite(frame.origin_longitude) || std::fabs(frame.origin_longitude) > 180.0)
    return fail("the origin longitude must be within +-180 degrees");
  if (!std::isfinite(frame.scale) || frame.scale <= 0.0)
    return fail("the scale must be a positive number");
  if (!std::isfinite(rate) || rate <= 0.0 || rate > 100.0)
    return fail("the rate must be in (0, 100] ticks per second");
  if (!std::isfinite(altitude)) return fail("the altitude must be finite");
  if (!std::isfinite(speed) || speed <= 0.0) return fail("the speed must be positive");
  if (!std::isfinite(loiter_radius) || loiter_radius <= 0.0)
    return fail("the loiter radius must be positive");
  if (!std::isfinite(resend_distance) || resend_distance < 0.0)
    return fail("the resend distance must be >= 0");
  if (!std::isfinite(resend_period) || resend_period < 0.0)
    return fail("the resend period must be >= 0");
  if (!std::isfinite(min_command_interval) || min_command_interval <= 0.0)
    return fail("the minimum command interval must be positive");
  if (max_ticks < 0) return fail("the tick limit must be >= 0");
  if (!std::isfinite(idle_timeout) || idle_timeout < 0.0)
    return fail("the idle timeout must be >= 0");
  if (!std::isfinite(duration) || duration <= 0.0)
    return fail("the scenario duration must be positive");
  if (!std::isfinite(wait) || wait < 0.0) return fail("the wait must be >= 0 seconds");
  if (!std::isfinite(answer_timeout) || answer_timeout <= 0.0)
    return fail("the answer timeout must be positive");
  if (!std::isfinite(mismatch_distance) || mismatch_distance <= 0.0)
    return fail("the mismatch distance must be positive");
  if (!std::isfinite(stall_timeout) || stall_timeout <= 0.0)
    return fail("the stall timeout must be positive");
  if (max_frame_size < 1024 || max_frame_size > (size_t{64} << 20))
    return fail("the frame size limit must be in 1 KiB..64 MiB");
  return true;
}

double MaxAmaseSpeed(const sim::SimulationConfig& config, const BridgeOptions& options) {
  double speed = 2.0 * options.speed;
  for (const sim::VehicleSpec& v : config.vehicles) {
    double own = v.speed;
    if (v.controlled) own = std::max(own, v.model.max_speed);
    if (v.route) own = std::max(own, v.route->speed);
    speed = std::max(speed, own * options.frame.scale);
  }
  return speed;
}

bool BridgeStall::operator==(const BridgeStall& other) const {
  return time == other.time && still_seconds == other.still_seconds &&
         ahead_seconds == other.ahead_seconds;
}

std::ostream& operator<<(std::ostream& os, const BridgeStall& stall) {
  os << "stall at t = " << FormatSeconds(stall.time) << " s";
  if (stall.still_seconds > 0.0)
    os << ": no new state for " << FormatSeconds(stall.still_seconds) << " s of wall time";
  if (stall.ahead_seconds > 0.0) {
    os << (stall.still_seconds > 0.0 ? ", then" : ":") << " AMASE's clock "
       << FormatSeconds(stall.ahead_seconds) << " s ahead of the wall clock";
  }
  return os;
}

int BridgeSummary::ExitStatus() const {
  switch (stop) {
    case BridgeStop::kScenarioEnd:
    case BridgeStop::kSessionStopped:
    case BridgeStop::kMaxTicks:
      return stalls.empty() || allow_stalls ? 0 : 4;
    case BridgeStop::kNone:
    case BridgeStop::kConnectFailed:
    case BridgeStop::kNoAnswer:
    case BridgeStop::kConnectionClosed:
    case BridgeStop::kIdleTimeout:
    case BridgeStop::kLogFailed:
      return 1;
    case BridgeStop::kScenarioMismatch:
      return 3;
    case BridgeStop::kInterrupted:
      return 130;
  }
  return 1;
}

std::string BridgeSummaryJson(const BridgeSummary& summary) {
  nlohmann::ordered_json stalls = nlohmann::ordered_json::array();
  // Rounded to milliseconds: wall-clock figures, not for comparing bytes.
  auto ms = [](double seconds) { return std::round(seconds * 1000.0) / 1000.0; };
  for (const BridgeStall& stall : summary.stalls)
    stalls.push_back({{"time", ms(stall.time)},
                      {"still_seconds", ms(stall.still_seconds)},
                      {"ahead_seconds", ms(stall.ahead_seconds)}});
  const bool ended = summary.stop != BridgeStop::kNone;
  nlohmann::ordered_json doc = {{"stop", ended ? BridgeStopName(summary.stop) : "running"},
                        {"exit_status", nullptr},
                        {"ticks", summary.ticks},
                        {"commands", summary.commands.size()},
                        {"states", summary.states},
                        {"invalid", summary.invalid},
                        {"stalls", summary.stalls.size()},
                        {"stall_list", stalls},
                        {"allow_stalls", summary.allow_stalls}};
  if (ended) doc["exit_status"] = summary.ExitStatus();
  return doc.dump();
}

std::string CommandToJson(const SentCommand& command) {
  std::ostringstream lmcp;
  lmcp << command.message;
  const nlohmann::json doc = {{"vehicle", command.vehicle},
                              {"amase_id", command.amase_id},
                              {"command_id", command.command_id},
                              {"tick", command.tick},
                              {"time", command.time},
                              {"type", command.message.object.TypeName()},
                              {"goal", {command.goal.x, command.goal.y}},
                              {"lmcp", lmcp.str()}};
  return doc.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

// ------------------------------------------------------------------ bridge --

struct Bridge::Impl {
  // What AMASE last said about one vehicle.
  struct Observed {
    bool seen = false;
    Vec2 position;
    double heading = 0.0;
    double speed = 0.0;
    std::optional<Location3D> location;  // For the commanded altitude.
    double time = 0.0;                   // AMASE time of the state.
  };
  // The rate limiter's memory of one controlled vehicle.
  struct LastCommand {
    bool sent = false;
    double time = 0.0;
    Vec2 goal;
  };

  Impl(const sim::SimulationConfig& c, const BridgeOptions& o)
      : config(c), options(o), controller(c), held(c),
        script(std::make_unique<sim::KinematicWorld>(c)),
        reach_speed(MaxAmaseSpeed(c, o)) {
    summary.allow_stalls = o.allow_stalls;
    const std::vector<AmaseEntity> entities = AmaseEntities(SimulationScenario(c));
    for (const AmaseEntity& e : entities) {
      by_amase_id[e.id] = e.name;
      amase_id[e.name] = e.id;
      exported[e.name] = e;
    }
  }

  void Say(const std::string& line) {
    if (options.messages != nullptr) *options.messages << line << "\n" << std::flush;
  }

  void Stop(BridgeStop why, const std::string& message) {
    stop = why;
    summary.stop = why;
    summary.message = message;
  }

  void FailLog(const std::string& why) {
    log_ok = false;
    Stop(BridgeStop::kLogFailed, why);
  }

  // Opens the log (and creates its directory) at the first tick, so that a
  // run that never ticks leaves nothing behind.  False once it failed.
  bool EnsureLog() {
    if (!log_ok) return false;
    if (options.log_path.empty() || log.is_open()) return true;
    const std::filesystem::path parent = std::filesystem::path(options.log_path).parent_path();
    std::error_code code;
    if (!parent.empty()) std::filesystem::create_directories(parent, code);
    if (code) {
      FailLog("cannot create " + parent.string() + ": " + code.message());
      return false;
    }
    log.open(options.log_path, std::ios::binary | std::ios::trunc);
    if (!log) {
      FailLog("cannot write " + options.log_path);
      return false;
    }
    return true;
  }

  // The time a message carries, if it carries one.
  static std::optional<double> TimeOf(const Message& message) {
    const Object& o = message.object;
    if (o.type == kSessionStatusType) {
      if (const auto s = As<SessionStatus>(o)) return s->scenario_time / 1000.0;
    } else if (o.type == kAirVehicleStateType) {
      if (const auto s = As<AirVehicleState>(o)) return s->time / 1000.0;
    } else if (o.type == kEntityStateType) {
      if (const auto s = As<EntityState>(o)) return s->time / 1000.0;
    }
    return std::nullopt;
  }

  bool TimeInRange(double t) const {
    return t >= 0.0 && t <= options.duration + kMaxLateSeconds;
  }

  static bool StateInRange(const EntityState& state) {
    const Location3D& l = *state.location;
    return std::isfinite(l.latitude) && std::fabs(l.latitude) <= 90.0 &&
           std::isfinite(l.longitude) && std::fabs(l.longitude) <= 180.0 &&
           std::isfinite(l.altitude) && std::isfinite(state.heading) &&
           std::isfinite(state.groundspeed) && std::fabs(state.groundspeed) <= 1000.0;
  }

  bool TickDue() const {
    return have_time && any_state && stop == BridgeStop::kNone &&
           now >= next_tick - kTimeEpsilon;
  }

  // Every vehicle that reported in the previous instant has reported in
  // this one (false in the first instant: nothing to compare with).
  bool InstantComplete() const {
    if (expected_ids.empty()) return false;
    for (int64_t id : expected_ids)
      if (!instant_ids.count(id)) return false;
    return true;
  }

  bool Ended() const { return now >= options.duration - kTimeEpsilon; }

  void Handle(const Message& message, std::vector<Message>* commands) {
    if (stop != BridgeStop::kNone) return;
    ++summary.messages;
    const std::optional<double> t = TimeOf(message);
    if (t && !TimeInRange(*t)) return Invalid();
    if (t && have_time && *t > now + kTimeEpsilon) {
      // The instant `now` is complete: stop on a mismatch, else tick.
      CheckMissing();
      if (mismatch_count > 0) return Stop(BridgeStop::kScenarioMismatch, MismatchMessage());
      if (TickDue()) Tick(commands);
    }
    if (stop != BridgeStop::kNone) return;
    if (t && (!have_time || *t > now + kTimeEpsilon)) {
      // A new instant: the vehicles of the one before are what it waits for.
      if (!instant_ids.empty()) expected_ids = std::move(instant_ids);
      instant_ids.clear();
      instant_began_with_status = message.object.type == kSessionStatusType;
      instant_counted = false;
      NewInstant(*t);
    }
    if (t && (!have_time || *t > now)) {
      now = *t;
      have_time = true;
      summary.time = now;
    }
    // The scenario's duration reached: every tick before it has run.
    if (t && Ended()) return Stop(BridgeStop::kScenarioEnd, ScenarioEndMessage());
    const Object& o = message.object;
    if (o.type == kSessionStatusType) {
      const std::optional<SessionStatus> status = As<SessionStatus>(o);
      if (!status) return Ignore();
      Answered();
      SetMultiple(status->real_time_multiple);
      if (status->state == SimulationStatusType::kRunning) {
        if (!running) Say("AMASE session running at t = " + FormatSeconds(now) + " s");
        running = true;
      } else if ((status->state == SimulationStatusType::kStopped ||
                  status->state == SimulationStatusType::kReset) &&
                 (running || summary.ticks > 0)) {
        if (status->state == SimulationStatusType::kStopped &&
            now >= options.duration - kEndTolerance) {
          return Stop(BridgeStop::kScenarioEnd, ScenarioEndMessage());
        }
        Stop(BridgeStop::kSessionStopped,
             std::string("AMASE ") +
                 (status->state == SimulationStatusType::kReset ? "reset" : "stopped") +
                 " the session at t = " + FormatSeconds(now) + " s");
      }
      return;
    }
    if (o.type == kAirVehicleStateType || o.type == kEntityStateType) {
      const bool air = o.type == kAirVehicleStateType;
      const std::optional<EntityState> state =
          air ? std::optional<EntityState>(As<AirVehicleState>(o)) : As<EntityState>(o);
      if (!state) return Ignore();
      Observe(*state, air);
      // kComplete: the last state this instant waited for ticks at once.
      if (options.tick == BridgeTickTiming::kComplete && InstantComplete() && TickDue())
        Tick(commands);
      return;
    }
    if (o.type == kAirVehicleConfigurationType || o.type == kEntityConfigurationType) {
      EntityConfiguration configuration;
      std::string error;
      bool ok = false;
      if (o.type == kAirVehicleConfigurationType) {
        AirVehicleConfiguration air;
        ok = FromObject(o, &air, &error);
        configuration = air;
      } else {
        ok = FromObject(o, &configuration, &error);
      }
      if (!ok) return Ignore();
      const auto it = by_amase_id.find(configuration.id);
      if (it != by_amase_id.end() && !configuration.label.empty() &&
          configuration.label != it->second) {
        Mismatch("AMASE vehicle " + std::to_string(configuration.id) + " is labelled '" +
                 configuration.label + "', but vehicle " + std::to_string(configuration.id) +
                 " of the export is " + it->second);
      }
      return;
    }
    Ignore();
  }

  void Ignore() { ++summary.ignored; }
  void Invalid() { ++summary.invalid; }

  // AMASE's first SessionStatus or vehicle state: only now is it connected.
  void Answered() {
    if (answered) return;
    answered = true;
    summary.connected = true;
    if (!peer.empty()) Say("connected to AMASE at " + peer);
  }

  // Records evidence that AMASE runs another scenario; the next tick stops.
  void Mismatch(const std::string& what) {
    if (++mismatch_count <= kMaxWarnings) summary.mismatches.push_back(what);
  }

  std::string MismatchMessage() const {
    std::string text = "AMASE runs another scenario than " + config.file + " (" +
                       (summary.ticks == 0 ? "no command was sent"
                                           : "stopped at t = " + FormatSeconds(now) + " s") +
                       "): ";
    for (size_t i = 0; i < summary.mismatches.size(); ++i)
      text += (i > 0 ? "; " : "") + summary.mismatches[i];
    if (mismatch_count > kMaxWarnings)
      text += "; and " + std::to_string(mismatch_count - kMaxWarnings) + " more";
    return text + ".  Start AMASE with the scenario `mtmr amase export " + config.file +
           "` writes, with the same --lat, --lon and --scale as this run";
  }

  std::string ScenarioEndMessage() const {
    return "the scenario's end was reached at t = " + FormatSeconds(now) + " s (duration " +
           FormatSeconds(options.duration) + " s)";
  }

  // A vehicle state: checked against the export (ids, kinds, positions),
  // then kept as the vehicle's latest.
  void Observe(const EntityState& state, bool air) {
    if (!state.location) return Ignore();
    if (!StateInRange(state)) return Invalid();
    Answered();
    if (!instant_counted) {
      // The first state of this instant: instants without any (a status
      // before Play) do not count for CheckMissing.
      instant_counted = true;
      if (instant_index == 0) first_instant_whole = instant_began_with_status;
      ++instant_index;
    }
    const auto it = by_amase_id.find(state.id);
    if (it == by_amase_id.end()) {
      if (unknown_ids.insert(state.id).second) {
        Mismatch("AMASE reports vehicle " + std::to_string(state.id) + ", for which " +
                 config.file + " has no vehicle (its AMASE ids are 1.." +
                 std::to_string(by_amase_id.size()) + ")");
      }
      return Ignore();
    }
    const AmaseEntity& expected = exported.at(it->second);
    reported.insert(it->second);
    const std::string who = "AMASE vehicle " + std::to_string(state.id) + " (" + it->second + ")";
    if (air != expected.controlled) {
      if (wrong_kind_ids.insert(state.id).second) {
        Mismatch(who + " is reported as " +
                 (air ? "an air vehicle (AirVehicleState)" : "an entity (EntityState)") +
                 ", but the export makes it " +
                 (expected.controlled ? "an air vehicle" : "an entity"));
      }
      return Ignore();
    }
    const Vec2 position = options.frame.FromGeo({state.location->latitude,
                                                 state.location->longitude});
    Observed& v = observed[it->second];
    if (!v.seen) {
      if (!CheckFirstState(it->second, who, position)) return Ignore();
      Say("AMASE vehicle " + std::to_string(state.id) + " is " + it->second);
    } else {
      // A jump farther than the vehicle can fly is not a position: skipped.
      const double jump = Norm(position - v.position) * options.frame.scale;
      if (jump > options.mismatch_distance + reach_speed * std::max(0.0, now - v.time))
        return Invalid();
    }
    if (!expected.controlled) velocities.ObserveOne(it->second, now, position);
    v.seen = true;
    v.time = now;
    v.position = position;
    v.heading = HeadingFromAmase(state.heading);
    v.speed = state.groundspeed / options.frame.scale;
    v.location = state.location;
    any_state = true;
    instant_ids.insert(state.id);
    ++summary.states;
  }

  // The first state of `name` at `position`, time `now`, against the export
  // (BridgeOptions::mismatch_distance): false (and the evidence recorded)
  // when it shows another scenario.
  bool CheckFirstState(const std::string& name, const std::string& who, Vec2 position) {
    if (!options.check_scenario) return true;
    const sim::VehicleSpec& spec = config.vehicles[config.FindVehicle(name)];
    if (!spec.controlled && now < spec.appear_time - kAppearSlack) {
      Mismatch(who + " is first reported at t = " + FormatSeconds(now) +
               " s, but the export creates it at t = " + FormatSeconds(spec.appear_time) + " s");
      return false;
    }
    double moved = 0.0;
    const Vec2 expected = ExpectedPosition(spec, now, &moved);
    const double distance = Norm(position - expected) * options.frame.scale;
    // An aircraft exported at another speed than its cruise speed may change
    // speed on the way (the capture's aircraft 3 goes from 40 to 50 m/s):
    // up to the difference, all along.
    const double cruise = spec.model.kind == sim::VehicleKind::kAmase
                              ? spec.model.nominal_speed
                              : options.speed / options.frame.scale;
    const double speed_change = spec.controlled ? std::fabs(cruise - spec.speed) * now : 0.0;
    const double allowed = options.mismatch_distance +
                           (kMismatchDrift * moved + speed_change) * options.frame.scale;
    if (distance <= allowed) return true;
    Mismatch(who + " is first reported at t = " + FormatSeconds(now) + " s at " +
             FormatPoint(position) + " m, " + FormatMetres(distance) +
             " AMASE m from where the export puts it then, " + FormatPoint(expected) +
             " m (allowed: " + FormatMetres(options.mismatch_distance) + " m + 5 % of the " +
             FormatMetres(moved * options.frame.scale) + " m it has moved" +
             (speed_change > 0.0 ? " + " + FormatMetres(speed_change * options.frame.scale) +
                                       " m for its change to cruise speed"
                                 : std::string()) +
             ")");
    return false;
  }

  // Where the exported scenario puts `spec` at AMASE time `time`, before
  // anyone commands it (BridgeOptions::mismatch_distance), and how far it has
  // moved by then (*moved), scenario metres.
  Vec2 ExpectedPosition(const sim::VehicleSpec& spec, double time, double* moved) {
    if (spec.controlled) {
      *moved = spec.speed * time;
      return spec.start + *moved * Vec2{std::cos(spec.heading), std::sin(spec.heading)};
    }
    *moved = spec.route ? spec.route->speed * std::max(0.0, time - spec.appear_time) : 0.0;
    const sim::WorldState scripted = Script(time);
    const sim::EntityState* e = scripted.Find(spec.id);
    return e != nullptr ? e->position : InitialPosition(spec);
  }

  // At the end of instant `now` (or its tick): an exported vehicle that AMASE
  // should have reported by now and has not is another scenario's sign.  A
  // vehicle the export has from time 0 must be in the first instant with a
  // vehicle state (the second when the bridge joined the first one after its
  // SessionStatus); one it creates at A > 0 by the first instant at
  // A + kAppearSlack.
  void CheckMissing() {
    if (!options.check_scenario || instant_index == 0) return;
    for (const auto& [amase, name] : by_amase_id) {
      if (reported.count(name) || missing.count(name)) continue;
      const sim::VehicleSpec& spec = config.vehicles[config.FindVehicle(name)];
      const double appear = spec.controlled ? 0.0 : spec.appear_time;
      const bool due = appear <= 0.0 ? instant_index >= (first_instant_whole ? 1 : 2)
                                     : now >= appear + kAppearSlack - kTimeEpsilon;
      if (!due) continue;
      missing.insert(name);
      Mismatch("AMASE vehicle " + std::to_string(amase) + " (" + name +
               ") is not reported by t = " + FormatSeconds(now) + " s, though the export " +
               (appear <= 0.0 ? "has it from the start"
                              : "creates it at t = " + FormatSeconds(appear) + " s"));
    }
  }

  // ------------------------------------------------------------ stalls --

  void SetMultiple(float multiple) {
    const double m = std::isfinite(multiple) && multiple > 0.0f ? multiple : 1.0;
    if (m != real_time_multiple) have_lead = false;  // Measured afresh.
    real_time_multiple = m;
  }

  double StillLimit() const { return options.stall_timeout / std::min(1.0, real_time_multiple); }

  // A new instant at AMASE time t, read at wall time `wall` (if known).
  void NewInstant(double t) {
    if (!have_wall) return;
    new_instant_read = true;
    if (still) {
      still = false;
      stalls_closed_at = t;
      summary.stalls[still_index].still_seconds = wall - still_reference;
      Say("AMASE resumed at t = " + FormatSeconds(t) + " s after " +
          FormatSeconds(wall - still_reference) + " s of wall time without a new state");
    }
    const double lead = t - real_time_multiple * wall;
    if (!have_lead) {
      have_lead = true;
      min_lead = lead;
      anchor_time = t;
    } else if (ahead) {
      const double ds = t - last_instant_time;
      const double dw = wall - last_instant_wall;
      if (ds < 2.0 * real_time_multiple * dw) {
        ahead = false;
        Say("AMASE's clock is back in step with the wall clock at t = " + FormatSeconds(t) +
            " s, after running " + FormatSeconds(summary.stalls[ahead_index].ahead_seconds) +
            " s ahead of it");
        min_lead = lead;
        anchor_time = t;
      } else {
        summary.stalls[ahead_index].ahead_seconds =
            std::max(summary.stalls[ahead_index].ahead_seconds, lead - min_lead);
      }
    } else if (lead < min_lead) {
      min_lead = lead;
      anchor_time = t;
    } else if (lead - min_lead > options.stall_timeout) {
      ahead = true;
      // A catch-up from the instant that ended a stand-still is that stall.
      const bool same = !summary.stalls.empty() && summary.stalls.back().still_seconds > 0.0 &&
                        stalls_closed_at == anchor_time;
      if (!same) summary.stalls.push_back(BridgeStall{anchor_time, 0.0, 0.0});
      ahead_index = summary.stalls.size() - 1;
      summary.stalls[ahead_index].ahead_seconds = lead - min_lead;
      Say(std::string(same ? "AMASE is catching up (the same stall)"
                           : "warning: AMASE stalled") +
          ": its clock ran " + FormatSeconds(lead - min_lead) + " s ahead of the wall clock (x" +
          FormatSeconds(real_time_multiple) + ") from t = " + FormatSeconds(anchor_time) +
          " s to t = " + FormatSeconds(t) +
          " s: its vehicles flew on before this bridge's commands for those instants reached "
          "them");
    }
    last_instant_time = t;
    last_instant_wall = wall;
  }

  void SetWallTime(double seconds) {
    wall = seconds;
    have_wall = true;
  }

  // At wall time `seconds`: has AMASE stood still for too long?  The
  // silence counts from the end of the handling of the last batch of
  // messages with a new instant, so that the bridge's own ticks never count.
  void CheckStall(double seconds) {
    SetWallTime(seconds);
    if (new_instant_read) {
      new_instant_read = false;
      still_reference = seconds;
      return;
    }
    if (!answered || !have_time || stop != BridgeStop::kNone) return;
    if (still_reference < 0.0) return;  // No instant read with a wall time yet.
    const double silent = wall - still_reference;
    if (still) {
      summary.stalls[still_index].still_seconds = silent;
      return;
    }
    if (silent <= StillLimit()) return;
    still = true;
    summary.stalls.push_back(BridgeStall{now, silent, 0.0});
    still_index = summary.stalls.size() - 1;
    Say("warning: AMASE stalled at t = " + FormatSeconds(now) + " s: no new state for " +
        FormatSeconds(silent) + " s of wall time (--stall-timeout " +
        FormatSeconds(options.stall_timeout) + ")");
  }

  // The scripted uncontrolled vehicles at AMASE time `time`.
  sim::WorldState Script(double time) {
    if (time < script_time - kTimeEpsilon) {
      script = std::make_unique<sim::KinematicWorld>(config);
      script_time = 0.0;
    }
    if (time > script_time + kTimeEpsilon) {
      script->Advance({}, time - script_time);
      script_time = time;
    }
    return script->State();
  }

  sim::WorldState Observation() {
    sim::WorldState world;
    world.time = now;
    std::optional<sim::WorldState> scripted;
    for (const sim::VehicleSpec& spec : config.vehicles) {
      const Observed& v = observed[spec.id];
      const bool use_amase =
          spec.controlled || options.uncontrolled == UncontrolledSource::kAmase ||
          (options.uncontrolled == UncontrolledSource::kAuto && v.seen);
      if (spec.controlled && !v.seen) {
        // Not reported yet: planned for at its start (the Controller needs
        // every controlled vehicle), and not commanded.
        sim::EntityState e;
        e.id = spec.id;
        e.position = spec.start;
        e.heading = spec.heading;
        e.speed = spec.speed;
        world.entities.push_back(e);
        continue;
      }
      if (use_amase) {
        if (!v.seen) continue;  // Absent.
        sim::EntityState e;
        e.id = spec.id;
        e.position = v.position;
        e.heading = v.heading;
        e.speed = v.speed;
        if (!spec.controlled && velocities.Known(spec.id)) {
          // AMASE's Groundspeed of a ground entity is 0: from its positions.
          const Vec2 velocity = velocities.Velocity(spec.id);
          e.speed = Norm(velocity);
          if (e.speed > 1e-9) e.heading = std::atan2(velocity.y, velocity.x);
        }
        world.entities.push_back(e);
        continue;
      }
      if (!scripted) scripted = Script(now);
      for (const sim::EntityState& e : scripted->entities)
        if (e.id == spec.id) world.entities.push_back(e);
    }
    return world;
  }

  Message MakeCommand(int64_t vehicle_id, int64_t command_id, Vec2 goal,
                      const Observed& v) const {
    const GeoPoint g = options.frame.ToGeo(goal);
    Location3D location;
    location.latitude = g.latitude;
    location.longitude = g.longitude;
    location.altitude = static_cast<float>(options.altitude);
    location.altitude_type = AltitudeType::kMsl;
    if (v.location) {
      location.altitude = v.location->altitude;
      location.altitude_type = v.location->altitude_type;
    }
    if (options.command != BridgeCommandKind::kLoiter) {
      MissionCommand command;
      command.command_id = command_id;
      command.vehicle_id = vehicle_id;
      command.status = CommandStatusType::kApproved;
      Waypoint waypoint;
      static_cast<Location3D&>(waypoint) = location;
      waypoint.number = 1;
      waypoint.next_waypoint = 1;  // Loops on itself: the vehicle circles it.
      waypoint.speed = static_cast<float>(options.speed);
      waypoint.speed_type = SpeedType::kAirspeed;
      waypoint.turn_type = TurnType::kTurnShort;
      command.waypoint_list.push_back(waypoint);
      command.first_waypoint = 1;
      return MakeMessage(ToObject(command));
    }
    LoiterAction loiter;
    loiter.loiter_type = LoiterType::kCircular;
    loiter.radius = static_cast<float>(options.loiter_radius);
    loiter.direction = LoiterDirection::kVehicleDefault;
    loiter.duration = -1;  // Perpetual orbit.
    loiter.airspeed = static_cast<float>(options.speed);
    loiter.location = location;
    VehicleActionCommand command;
    command.command_id = command_id;
    command.vehicle_id = vehicle_id;
    command.status = CommandStatusType::kApproved;
    command.vehicle_action_list.push_back(ToObject(loiter));
    return MakeMessage(ToObject(command));
  }

  // VehicleActionCommand with a FlightDirectorAction: hold this heading
  // and airspeed (AMASE's FlightDirector module) at the vehicle's altitude.
  Message MakeFlightCommand(int64_t vehicle_id, int64_t command_id,
                            const sim::FlightCommand& flight, const Observed& v) const {
    Object action = Object::Make(lmcp::FindStructByName("FlightDirectorAction"));
    action.SetReal("Speed", flight.speed * options.frame.scale);
    action.SetInt("SpeedType", static_cast<int64_t>(SpeedType::kAirspeed));
    action.SetReal("Heading", HeadingToAmase(flight.heading));
    action.SetReal("Altitude", v.location ? v.location->altitude : options.altitude);
    action.SetInt("AltitudeType", static_cast<int64_t>(v.location ? v.location->altitude_type
                                                                  : AltitudeType::kMsl));
    action.SetReal("ClimbRate", 0.0);
    VehicleActionCommand command;
    command.command_id = command_id;
    command.vehicle_id = vehicle_id;
    command.status = CommandStatusType::kApproved;
    command.vehicle_action_list.push_back(std::move(action));
    return MakeMessage(ToObject(command));
  }

  bool ShouldSend(const LastCommand& last, Vec2 goal) const {
    if (!last.sent) return true;
    const double elapsed = now - last.time;
    if (elapsed < options.min_command_interval - kTimeEpsilon) return false;
    if (Norm(goal - last.goal) > options.resend_distance) return true;
    return options.resend_period > 0.0 && elapsed >= options.resend_period - kTimeEpsilon;
  }

  // One controller tick at `now`; `commands` null = log only.  A recorded
  // mismatch stops the bridge instead, before anything is commanded.
  void Tick(std::vector<Message>* commands) {
    CheckMissing();
    if (mismatch_count > 0) return Stop(BridgeStop::kScenarioMismatch, MismatchMessage());
    if (!EnsureLog()) return;
    const sim::WorldState world = Observation();
    const sim::TickRecord& record = controller.Step(world);
    ++summary.ticks;
    summary.goals = record.goals;
    if (summary.ticks == 1) Say("first tick at t = " + FormatSeconds(now) + " s");
    for (const std::string& event : record.events)
      Say("t = " + FormatSeconds(now) + " s: " + event);
    held.Add(record);
    if (!options.summary_path.empty()) WriteSummary();
    // The next grid point after `now`.
    next_tick = (std::floor(now * options.rate + kTimeEpsilon) + 1.0) / options.rate;
    const size_t first_command = summary.commands.size();
    if (commands != nullptr) {
      for (const sim::VehicleSpec& spec : config.vehicles) {
        if (!spec.controlled) continue;
        const auto goal = record.goals.find(spec.id);
        const Observed& v = observed[spec.id];
        if (goal == record.goals.end() || !v.seen) continue;  // AMASE does not know it.
        LastCommand& last = last_command[spec.id];
        // Orbit motion: the controller's heading and airspeed, every tick
        // (the simulation's world flies them the same way); else the goal,
        // rate-limited.
        const auto flight = record.commands.find(spec.id);
        const bool fly =
            options.command == BridgeCommandKind::kFlight && flight != record.commands.end();
        if (!fly && !ShouldSend(last, goal->second)) continue;
        last.sent = true;
        last.time = now;
        last.goal = goal->second;
        SentCommand sent;
        sent.tick = record.tick;
        sent.time = now;
        sent.vehicle = spec.id;
        sent.amase_id = amase_id.at(spec.id);
        sent.command_id = next_command_id++;
        sent.goal = goal->second;
        sent.message = fly ? MakeFlightCommand(sent.amase_id, sent.command_id, flight->second, v)
                           : MakeCommand(sent.amase_id, sent.command_id, sent.goal, v);
        commands->push_back(sent.message);
        summary.commands.push_back(std::move(sent));
      }
    }
    WriteLogLine(record, first_command);
    if (!log_ok) return;
    if (options.max_ticks > 0 && summary.ticks >= options.max_ticks) {
      Stop(BridgeStop::kMaxTicks,
           "stopped after " + std::to_string(summary.ticks) + " ticks (the limit)");
    }
  }

  // summary.json (sim::SummaryJson) of the ticks so far, rewritten after
  // every tick through a temporary file, so it is whole whenever the run ends.
  void WriteSummary() {
    // sim::SummaryJson's "tasks" first, as `mtmr simulate` writes it.
    nlohmann::ordered_json doc = nlohmann::ordered_json::parse(sim::SummaryJson(held.summary()));
    doc["bridge"] = nlohmann::ordered_json::parse(BridgeSummaryJson(summary));
    std::string error;
    if (!internal::WriteFileAtomically(options.summary_path, doc.dump() + "\n", &error))
      FailLog(error);
  }

  // The tick's line: sim::TickToJson plus "commands", the commands of this
  // tick from summary.commands[first_command] on.
  void WriteLogLine(const sim::TickRecord& record, size_t first_command) {
    if (!log.is_open() || !log_ok) return;
    nlohmann::json line = nlohmann::json::parse(sim::TickToJson(record));
    nlohmann::json sent = nlohmann::json::array();
    for (size_t i = first_command; i < summary.commands.size(); ++i)
      sent.push_back(nlohmann::json::parse(CommandToJson(summary.commands[i])));
    line["commands"] = sent;
    log << line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
    log.flush();
    if (!log) FailLog("cannot write " + options.log_path);
  }

  const sim::SimulationConfig& config;
  BridgeOptions options;
  sim::Controller controller;
  sim::HeldCounter held;
  std::unique_ptr<sim::KinematicWorld> script;
  double script_time = 0.0;
  std::map<int64_t, std::string> by_amase_id;
  std::map<std::string, int64_t> amase_id;
  std::map<std::string, Observed> observed;
  std::map<std::string, LastCommand> last_command;
  std::map<std::string, AmaseEntity> exported;  // By simulation id.
  double reach_speed;                           // MaxAmaseSpeed, AMASE m/s.
  std::set<int64_t> instant_ids;   // AMASE ids with a state in the instant `now`
  std::set<int64_t> expected_ids;  // ... and in the instant before
  std::set<int64_t> unknown_ids;
  std::set<int64_t> wrong_kind_ids;
  int mismatch_count = 0;
  std::set<std::string> reported;  // Vehicles with a state, valid or not.
  std::set<std::string> missing;   // Reported missing (CheckMissing).
  int instant_index = 0;  // Instants with a vehicle state so far (1 = the first).
  bool instant_began_with_status = false;  // The current instant did.
  bool instant_counted = false;            // It has a state: in instant_index.
  bool first_instant_whole = false;        // The first with a state began with its status.
  sim::VelocityEstimator velocities;  // Of the uncontrolled vehicles.
  // Stalls (BridgeOptions::stall_timeout).  Wall seconds from SetWallTime.
  bool have_wall = false;
  double wall = 0.0;
  double real_time_multiple = 1.0;
  double last_instant_time = 0.0;
  double last_instant_wall = 0.0;
  bool new_instant_read = false;    // Since the last CheckStall.
  double still_reference = -1.0;    // Wall time silences count from; < 0: none.
  bool still = false;               // No new instant for StillLimit().
  size_t still_index = 0;           // Its summary.stalls entry.
  double stalls_closed_at = -1.0;   // AMASE time of the instant that ended it.
  bool have_lead = false;           // min_lead is set.
  double min_lead = 0.0;            // Smallest AMASE time - m x wall time.
  double anchor_time = 0.0;         // The AMASE time where it was.
  bool ahead = false;               // Running ahead of the wall clock.
  size_t ahead_index = 0;
  std::ofstream log;
  bool log_ok = true;
  bool answered = false;
  std::string peer;  // "HOST:PORT" once connected (Bridge::SetPeer).
  bool have_time = false;
  bool any_state = false;
  bool running = false;
  double now = 0.0;
  double next_tick = -std::numeric_limits<double>::infinity();
  int64_t next_command_id = 1;
  BridgeStop stop = BridgeStop::kNone;
  BridgeSummary summary;
};

Bridge::Bridge(const sim::SimulationConfig& config, const BridgeOptions& options) {
  std::string error;
  assert(options.IsValid(&error));
  impl_ = std::make_unique<Impl>(config, options);
}
Bridge::~Bridge() = default;

void Bridge::Handle(const Message& message, std::vector<Message>* commands) {
  assert(commands != nullptr);
  impl_->Handle(message, commands);
}

void Bridge::CountBadFrame(const ReadResult& result) {
  FrameCounts& counts = impl_->summary.frames;
  switch (result.kind) {
    case ReadError::kGarbage: ++counts.garbage; return;
    case ReadError::kBadFrame: ++counts.bad_frames; return;
    case ReadError::kOversized: ++counts.oversized; return;
    case ReadError::kChecksum: ++counts.checksum; return;
    case ReadError::kUndecodable: ++counts.undecodable; return;
    case ReadError::kTruncated: ++counts.truncated; return;
    case ReadError::kNone: break;
  }
  assert(false && "CountBadFrame of a message");
}

void Bridge::Finish() {
  if (impl_->stop != BridgeStop::kNone) return;
  impl_->CheckMissing();
  if (impl_->mismatch_count > 0) {
    impl_->Stop(BridgeStop::kScenarioMismatch, impl_->MismatchMessage());
  } else if (impl_->TickDue()) {
    impl_->Tick(nullptr);
  }
}

void Bridge::SetWallTime(double seconds) { impl_->SetWallTime(seconds); }
void Bridge::CheckStall(double seconds) { impl_->CheckStall(seconds); }
void Bridge::WriteSummary() {
  if (impl_->summary.ran() && !impl_->options.summary_path.empty() && impl_->log_ok)
    impl_->WriteSummary();
}

bool Bridge::answered() const { return impl_->answered; }
void Bridge::SetPeer(const std::string& where) { impl_->peer = where; }

BridgeStop Bridge::stop() const { return impl_->stop; }

int64_t Bridge::AmaseId(const std::string& vehicle) const {
  const auto it = impl_->amase_id.find(vehicle);
  return it == impl_->amase_id.end() ? 0 : it->second;
}

const BridgeSummary& Bridge::summary() const { return impl_->summary; }
BridgeSummary* Bridge::mutable_summary() { return &impl_->summary; }
bool Bridge::log_ok() const { return impl_->log_ok; }

// ------------------------------------------------------------------ socket --

namespace {

using Clock = std::chrono::steady_clock;

Clock::time_point After(Clock::time_point from, double seconds) {
  return from + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

// One run of RunBridge: the connection attempts, then the message loop.
class Session {
 public:
  Session(const sim::SimulationConfig& config, const BridgeOptions& options,
          BridgeSummary* summary)
      : options_(options),
        summary_(summary),
        bridge_(config, options),
        where_(options.host + ":" + std::to_string(options.port)),
        wait_until_(After(Clock::now(), options.wait)) {
    bridge_.SetPeer(where_);
  }

  int Run() {
    while (true) {
      std::optional<LmcpConnection> amase = Connect();
      if (!amase && Interrupted())
        return Finish(BridgeStop::kInterrupted, "interrupted while connecting to " + where_);
      if (!amase) return Finish(BridgeStop::kConnectFailed, connect_error_);
      const Outcome outcome = Pump(&*amase);
      if (outcome == Outcome::kDone) return summary_->ExitStatus();
      Say(where_ + " closed the connection before AMASE answered; retrying");
      Sleep(0.5);
    }
  }

 private:
  enum class Outcome { kDone, kRetry };

  void Say(const std::string& line) {
    if (options_.messages != nullptr) *options_.messages << line << "\n" << std::flush;
  }
  bool Interrupted() const { return options_.stop != nullptr && options_.stop->load(); }
  bool Waiting() const { return Clock::now() < wait_until_; }

  void Sleep(double seconds) {
    const Clock::time_point until = After(Clock::now(), seconds);
    while (Clock::now() < until && !Interrupted())
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }

  // Fills *summary_ from the bridge; `why` applies unless the bridge stopped
  // by itself.  Returns the exit status.
  int Finish(BridgeStop why, const std::string& message) {
    BridgeSummary* final = bridge_.mutable_summary();
    if (final->stop == BridgeStop::kNone) {
      final->stop = why;
      final->message = message;
    }
    bridge_.WriteSummary();  // With the stop and the exit status.
    *summary_ = bridge_.summary();
    return summary_->ExitStatus();
  }

  double WallSeconds() const {
    return std::chrono::duration<double>(Clock::now() - started_).count();
  }

  // TCP connection, retried every 0.5 s while options.wait lasts.
  std::optional<LmcpConnection> Connect() {
    bool said = false;
    while (!Interrupted()) {
      Error error;
      std::optional<LmcpConnection> amase =
          LmcpConnection::Connect(options_.host, options_.port, &error, options_.max_frame_size);
      if (amase) {
        Say("TCP connection to " + where_ + " open; waiting for AMASE to answer");
        return amase;
      }
      if (!Waiting()) {
        connect_error_ = "cannot connect to AMASE at " + where_ + ": " + error.message +
                         (options_.wait > 0.0
                              ? " (retried for " + FormatSeconds(options_.wait) + " s)"
                              : " (is AMASE running?  --wait SECONDS retries until it is)");
        return std::nullopt;
      }
      if (!said) Say("waiting up to " + FormatSeconds(options_.wait) + " s for AMASE at " + where_);
      said = true;
      Sleep(0.5);
    }
    return std::nullopt;
  }

  // How the connection closing ends the run.
  int Closed(const std::string& how) {
    bridge_.Finish();  // The last instant's tick.
    const double t = bridge_.summary().time;
    if (t >= options_.duration - kEndTolerance) {
      return Finish(BridgeStop::kScenarioEnd,
                    "the scenario's end was reached: " + how + " at t = " + FormatSeconds(t) +
                        " s (duration " + FormatSeconds(options_.duration) + " s)");
    }
    return Finish(BridgeStop::kConnectionClosed,
                  how + " at t = " + FormatSeconds(t) + " s, before the scenario's end at " +
                      FormatSeconds(options_.duration) + " s" +
                      (bridge_.summary().ran() ? "" : " and before the first tick"));
  }

  // Before AMASE answered, a closed connection is retried while the wait lasts.
  Outcome NotAnswered(const std::string& what) {
    if (Waiting()) return Outcome::kRetry;
    Finish(BridgeStop::kNoAnswer, where_ + " " + what +
                                      " without sending a SessionStatus or vehicle state (is "
                                      "it AMASE, with its simulation started?)");
    return Outcome::kDone;
  }

  Outcome Pump(LmcpConnection* amase) {
    const Clock::time_point opened = Clock::now();
    const Clock::time_point answer_until =
        std::max(After(opened, options_.answer_timeout), wait_until_);
    Clock::time_point last_message = Clock::now();
    std::vector<ReadResult> results;
    std::vector<Message> commands;
    Error error;
    while (true) {
      if (Interrupted()) {
        Finish(BridgeStop::kInterrupted,
               "interrupted at t = " + FormatSeconds(bridge_.summary().time) + " s");
        return Outcome::kDone;
      }
      results.clear();
      if (!amase->Poll(100, &results, &error)) {
        if (!bridge_.answered())
          return NotAnswered("dropped the connection (" + error.message + ")");
        Closed("the connection to AMASE dropped (" + error.message + ")");
        return Outcome::kDone;
      }
      if (!results.empty()) last_message = Clock::now();
      bridge_.SetWallTime(WallSeconds());
      for (const ReadResult& result : results) {
        if (!result.ok()) {
          bridge_.CountBadFrame(result);
          if (bridge_.summary().frames.Total() <= kMaxWarnings)
            Say("warning: skipped: " + result.error.ToString());
          continue;
        }
        commands.clear();
        bridge_.Handle(*result.message, &commands);
        for (const Message& command : commands) {
          if (!amase->Send(command, &error)) {
            Closed("the connection to AMASE dropped while sending (" + error.message + ")");
            return Outcome::kDone;
          }
        }
        if (bridge_.stop() != BridgeStop::kNone) {
          Finish(bridge_.stop(), bridge_.summary().message);
          return Outcome::kDone;
        }
      }
      bridge_.CheckStall(WallSeconds());
      if (amase->closed()) {
        if (!bridge_.answered()) return NotAnswered("closed the connection");
        Closed("AMASE closed the connection");
        return Outcome::kDone;
      }
      const Clock::time_point now = Clock::now();
      if (!bridge_.answered() && now >= answer_until) {
        Finish(BridgeStop::kNoAnswer,
               where_ + " accepted the connection but sent no SessionStatus or vehicle state "
                        "within " +
                   FormatSeconds(std::chrono::duration<double>(now - opened).count()) +
                   " s (is it AMASE, with its simulation started?)");
        return Outcome::kDone;
      }
      if (bridge_.answered() && options_.idle_timeout > 0.0 &&
          std::chrono::duration<double>(now - last_message).count() >= options_.idle_timeout) {
        Finish(BridgeStop::kIdleTimeout,
               "no message from AMASE for " + FormatSeconds(options_.idle_timeout) +
                   " s (last at t = " + FormatSeconds(bridge_.summary().time) +
                   " s, before the scenario's end at " + FormatSeconds(options_.duration) + " s)");
        return Outcome::kDone;
      }
    }
  }

  const BridgeOptions& options_;
  BridgeSummary* summary_;
  Bridge bridge_;
  const std::string where_;
  const Clock::time_point wait_until_;
  const Clock::time_point started_ = Clock::now();
  std::string connect_error_;
};

}  // namespace

int RunBridge(const sim::SimulationConfig& config, const BridgeOptions& options,
              BridgeSummary* summary) {
  assert(summary != nullptr);
  std::string invalid;
  assert(options.IsValid(&invalid));
  Session session(config, options, summary);
  return session.Run();
}

}  // namespace amase
}  // namespace mtmr
