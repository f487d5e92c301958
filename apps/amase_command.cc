// mtmr amase: the bridge to OpenAMASE (issue 7).
//
//   mtmr amase export SCENARIO.yaml [--lat D] [--lon D] [--scale S]
//                    [--duration SECONDS] [--altitude M] [--speed M/S] > scenario.xml
//
// The options it shares with `amase run` are set up in apps/amase_options.h.
// Further sub-subcommands attach to the "amase" subcommand this file creates.
// Registrations run in name order, so a file apps/amase_run_command.cc that
// registers itself as "amase_run" runs after this one and can do
//   CLI::App* amase = app.get_subcommand("amase");
//   CLI::App* run = amase->add_subcommand("run", "...");
// (or its Add function can be called from AddAmase below instead).
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "apps/amase_options.h"
#include "apps/commands.h"
#include "amase/export.h"
#include "amase/bridge.h"
#include "mtmr/simulation.h"
#include "mtmr/scenario.h"

namespace mtmr {
namespace {

struct ExportArguments {
  std::string file;
  AmaseCommonOptions common;
  std::string name;
};

// A simulation file (data/scenarios/convoy.yaml) has a top-level
// `simulation:` section; anything else is read as a scenario.
bool IsSimulationFile(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("simulation:", 0) == 0) return true;
  return false;
}

int RunAmaseExport(const ExportArguments& arguments, std::ostream& out, std::ostream& err) {
  Error error;
  std::optional<Scenario> scenario;
  std::optional<sim::SimulationConfig> config;
  if (IsSimulationFile(arguments.file)) {
    // Export the vehicles with the ids `mtmr amase run` gives them, and what
    // moves them (routes, models, headings, speeds).
    config = sim::LoadSimulationConfig(arguments.file, &error);
    if (config) scenario = amase::SimulationScenario(*config);
  } else {
    scenario = LoadScenario(arguments.file, &error);
  }
  if (!scenario) {
    err << error << "\n";
    return 2;
  }
  amase::AmaseExportOptions options;
  options.frame = arguments.common.frame;
  options.altitude = arguments.common.altitude;
  options.speed = arguments.common.speed;
  options.duration = arguments.common.DurationFor(config ? &*config : nullptr);
  options.name = arguments.name;
  amase::AmaseExport exported;
  if (!(config ? amase::ExportSimulationScenario(*config, options, &exported, &error)
               : amase::ExportAmaseScenario(*scenario, options, &exported, &error))) {
    err << "mtmr amase export: " << error.message << "\n";
    return 2;
  }
  for (const std::string& note : exported.notes) {
    err << arguments.file << ": note: " << note << "\n";
  }
  out << exported.xml;
  out.flush();
  return out ? 0 : 2;
}

void AddExport(CLI::App& amase, int* status) {
  CLI::App* command =
      amase.add_subcommand("export",
                           "write an OpenAMASE scenario file (XML, to standard output) for a "
                           "scenario: robots as air vehicles, targets as entities, obstacles as "
                           "keep-out zones");
  auto arguments = std::make_shared<ExportArguments>();
  command->add_option("SCENARIO", arguments->file, "scenario file (YAML)")->required();
  AddAmaseCommonOptions(command, &arguments->common);
  command->add_option("--name", arguments->name, "scenario name (default: the file's stem)");
  command->callback(
      [arguments, status] { *status = RunAmaseExport(*arguments, std::cout, std::cerr); });
}

void AddAmase(CLI::App& app, int* status) {
  CLI::App* amase =
      app.add_subcommand("amase", "bridge to the OpenAMASE simulator (LMCP over TCP)");
  amase->require_subcommand(1);
  AddExport(*amase, status);
}

const CommandRegistration kAmase("amase", &AddAmase);

}  // namespace
}  // namespace mtmr
