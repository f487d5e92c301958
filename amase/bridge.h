// The OpenAMASE bridge (issue 7, docs/amase.md "mtmr amase run"): drives a
// running OpenAMASE with the simulation's controller.  AMASE is the World:
// the bridge keeps the latest AirVehicleState (or EntityState) of every
// vehicle, maps it to scenario metres with the same GeoFrame as `mtmr amase
// export`, runs the simulation's per-tick loop (sim::Controller: tasks,
// synergy assignment, Realize(), goals) at a fixed rate of simulation time,
// and sends each controlled vehicle a command that takes it to its goal.
//
// Ids: a simulation file's vehicles become AMASE ids as `amase export` numbers
// a scenario's entities (AmaseEntities): the controlled vehicles 1..n in file
// order, then the uncontrolled ones n+1..n+m (SimulationScenario below).
//
// Controlled vehicles AMASE has not reported yet are given to the controller
// at their start in the file (it needs every one) and are not commanded.
//
// Time: AMASE's simulation time, the largest AirVehicleState/EntityState
// Time or SessionStatus ScenarioTime seen so far.  Ticks fall on the grid
// k / rate: the tick of the first grid point at or after time T runs once
// every message stamped T has arrived: by default as soon as every vehicle
// of the previous instant has reported at T (AMASE sends an instant's
// SessionStatus, then its states), else when the first message with a later
// time arrives (BridgeTickTiming), so a tick sees one consistent instant
// whatever the TCP chunking.
//
// Trust (docs/amase.md "What the bridge guarantees"): "connected" only once
// AMASE answered; the run ends normally at options.duration; states that
// show another scenario stop it before any command; bad frames and
// out-of-range values are counted and skipped; the log appears at the first
// tick and records every command sent.
//
//   Error error;
//   auto config = sim::LoadSimulationConfig("data/scenarios/convoy.yaml", &error);
//   BridgeOptions options;
//   options.log_path = "amase-run/log.jsonl";
//   BridgeSummary summary;
//   RunBridge(*config, options, &summary);
//   return summary.ExitStatus();
#ifndef MTMR_AMASE_BRIDGE_H_
#define MTMR_AMASE_BRIDGE_H_

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "amase/export.h"
#include "lmcp/codec.h"
#include "lmcp/frame_reader.h"
#include "mtmr/error.h"
#include "mtmr/scenario.h"
#include "mtmr/simulation.h"
#include "mtmr/vec2.h"

namespace mtmr {
namespace amase {

// --------------------------------------------------------------- mapping --

// The scenario `amase export` writes for a simulation file: the controlled
// vehicles as robots at their start, the uncontrolled ones as targets where
// their script puts them at time 0 (the first waypoint of a route, else the
// start), the obstacles, the area as workspace; no tasks.  file = config.file.
Scenario SimulationScenario(const sim::SimulationConfig& config);

// ExportAmaseScenario of SimulationScenario(config): the AMASE scenario file
// whose ids RunBridge expects.
bool ExportSimulationScenario(const sim::SimulationConfig& config,
                              const AmaseExportOptions& options, AmaseExport* out, Error* error);

// "HOST:PORT", "[IPV6]:PORT" or "HOST" (port `default_port`).  The port must
// be a decimal number in 1..65535, the host non-empty.  On bad text returns
// false with *error (never null) saying why.
bool ParseHostPort(const std::string& text, int default_port, std::string* host, int* port,
                   std::string* error);

// AMASE heading (degrees clockwise from north) to ours (radians
// counter-clockwise from +x, in (-pi, pi]) and back.
double HeadingFromAmase(double degrees);
double HeadingToAmase(double radians);

// ---------------------------------------------------------------- options --

enum class BridgeCommandKind {
  // VehicleActionCommand with a FlightDirectorAction: the heading and
  // airspeed the controller gives each tick (ControllerOptions::motion
  // kOrbit, docs/simulation.md "Orbits"), sent every tick, as our own world
  // flies them; a vehicle without one gets the kWaypoint command.  The
  // default.
  kFlight,
  // MissionCommand with one Waypoint at the goal whose NextWaypoint is
  // itself (the form OpenAMASE was seen to accept, see ../shared/lmcp).
  kWaypoint,
  // VehicleActionCommand with a circular LoiterAction centred on the goal.
  kLoiter,
};
const char* BridgeCommandKindName(BridgeCommandKind kind);  // "flight", "waypoint", "loiter"

// Where the uncontrolled vehicles' positions come from.
enum class UncontrolledSource {
  kAmase,   // only AMASE states; a vehicle AMASE has not reported is absent
  kScript,  // the simulation file's script at AMASE time; AMASE states ignored
  kAuto,    // the AMASE state once one has arrived, the script until then
};
const char* UncontrolledSourceName(UncontrolledSource source);  // "amase", ...

// When the tick of an AMASE instant runs (docs/amase.md "Time and rate").
enum class BridgeTickTiming {
  // As soon as the instant is complete: AMASE sends an instant's
  // SessionStatus first and then every entity's state (EntityControl.
  // sendStates, ../shared/lmcp's capture), so the instant is complete once
  // every vehicle that reported in the previous instant has reported in this
  // one; the commands then leave within the frame.  The first instant, and
  // one where a vehicle stays silent, fall back to kNextInstant.  The
  // default.
  kComplete,
  // When the first message of the next instant arrives, about one state
  // period (0.5 s) later: commands act that much later than in `mtmr
  // simulate` with command_delay 0 (the bridge before issue 14's fix).
  kNextInstant,
};
const char* BridgeTickTimingName(BridgeTickTiming timing);  // "complete", "next"

struct BridgeOptions {
  std::string host = "localhost";  // Non-empty.
  int port = 5555;                 // AMASE's LMCP server.  In 1..65535.
  // Scenario metres <-> latitude/longitude; must equal the export's
  // (defaults: `amase export`'s --lat, --lon, --scale).
  GeoFrame frame;
  // AMASE's ScenarioDuration, seconds of simulation time (the export's
  // --duration): the run's normal end.  The bridge ticks on the grid points
  // before it and stops by itself at the first message stamped at or after
  // it; the connection closing within kEndTolerance of it is a normal end
  // too (headless AMASE exits there without a Stopped status), and so is a
  // Stopped status within kEndTolerance of it.  Default 600 (the export's
  // default).  > 0.
  double duration = 600.0;
  // Connecting: while nothing listens on host:port, retry every 0.5 s for
  // this many wall-clock seconds (AMASE still starting).  Default 0: one try.
  // >= 0.
  double wait = 0.0;
  // After the TCP connection opened, AMASE must answer with a SessionStatus,
  // AirVehicleState or EntityState within this many wall-clock seconds (or
  // within what is left of `wait`, if longer); otherwise the run ends
  // (BridgeStop::kNoAnswer).  Default 10.  > 0.
  double answer_timeout = 10.0;
  // Scenario check (BridgeStop::kScenarioMismatch): a vehicle's first state
  // must lie within this many AMASE metres of where the export puts it, plus
  // the distance it can have flown since time 0 (MaxAmaseSpeed).  Default
  // 300.  > 0.
  double mismatch_distance = 300.0;
  // Frames whose body is longer than this many bytes are counted and skipped
  // unread (AMASE's messages are a few kilobytes).  Default 1 MiB.  In
  // [1 KiB, 64 MiB].
  size_t max_frame_size = size_t{1} << 20;
  // Controller ticks per second of AMASE simulation time.  Default 2 (the
  // convoy file's time_step is 0.5 s).  Must be in (0, 100].
  double rate = 2.0;
  BridgeCommandKind command = BridgeCommandKind::kFlight;
  BridgeTickTiming tick = BridgeTickTiming::kComplete;
  // Altitude of the commanded point when the vehicle has not reported a
  // location with one (it keeps its own altitude otherwise), metres MSL.
  // Default 500 (the export's).  Finite.
  double altitude = 500.0;
  // Commanded airspeed, AMASE m/s.  Default 25 (the export's nominal
  // speed).  Must be > 0.
  double speed = 25.0;
  // kLoiter: the loiter radius, AMASE metres.  Default 150.  Must be > 0.
  double loiter_radius = 150.0;
  // Rate limit, per vehicle: a command goes out on the first tick the vehicle
  // has a goal, then only when its goal moved more than `resend_distance`
  // scenario metres from the last commanded one, or `resend_period` seconds
  // passed since the last command (0 = never resend an unchanged goal); and
  // never twice within `min_command_interval` seconds of simulation time.
  // Defaults 5 m, 10 s, 1 s.  resend_distance >= 0, resend_period >= 0,
  // min_command_interval > 0.
  double resend_distance = 5.0;
  double resend_period = 10.0;
  double min_command_interval = 1.0;
  UncontrolledSource uncontrolled = UncontrolledSource::kAuto;
  // Where the JSON lines go: one per tick, sim::TickToJson (as `mtmr
  // simulate`'s log.jsonl) plus "commands", every command sent that tick
  // (CommandToJson).  Written and flushed as the ticks happen; the file and
  // its directory are created at the first tick, so a run that never ticks
  // (no AMASE, no answer, a scenario mismatch) leaves nothing.  "" = no log.
  std::string log_path;
  // Where summary.json (sim::SummaryJson: each task's held fraction at
  // AMASE's positions) goes, rewritten after every tick.  "" = none.
  std::string summary_path;
  // Stop after this many ticks (for tests).  0 = no limit.  >= 0.
  int max_ticks = 0;
  // Stop when no message arrived for this many wall-clock seconds, once
  // AMASE has answered.  0 = wait forever.  >= 0.
  double idle_timeout = 0.0;
  // When non-null and set, RunBridge stops within ~0.1 s (SIGINT).
  const std::atomic<bool>* stop = nullptr;
  // Progress and warnings, one line each; null = silent.
  std::ostream* messages = nullptr;

  bool IsValid(std::string* error) const;
};

// The connection closing at an AMASE time within this many seconds of
// options.duration is the scenario's normal end (AMASE publishes its
// SessionStatus twice a second and may exit before its last one is sent).
constexpr double kEndTolerance = 2.0;

// An upper bound on how fast anything in the AMASE scenario exported from
// `config` moves, AMASE m/s: the fastest of twice options.speed (the
// export's maximum speed is 1.6 times its nominal one), the controlled
// vehicles' model.max_speed and the routes' speeds, scaled by frame.scale.
double MaxAmaseSpeed(const sim::SimulationConfig& config, const BridgeOptions& options);

// ---------------------------------------------------------------- summary --

// How a run ended.  Exit statuses (BridgeSummary::ExitStatus, docs/amase.md
// "What the bridge guarantees"): 0 normal end, 1 AMASE failed us, 3 another
// scenario, 130 interrupted.
enum class BridgeStop {
  kNone,              // still running (Bridge) / not started
  kScenarioEnd,       // 0: AMASE's time reached options.duration
  kSessionStopped,    // 0: SessionStatus Stopped or Reset after Running
  kMaxTicks,          // 0: options.max_ticks reached
  kConnectFailed,     // 1: nothing accepted the connection (within options.wait)
  kNoAnswer,          // 1: the peer accepted but sent no SessionStatus/state
  kConnectionClosed,  // 1: AMASE closed or dropped the connection before the end
  kIdleTimeout,       // 1: options.idle_timeout passed without a message
  kLogFailed,         // 1: could not create or write the log
  kScenarioMismatch,  // 3: AMASE runs another scenario (summary.mismatches)
  kInterrupted,       // 130: options.stop was set
};
const char* BridgeStopName(BridgeStop stop);  // "scenario end", ...

// One command the bridge sent.
struct SentCommand {
  int tick = 0;
  double time = 0.0;      // AMASE seconds.
  std::string vehicle;    // Simulation id.
  int64_t amase_id = 0;
  int64_t command_id = 0;
  Vec2 goal;              // Scenario metres.
  lmcp::Message message;        // As sent.
};

// The log's record of a command: {"vehicle", "amase_id", "command_id",
// "time", "type" (the LMCP type name), "goal" [x, y] (scenario metres),
// "lmcp" (the whole message as lmcp's operator<< prints it)}, one line.
std::string CommandToJson(const SentCommand& command);

// Bad input from the socket, counted by kind (lmcp::ReadError) and skipped.
struct FrameCounts {
  int garbage = 0;      // Runs of bytes outside any frame.
  int bad_frames = 0;   // Malformed size, markers or checksum text.
  int oversized = 0;    // Bodies longer than options.max_frame_size.
  int checksum = 0;     // Frame checksum mismatches.
  int undecodable = 0;  // Well-framed bodies that are not valid LMCP.
  int truncated = 0;    // A partial frame when the connection closed.
  int Total() const {
    return garbage + bad_frames + oversized + checksum + undecodable + truncated;
  }
};

struct BridgeSummary {
  BridgeStop stop = BridgeStop::kNone;
  std::string message;     // Why it stopped, for the user.
  // AMASE answered (a SessionStatus or a vehicle state arrived): only then
  // does RunBridge say "connected".
  bool connected = false;
  int ticks = 0;
  int messages = 0;        // Decoded messages.
  int states = 0;          // Vehicle states used.
  int ignored = 0;         // Messages of other types.
  // Decoded messages with values out of range (a non-finite or out-of-range
  // position, heading or speed; a negative time, or one more than 60 s past
  // options.duration; a vehicle farther from its last state than
  // options.mismatch_distance + MaxAmaseSpeed x the time between): counted
  // and skipped.
  int invalid = 0;
  FrameCounts frames;      // Undecodable bytes on the stream, by kind.
  // What showed AMASE runs another scenario (unknown ids, other entity
  // types, vehicles far from the export), at most a few, for the user.
  std::vector<std::string> mismatches;
  double time = 0.0;       // Last AMASE time seen, seconds.
  std::vector<SentCommand> commands;
  std::map<std::string, Vec2> goals;  // Of the last tick.

  bool ran() const { return ticks > 0; }
  // 0 on kScenarioEnd, kSessionStopped, kMaxTicks; 1 on kConnectFailed,
  // kNoAnswer, kConnectionClosed, kIdleTimeout, kLogFailed (and kNone);
  // 3 on kScenarioMismatch; 130 on kInterrupted.
  int ExitStatus() const;
};

// ------------------------------------------------------------------ bridge --

// The bridge without the socket: feed it AMASE's messages, send what it
// returns.  Deterministic for a given message sequence.
class Bridge {
 public:
  // `config` must outlive the bridge; asserts options.IsValid().
  Bridge(const sim::SimulationConfig& config, const BridgeOptions& options);
  ~Bridge();
  Bridge(const Bridge&) = delete;
  Bridge& operator=(const Bridge&) = delete;

  // Handles one message from AMASE (running a due tick first when its time
  // is later than the current one) and appends the commands to send.  A
  // state that shows another scenario is recorded; the next tick then stops
  // the bridge (kScenarioMismatch) instead of running, so no command follows.
  void Handle(const lmcp::Message& message, std::vector<lmcp::Message>* commands);
  // Counts a frame the reader could not decode (by result.kind).
  void CountBadFrame(const lmcp::ReadResult& result);
  // The stream ended: runs a due tick (logged; it sends nothing).
  void Finish();
  // True once a SessionStatus, AirVehicleState or EntityState arrived
  // (summary().connected); then, if SetPeer was called, the bridge says
  // "connected to AMASE at PEER" before anything else about the message.
  bool answered() const;
  void SetPeer(const std::string& where);
  // Set once the session stopped or max_ticks ticks ran.
  BridgeStop stop() const;
  // The AMASE id of a simulation vehicle, 0 if none.
  int64_t AmaseId(const std::string& vehicle) const;
  const BridgeSummary& summary() const;
  BridgeSummary* mutable_summary();
  // False once writing the log failed (see summary().message).
  bool log_ok() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Connects to options.host:options.port (retrying for options.wait), waits
// for AMASE to answer (options.answer_timeout), then runs the bridge until
// the scenario's duration is reached, AMASE stops the session or closes the
// connection, a scenario mismatch shows, options.stop is set, or a limit is
// reached.  Says "connected to AMASE at HOST:PORT" on options.messages only
// once AMASE answered.  Fills *summary (never null); returns
// summary->ExitStatus().  Asserts options.IsValid().
int RunBridge(const sim::SimulationConfig& config, const BridgeOptions& options,
              BridgeSummary* summary);

}  // namespace amase
}  // namespace mtmr

#endif  // MTMR_AMASE_BRIDGE_H_
