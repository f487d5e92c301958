// The OpenAMASE bridge: AMASE states in, controller ticks, rate-limited
// commands out (bridge.h).
#include "amase/bridge.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <set>
#include <utility>

#include "lmcp/cmasi.h"
#include "lmcp/schema.h"
#include "lmcp/tcp.h"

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
// At most this many warnings of one kind (unknown vehicle, bad frame).
constexpr int kMaxWarnings = 5;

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
    case BridgeStop::kSessionStopped: return "session stopped";
    case BridgeStop::kConnectionClosed: return "connection closed";
    case BridgeStop::kInterrupted: return "interrupted";
    case BridgeStop::kMaxTicks: return "tick limit";
    case BridgeStop::kIdleTimeout: return "idle timeout";
    case BridgeStop::kConnectFailed: return "connection failed";
    case BridgeStop::kLogFailed: return "log failed";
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
  return true;
}

int BridgeSummary::ExitStatus() const {
  switch (stop) {
    case BridgeStop::kConnectFailed:
    case BridgeStop::kLogFailed:
      return 1;
    case BridgeStop::kConnectionClosed:
    case BridgeStop::kIdleTimeout:
      return ran() ? 0 : 1;
    case BridgeStop::kNone:
    case BridgeStop::kSessionStopped:
    case BridgeStop::kInterrupted:
    case BridgeStop::kMaxTicks:
      return 0;
  }
  return 1;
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
  };
  // The rate limiter's memory of one controlled vehicle.
  struct LastCommand {
    bool sent = false;
    double time = 0.0;
    Vec2 goal;
  };

  Impl(const sim::SimulationConfig& c, const BridgeOptions& o)
      : config(c), options(o), controller(c), script(std::make_unique<sim::KinematicWorld>(c)) {
    const std::vector<AmaseEntity> entities = AmaseEntities(SimulationScenario(c));
    for (const AmaseEntity& e : entities) {
      by_amase_id[e.id] = e.name;
      amase_id[e.name] = e.id;
    }
    if (!o.log_path.empty()) {
      log.open(o.log_path, std::ios::binary | std::ios::trunc);
      if (!log) FailLog("cannot write " + o.log_path);
    }
  }

  void Say(const std::string& line) {
    if (options.messages != nullptr) *options.messages << line << "\n" << std::flush;
  }

  void FailLog(const std::string& why) {
    log_ok = false;
    summary.stop = BridgeStop::kLogFailed;
    summary.message = why;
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

  bool TickDue() const {
    return have_time && any_state && stop == BridgeStop::kNone &&
           now >= next_tick - kTimeEpsilon;
  }

  void Handle(const Message& message, std::vector<Message>* commands) {
    if (stop != BridgeStop::kNone) return;
    ++summary.messages;
    const std::optional<double> t = TimeOf(message);
    if (t && have_time && *t > now + kTimeEpsilon && TickDue()) Tick(commands);
    if (stop != BridgeStop::kNone) return;
    if (t && (!have_time || *t > now)) {
      now = *t;
      have_time = true;
      summary.time = now;
    }
    const Object& o = message.object;
    if (o.type == kSessionStatusType) {
      const std::optional<SessionStatus> status = As<SessionStatus>(o);
      if (!status) return Ignore();
      if (status->state == SimulationStatusType::kRunning) {
        if (!running) Say("AMASE session running at t = " + FormatSeconds(now) + " s");
        running = true;
      } else if ((status->state == SimulationStatusType::kStopped ||
                  status->state == SimulationStatusType::kReset) &&
                 (running || summary.ticks > 0)) {
        stop = BridgeStop::kSessionStopped;
        summary.stop = stop;
        summary.message = std::string("AMASE ") +
                          (status->state == SimulationStatusType::kReset ? "reset" : "stopped") +
                          " the session at t = " + FormatSeconds(now) + " s";
      }
      return;
    }
    if (o.type == kAirVehicleStateType) {
      const std::optional<AirVehicleState> state = As<AirVehicleState>(o);
      if (!state) return Ignore();
      return Observe(*state);
    }
    if (o.type == kEntityStateType) {
      const std::optional<EntityState> state = As<EntityState>(o);
      if (!state) return Ignore();
      return Observe(*state);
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
        Say("warning: AMASE vehicle " + std::to_string(configuration.id) + " is labelled '" +
            configuration.label + "' but vehicle " + std::to_string(configuration.id) + " of " +
            config.file + " is " + it->second +
            " (was the AMASE scenario exported from this file?)");
      }
      return;
    }
    Ignore();
  }

  void Ignore() { ++summary.ignored; }

  void Observe(const EntityState& state) {
    const auto it = by_amase_id.find(state.id);
    if (it == by_amase_id.end()) {
      if (unknown_ids.insert(state.id).second && unknown_ids.size() <= kMaxWarnings)
        Say("warning: AMASE vehicle " + std::to_string(state.id) + " is not in " + config.file +
            ": ignored");
      return Ignore();
    }
    if (!state.location) return Ignore();
    Observed& v = observed[it->second];
    if (!v.seen) {
      Say("AMASE vehicle " + std::to_string(state.id) + " is " + it->second);
    }
    v.seen = true;
    v.position = options.frame.FromGeo({state.location->latitude, state.location->longitude});
    v.heading = HeadingFromAmase(state.heading);
    v.speed = state.groundspeed / options.frame.scale;
    v.location = state.location;
    any_state = true;
    ++summary.states;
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

  // One controller tick at `now`; `commands` null = log only.
  void Tick(std::vector<Message>* commands) {
    const sim::WorldState world = Observation();
    const sim::TickRecord& record = controller.Step(world);
    ++summary.ticks;
    summary.goals = record.goals;
    if (summary.ticks == 1) Say("first tick at t = " + FormatSeconds(now) + " s");
    for (const std::string& event : record.events)
      Say("t = " + FormatSeconds(now) + " s: " + event);
    held.Add(record);
    if (!options.summary_path.empty()) WriteSummary();
    if (log.is_open() && log_ok) {
      log << sim::TickToJson(record) << '\n';
      log.flush();
      if (!log) FailLog("cannot write " + options.log_path);
    }
    // The next grid point after `now`.
    next_tick = (std::floor(now * options.rate + kTimeEpsilon) + 1.0) / options.rate;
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
    if (!log_ok) {
      stop = BridgeStop::kLogFailed;
    } else if (options.max_ticks > 0 && summary.ticks >= options.max_ticks) {
      stop = BridgeStop::kMaxTicks;
      summary.stop = stop;
      summary.message = "stopped after " + std::to_string(summary.ticks) + " ticks (the limit)";
    }
  }

  // summary.json (sim::SummaryJson) of the ticks so far, rewritten after
  // every tick through a temporary file, so it is whole whenever the run ends.
  void WriteSummary() {
    const std::string temporary = options.summary_path + ".tmp";
    {
      std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
      out << sim::SummaryJson(held.tasks());
      if (!out) return FailLog("cannot write " + temporary);
    }
    if (std::rename(temporary.c_str(), options.summary_path.c_str()) != 0)
      FailLog("cannot write " + options.summary_path);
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
  std::set<int64_t> unknown_ids;
  std::ofstream log;
  bool log_ok = true;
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
  if (!impl_->log_ok) impl_->stop = BridgeStop::kLogFailed;
}
Bridge::~Bridge() = default;

void Bridge::Handle(const Message& message, std::vector<Message>* commands) {
  assert(commands != nullptr);
  impl_->Handle(message, commands);
}

void Bridge::Finish() {
  if (impl_->TickDue()) impl_->Tick(nullptr);
}

BridgeStop Bridge::stop() const { return impl_->stop; }

int64_t Bridge::AmaseId(const std::string& vehicle) const {
  const auto it = impl_->amase_id.find(vehicle);
  return it == impl_->amase_id.end() ? 0 : it->second;
}

const BridgeSummary& Bridge::summary() const { return impl_->summary; }
BridgeSummary* Bridge::mutable_summary() { return &impl_->summary; }
bool Bridge::log_ok() const { return impl_->log_ok; }

// ------------------------------------------------------------------ socket --

int RunBridge(const sim::SimulationConfig& config, const BridgeOptions& options,
              BridgeSummary* summary) {
  assert(summary != nullptr);
  std::string invalid;
  assert(options.IsValid(&invalid));
  auto say = [&options](const std::string& line) {
    if (options.messages != nullptr) *options.messages << line << "\n" << std::flush;
  };
  Bridge bridge(config, options);
  auto finish = [&](BridgeStop stop, const std::string& message) {
    *summary = bridge.summary();
    if (summary->stop == BridgeStop::kNone || stop == BridgeStop::kLogFailed) {
      summary->stop = stop;
      summary->message = message;
    }
    return summary->ExitStatus();
  };
  if (!bridge.log_ok()) return finish(BridgeStop::kLogFailed, bridge.summary().message);

  const std::string where = options.host + ":" + std::to_string(options.port);
  Error error;
  std::optional<LmcpConnection> amase = LmcpConnection::Connect(options.host, options.port, &error);
  if (!amase) {
    return finish(BridgeStop::kConnectFailed,
                  "cannot connect to AMASE: " + error.message);
  }
  bridge.mutable_summary()->connected = true;
  say("connected to AMASE at " + where);

  using Clock = std::chrono::steady_clock;
  Clock::time_point last_message = Clock::now();
  std::vector<ReadResult> results;
  std::vector<Message> commands;
  while (true) {
    if (options.stop != nullptr && options.stop->load()) {
      return finish(BridgeStop::kInterrupted, "interrupted at t = " +
                                                  FormatSeconds(bridge.summary().time) + " s");
    }
    results.clear();
    if (!amase->Poll(100, &results, &error)) {
      bridge.Finish();
      return finish(BridgeStop::kConnectionClosed,
                    "the connection to AMASE dropped: " + error.message);
    }
    if (!results.empty()) last_message = Clock::now();
    for (const ReadResult& result : results) {
      if (!result.ok()) {
        BridgeSummary* s = bridge.mutable_summary();
        if (++s->frame_errors <= kMaxWarnings) say("warning: " + result.error.ToString());
        continue;
      }
      commands.clear();
      bridge.Handle(*result.message, &commands);
      for (const Message& command : commands) {
        if (!amase->Send(command, &error)) {
          bridge.Finish();
          return finish(BridgeStop::kConnectionClosed,
                        "the connection to AMASE dropped: " + error.message);
        }
      }
      if (bridge.stop() != BridgeStop::kNone) {
        return finish(bridge.stop(), bridge.summary().message);
      }
    }
    if (amase->closed()) {
      bridge.Finish();
      if (bridge.stop() == BridgeStop::kLogFailed)
        return finish(BridgeStop::kLogFailed, bridge.summary().message);
      return finish(BridgeStop::kConnectionClosed,
                    "AMASE closed the connection at t = " + FormatSeconds(bridge.summary().time) +
                        " s" + (bridge.summary().ran() ? "" : ", before the first tick"));
    }
    if (options.idle_timeout > 0.0 &&
        std::chrono::duration<double>(Clock::now() - last_message).count() >=
            options.idle_timeout) {
      return finish(BridgeStop::kIdleTimeout,
                    "no message from AMASE for " + FormatSeconds(options.idle_timeout) + " s");
    }
  }
}

}  // namespace amase
}  // namespace mtmr
