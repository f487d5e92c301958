// mtmr simulate FILE [--out DIR] [--seconds T]: runs the convoy simulation
// (docs/simulation.md) and writes its log, pictures and margin plot.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <string>

#include "apps/commands.h"
#include "mtmr/simulation.h"

namespace mtmr {
namespace {

void AddSimulate(CLI::App& app, int* status) {
  CLI::App* command = app.add_subcommand(
      "simulate", "run a simulation file: tasks over time, goals from realize() every tick");
  struct Arguments {
    std::string file;
    std::string out = "simulation";
    std::string prefix;
    double seconds = 0.0;
    bool no_log = false;
    bool no_animation = false;
    bool no_plot = false;
  };
  auto arguments = std::make_shared<Arguments>();
  command->add_option("FILE", arguments->file, "simulation file (YAML)")->required();
  command->add_option("--out", arguments->out, "output directory (created)")
      ->capture_default_str();
  command->add_option("--seconds", arguments->seconds,
                      "simulated seconds (default: the file's duration)");
  command->add_option("--prefix", arguments->prefix, "prefix of every output file name");
  command->add_flag("--no-log", arguments->no_log, "do not write log.jsonl");
  command->add_flag("--no-animation", arguments->no_animation, "do not write animation.svg");
  command->add_flag("--no-plot", arguments->no_plot, "do not run the margin plot script");
  command->callback([arguments, status] {
    Error error;
    std::optional<sim::SimulationConfig> config =
        sim::LoadSimulationConfig(arguments->file, &error);
    if (!config) {
      std::cerr << error << "\n";
      *status = 2;
      return;
    }
    sim::SimulationOptions options;
    options.seconds = arguments->seconds;
    std::string message;
    if (arguments->seconds < 0.0 || !options.IsValid(&message)) {
      std::cerr << "mtmr simulate: --seconds must be a non-negative number\n";
      *status = 2;
      return;
    }
    const sim::SimulationResult result = sim::RunSimulation(*config, options);
    sim::OutputOptions output;
    output.prefix = arguments->prefix;
    output.log = !arguments->no_log;
    output.animation = !arguments->no_animation;
    output.plot = !arguments->no_plot;
    std::vector<std::string> notes;
    if (!sim::WriteOutputs(*config, result, arguments->out, output, &notes, &message)) {
      std::cerr << "mtmr simulate: " << message << "\n";
      *status = 1;
      return;
    }
    for (const std::string& note : notes) std::cout << note << "\n";
    std::cout << result.metrics << "\n";
    for (const sim::TaskHeld& task : sim::HeldFractions(result.ticks)) std::cout << task << "\n";
    *status = 0;
  });
}

const CommandRegistration kSimulate("simulate", &AddSimulate);

}  // namespace
}  // namespace mtmr
