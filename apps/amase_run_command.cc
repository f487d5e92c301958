// mtmr amase run: drive a running OpenAMASE with the simulation's controller
// (issue 7, docs/amase.md "3. Drive the vehicles").
//
//   mtmr amase run SIMULATION.yaml [--connect HOST:PORT] [--out DIR] [--rate HZ]
//                  [--lat D] [--lon D] [--scale S] [--command waypoint|loiter] ...
//
// Registered as "amase_run" so that it runs after "amase" (apps/amase_command.cc)
// and can attach itself to that subcommand.
//
// Exit status (docs/amase.md, "What the bridge guarantees"): 0 the scenario's
// end was reached, AMASE stopped the session, or --max-ticks; 1 no AMASE
// (within --wait), no answer, the connection closed before the scenario's
// end, --idle-timeout, or the log could not be written; 2 bad usage (a bad
// HOST:PORT or option, an invalid simulation file); 3 AMASE runs another
// scenario; 4 the scenario's end was reached but AMASE stalled (unless
// --allow-stalls); 130 interrupted (SIGINT).
#include <CLI/CLI.hpp>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <system_error>

#include "apps/amase_options.h"
#include "apps/commands.h"
#include "amase/bridge.h"
#include "mtmr/simulation.h"

namespace mtmr {
namespace {

std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");

extern "C" void OnInterrupt(int) { g_interrupted.store(true); }

struct RunArguments {
  std::string file;
  std::string connect = "localhost:5555";
  std::string out = "amase-run";
  bool no_log = false;
  AmaseCommonOptions common;
  amase::BridgeOptions options;
};

int RunAmaseRun(const RunArguments& arguments, std::ostream& out, std::ostream& err) {
  amase::BridgeOptions options = arguments.options;
  std::string message;
  if (!amase::ParseHostPort(arguments.connect, 5555, &options.host, &options.port, &message)) {
    err << "mtmr amase run: --connect " << message << "\n";
    return 2;
  }
  options.frame = arguments.common.frame;
  options.altitude = arguments.common.altitude;
  options.speed = arguments.common.speed;
  if (arguments.common.duration) options.duration = *arguments.common.duration;
  if (!options.IsValid(&message)) {
    err << "mtmr amase run: " << message << "\n";
    return 2;
  }
  Error error;
  std::optional<sim::SimulationConfig> config = sim::LoadSimulationConfig(arguments.file, &error);
  if (!config) {
    err << error << "\n";
    return 2;
  }
  options.duration = arguments.common.DurationFor(&*config);
  if (!arguments.no_log) {
    // Created at the first tick (a run that never ticks leaves nothing).
    std::error_code code;
    if (std::filesystem::exists(arguments.out, code) &&
        !std::filesystem::is_directory(arguments.out, code)) {
      err << "mtmr amase run: --out " << arguments.out << " is not a directory\n";
      return 2;
    }
    options.log_path = (std::filesystem::path(arguments.out) / "log.jsonl").string();
    options.summary_path = (std::filesystem::path(arguments.out) / "summary.json").string();
  }
  options.messages = &out;
  g_interrupted.store(false);
  options.stop = &g_interrupted;
  struct sigaction action {};
  struct sigaction previous {};
  action.sa_handler = &OnInterrupt;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &previous);
  amase::BridgeSummary summary;
  const int status = amase::RunBridge(*config, options, &summary);
  sigaction(SIGINT, &previous, nullptr);

  std::ostream& report = status == 0 || status == 4 ? out : err;
  report << "mtmr amase run: " << summary.message << "\n";
  if (summary.connected) {
    const amase::FrameCounts& f = summary.frames;
    out << "ticks " << summary.ticks << "; commands " << summary.commands.size() << "; states "
        << summary.states << "; ignored messages " << summary.ignored << "; invalid messages "
        << summary.invalid << "; bad frames " << f.Total();
    if (f.Total() > 0) {
      out << " (garbage " << f.garbage << ", malformed " << f.bad_frames << ", oversized "
          << f.oversized << ", checksum " << f.checksum << ", undecodable " << f.undecodable
          << ", truncated " << f.truncated << ")";
    }
    out << "; stalls " << summary.stalls.size();
    if (!options.log_path.empty() && summary.ran()) out << "; log " << options.log_path;
    out << "\n";
    for (const amase::BridgeStall& stall : summary.stalls) out << stall << "\n";
    if (status == 4) {
      err << "mtmr amase run: AMASE stalled " << summary.stalls.size()
          << (summary.stalls.size() == 1 ? " time" : " times")
          << " (above), so some ticks were not steered in time: exit status 4 "
             "(--allow-stalls accepts stalls)\n";
    }
  }
  return status;
}

void AddAmaseRun(CLI::App& app, int* status) {
  CLI::App* amase = app.get_subcommand("amase");
  CLI::App* command = amase->add_subcommand(
      "run",
      "connect to a running OpenAMASE, follow its vehicles and steer the controlled ones with "
      "the simulation's controller (tasks, synergy assignment, realize() every tick)");
  auto arguments = std::make_shared<RunArguments>();
  amase::BridgeOptions& options = arguments->options;
  command->add_option("SIMULATION", arguments->file, "simulation file (YAML), as for simulate")
      ->required();
  command->add_option("--connect", arguments->connect, "AMASE's LMCP server, HOST:PORT")
      ->capture_default_str();
  command
      ->add_option("--out", arguments->out,
                   "output directory for log.jsonl (created at the first tick)")
      ->capture_default_str();
  command->add_flag("--no-log", arguments->no_log, "do not write log.jsonl");
  AddAmaseCommonOptions(command, &arguments->common);
  // A bare --wait waits kBareWait seconds; a value that is not a number gets
  // a message saying so (CLI11's own is "Could not convert: --wait = X").
  command
      ->add_option("--wait", options.wait,
                   "retry the connection for this many seconds until AMASE is up (absent: one "
                   "try; a bare --wait: 60 s)")
      ->expected(0, 1)
      ->default_str("60")
      ->option_text("[SECONDS]")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            try {
              size_t used = 0;
              std::stod(text, &used);
              if (used == text.size()) return "";
            } catch (const std::exception&) {
            }
            return "it takes a number of seconds, and '" + text +
                   "' is not one (a bare --wait waits 60 s; give SIMULATION before it)";
          },
          "SECONDS"));
  command
      ->add_option("--answer-timeout", options.answer_timeout,
                   "seconds AMASE has to send its first SessionStatus or vehicle state once "
                   "connected (at least what is left of --wait)")
      ->capture_default_str();
  command
      ->add_option("--mismatch-distance", options.mismatch_distance,
                   "a vehicle first reported farther than this (AMASE metres, plus 5 % of how "
                   "far it has moved) from where the export puts it at that time means another "
                   "scenario")
      ->capture_default_str();
  command->add_flag_function(
      "--no-scenario-check", [&options](int64_t) { options.check_scenario = false; },
      "do not compare AMASE's vehicles with the export (ids, kinds, positions, appearance "
      "times): for replaying another scenario's traffic");
  command
      ->add_option("--stall-timeout", options.stall_timeout,
                   "AMASE stalls when no new state comes for this many wall-clock seconds, or "
                   "its clock runs this much ahead of the wall clock (times its real-time "
                   "multiple); a stall is reported, counted in summary.json and makes the exit "
                   "status 4")
      ->capture_default_str();
  command->add_flag("--allow-stalls", options.allow_stalls,
                    "exit status 0 at the scenario's end even after a stall (still reported and "
                    "counted)");
  command
      ->add_option("--max-frame", options.max_frame_size,
                   "frames with a longer body (bytes) are counted and skipped")
      ->capture_default_str();
  command->add_option("--rate", options.rate, "controller ticks per second of simulation time")
      ->capture_default_str();
  const std::map<std::string, amase::BridgeCommandKind> kinds = {
      {"flight", amase::BridgeCommandKind::kFlight},
      {"waypoint", amase::BridgeCommandKind::kWaypoint},
      {"loiter", amase::BridgeCommandKind::kLoiter}};
  command
      ->add_option("--command", options.command,
                   "what is sent: flight (FlightDirectorAction with the orbit controller's "
                   "heading and airspeed each tick; waypoint without orbit motion), waypoint "
                   "(MissionCommand, one waypoint looping on itself) or loiter "
                   "(VehicleActionCommand with a LoiterAction)")
      ->transform(CLI::CheckedTransformer(kinds, CLI::ignore_case))
      ->option_text("flight|waypoint|loiter [flight]");
  const std::map<std::string, amase::BridgeTickTiming> timings = {
      {"complete", amase::BridgeTickTiming::kComplete},
      {"next", amase::BridgeTickTiming::kNextInstant}};
  command
      ->add_option("--tick", options.tick,
                   "when an instant's tick runs: complete (as soon as every vehicle of the "
                   "previous instant has reported in it) or next (when the next instant's first "
                   "message arrives, one state period later)")
      ->transform(CLI::CheckedTransformer(timings, CLI::ignore_case))
      ->option_text("complete|next [complete]");
  const std::map<std::string, amase::UncontrolledSource> sources = {
      {"amase", amase::UncontrolledSource::kAmase},
      {"script", amase::UncontrolledSource::kScript},
      {"auto", amase::UncontrolledSource::kAuto}};
  command
      ->add_option("--uncontrolled", options.uncontrolled,
                   "positions of the uncontrolled vehicles: amase (AMASE's states only), script "
                   "(the file's routes at AMASE time), auto (AMASE once reported, else script)")
      ->transform(CLI::CheckedTransformer(sources, CLI::ignore_case))
      ->option_text("auto|amase|script [auto]");
  command->add_option("--loiter-radius", options.loiter_radius, "--command loiter: radius, m")
      ->capture_default_str();
  command
      ->add_option("--resend-distance", options.resend_distance,
                   "a new command when the goal moved more than this, scenario metres")
      ->capture_default_str();
  command
      ->add_option("--resend-period", options.resend_period,
                   "resend an unchanged goal after this many seconds (0: never)")
      ->capture_default_str();
  command
      ->add_option("--min-interval", options.min_command_interval,
                   "never two commands to one vehicle within this many seconds")
      ->capture_default_str();
  command
      ->add_option("--idle-timeout", options.idle_timeout,
                   "stop after this many wall-clock seconds without a message (0: wait forever)")
      ->capture_default_str();
  command->add_option("--max-ticks", options.max_ticks, "stop after this many ticks (0: no limit)")
      ->capture_default_str();
  command->callback(
      [arguments, status] { *status = RunAmaseRun(*arguments, std::cout, std::cerr); });
}

const CommandRegistration kAmaseRun("amase_run", &AddAmaseRun);

}  // namespace
}  // namespace mtmr
