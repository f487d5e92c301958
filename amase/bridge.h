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
// show another scenario stop it before any command; AMASE stalling is
// reported, counted and makes the exit status 4; bad frames and
// out-of-range values are counted and skipped; the log appears at the first
// tick and records every command sent.
//
// Uncontrolled vehicles: AMASE's EntityState of a ground vehicle carries
// Groundspeed 0, so their speed and heading (logged, and given to the
// controller) are estimated from their successive positions
// (sim::VelocityEstimator) once AMASE has reported them twice.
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
  // Scenario check (BridgeStop::kScenarioMismatch, docs/amase.md "Another
  // scenario in AMASE"): each vehicle's first state must lie within this many
  // AMASE metres of where the exported scenario puts it at that state's time
  // before anyone commands it (a controlled vehicle: its start, flown along
  // its file heading at its file speed, as AMASE does without a command; an
  // uncontrolled one: its route from its appear time, as AMASE moves it, or
  // its start), plus kMismatchDrift of the distance it has moved by then
  // (plus, for an aircraft exported at another speed than its cruise speed,
  // that difference times the time).
  // Also the largest jump between two states of a vehicle: this plus what it
  // can fly in between (MaxAmaseSpeed).  Default 30, well under the convoy's
  // 100 m orbit radius.  > 0.
  double mismatch_distance = 30.0;
  // False: no scenario check at all (ids, kinds, positions, appearance
  // times, vehicles missing): for replaying traffic of another scenario, and
  // for tests that play a partial AMASE.  Default true.
  bool check_scenario = true;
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
  // AMASE's positions, plus "bridge": BridgeSummaryJson) goes, rewritten
  // after every tick and once more when the run ends.  "" = none.
  std::string summary_path;
  // Stop after this many ticks (for tests).  0 = no limit.  >= 0.
  int max_ticks = 0;
  // Stop when no message arrived for this many wall-clock seconds, once
  // AMASE has answered.  0 = wait forever.  >= 0.
  double idle_timeout = 0.0;
  // Stalls (BridgeStall, docs/amase.md "Stalls"): AMASE sent no new instant
  // (no message with a later time) for stall_timeout / min(1, m) seconds of
  // wall time, or AMASE's clock ran more than stall_timeout seconds ahead of
  // m x the wall clock since it was last furthest behind it (m: the
  // RealTimeMultiple of AMASE's latest SessionStatus, 1 before one).  Each
  // is reported when it happens, counted in summary.json's "bridge" object,
  // and turns an exit status 0 into 4 unless allow_stalls.  Default 3 s (six
  // ticks at the default rate).  > 0.
  double stall_timeout = 3.0;
  bool allow_stalls = false;
  // When non-null and set, RunBridge stops within ~0.1 s (SIGINT).
  const std::atomic<bool>* stop = nullptr;
  // Progress and warnings, one line each; null = silent.
  std::ostream* messages = nullptr;

  bool IsValid(std::string* error) const;
};

// The scenario check's tolerance grows by this fraction of the distance a
// vehicle has moved since the export placed it (its speed times the time
// since it appeared): AMASE's geodesy and our spherical mapping differ by
// about 0.25 % (the recorded aircraft, tests/amase_velocity_test.cc).
constexpr double kMismatchDrift = 0.05;
// An entity the export creates at a time A > 0 must have been reported by
// the end of the first instant at A + kAppearSlack or later (AMASE creates
// it at A and reports it with its next SessionStatus, within 0.53 s), and
// must not be reported before A - kAppearSlack.
constexpr double kAppearSlack = 1.0;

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
// scenario, 4 a normal end after a stall (unless allow_stalls), 130
// interrupted.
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

// A stall of AMASE (BridgeOptions::stall_timeout): a time AMASE's clock
// stood still while the wall clock ran, and/or a time it ran ahead of the
// wall clock (AMASE catches up after a pause: its Timer runs frames
// without sleeping until it is back on real time, so the bridge's commands
// of those instants reach it late).  A catch-up right after a stand-still
// is the same stall.
struct BridgeStall {
  double time = 0.0;           // AMASE time when it began, s.
  double still_seconds = 0.0;  // Wall seconds without a new instant (0: none).
  double ahead_seconds = 0.0;  // AMASE seconds run ahead of the wall clock (0: none).
  bool operator==(const BridgeStall& other) const;
};
std::ostream& operator<<(std::ostream& os, const BridgeStall& stall);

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
  std::vector<BridgeStall> stalls;  // In time order.
  bool allow_stalls = false;        // options.allow_stalls.
  std::vector<SentCommand> commands;
  std::map<std::string, Vec2> goals;  // Of the last tick.

  bool ran() const { return ticks > 0; }
  // 0 on kScenarioEnd, kSessionStopped, kMaxTicks (4 instead when stalls
  // is not empty and !allow_stalls); 1 on kConnectFailed, kNoAnswer,
  // kConnectionClosed, kIdleTimeout, kLogFailed (and kNone); 3 on
  // kScenarioMismatch; 130 on kInterrupted.
  int ExitStatus() const;
};

// summary.json's "bridge" object: {"stop" (BridgeStopName; "running"
// before the end), "exit_status" (null before the end), "ticks",
// "commands", "states", "invalid", "stalls" (the count), "stall_list"
// [{"time", "still_seconds", "ahead_seconds"}], "allow_stalls"}, as one
// line of JSON text.
std::string BridgeSummaryJson(const BridgeSummary& summary);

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
  // The wall clock (seconds, any origin, never decreasing) at which the
  // messages handled next were read; without it no stall is detected
  // (BridgeOptions::stall_timeout).  CheckStall, called with the wall time
  // often (RunBridge: every 0.1 s), detects AMASE standing still.
  void SetWallTime(double seconds);
  void CheckStall(double seconds);
  // Rewrites options.summary_path with summary() as it stands (its "bridge"
  // object then has the stop and the exit status), once a tick has run.
  void WriteSummary();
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
