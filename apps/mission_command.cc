// mtmr mission generate|check|run: generated missions of the convoy family
// and the batch table (docs/missions.md).
//   mtmr mission generate --seed S --count N --out DIR
//   mtmr mission check PATH...
//   mtmr mission run PATH... [--controller FILE] [--jobs J] [--csv FILE]
//                            [--missions-csv FILE] [--out DIR] [--seconds T]
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "apps/commands.h"
#include "core/file_util.h"
#include "core/yaml_input.h"
#include "mtmr/mission.h"

namespace mtmr {
namespace {

// The mission files of every PATH (a file or a directory of *.yaml); false
// after printing the error.
bool CollectFiles(const std::vector<std::string>& paths, std::vector<std::string>* files) {
  for (const std::string& path : paths) {
    std::string error;
    const std::vector<std::string> found = sim::MissionFiles(path, &error);
    if (found.empty()) {
      std::cerr << "mtmr mission: " << error << "\n";
      return false;
    }
    files->insert(files->end(), found.begin(), found.end());
  }
  return true;
}

void AddGenerate(CLI::App* parent, int* status) {
  CLI::App* command = parent->add_subcommand(
      "generate", "write N plausible missions of the convoy family, seeds S, S+1, ...");
  struct Arguments {
    uint64_t seed = 1;
    int count = 1;
    std::string out;
  };
  auto arguments = std::make_shared<Arguments>();
  command->add_option("--seed", arguments->seed, "seed of the first mission")
      ->capture_default_str();
  command->add_option("--count", arguments->count, "missions")->capture_default_str();
  command->add_option("--out", arguments->out, "output directory (created)")->required();
  command->callback([arguments, status] {
    if (arguments->count < 1) {
      std::cerr << "mtmr mission generate: --count must be >= 1\n";
      *status = 2;
      return;
    }
    const sim::MissionGeneratorOptions options;
    std::vector<std::pair<std::string, std::string>> files;
    std::vector<int> attempts;  // the draw that was plausible
    for (int i = 0; i < arguments->count; ++i) {
      const uint64_t seed = arguments->seed + static_cast<uint64_t>(i);
      std::string error;
      const std::optional<sim::GeneratedMission> mission =
          sim::GenerateMission(seed, options, &error);
      if (!mission) {
        std::cerr << "mtmr mission generate: " << error << "\n";
        *status = 1;
        return;
      }
      char name[64];
      std::snprintf(name, sizeof name, "mission-%04llu.yaml",
                    static_cast<unsigned long long>(seed));
      files.push_back({(std::filesystem::path(arguments->out) / name).string(), mission->yaml});
      attempts.push_back(mission->attempts);
    }
    std::error_code ec;
    std::filesystem::create_directories(arguments->out, ec);
    std::string error;
    if (ec || !internal::WriteFilesAtomically(files, &error)) {
      std::cerr << "mtmr mission generate: " << (ec ? ec.message() : error) << "\n";
      *status = 1;
      return;
    }
    for (size_t i = 0; i < files.size(); ++i)
      std::cout << "wrote " << files[i].first << " (draw " << attempts[i] << ")\n";
    *status = 0;
  });
}

void AddCheck(CLI::App* parent, int* status) {
  CLI::App* command = parent->add_subcommand(
      "check", "say why mission files are not plausible (docs/missions.md); exit 1 if one is not");
  auto paths = std::make_shared<std::vector<std::string>>();
  auto margin = std::make_shared<double>(0.0);
  command->add_option("PATH", *paths, "mission files or directories of them")->required();
  command
      ->add_option("--relay-sight-margin", *margin,
                   "the relay's sight lines keep this far from obstacles (metres)")
      ->capture_default_str();
  command->callback([paths, margin, status] {
    std::vector<std::string> files;
    if (!CollectFiles(*paths, &files)) {
      *status = 2;
      return;
    }
    sim::MissionGeneratorOptions options;
    options.relay_sight_margin = *margin;
    std::string message;
    if (!options.IsValid(&message)) {
      std::cerr << "mtmr mission check: " << message << "\n";
      *status = 2;
      return;
    }
    int implausible = 0;
    for (const std::string& file : files) {
      Error error;
      const std::optional<sim::SimulationConfig> config = sim::LoadSimulationConfig(file, &error);
      if (!config) {
        std::cerr << error << "\n";
        *status = 2;
        return;
      }
      const std::vector<std::string> reasons = sim::CheckMission(*config, options);
      std::cout << file << ": " << (reasons.empty() ? "plausible" : "not plausible") << "\n";
      for (const std::string& reason : reasons) std::cout << "  " << reason << "\n";
      implausible += !reasons.empty();
    }
    *status = implausible ? 1 : 0;
  });
}

void AddRun(CLI::App* parent, int* status) {
  CLI::App* command = parent->add_subcommand(
      "run", "simulate every mission and print the table (docs/missions.md)");
  struct Arguments {
    std::vector<std::string> paths;
    std::string controller;
    int jobs = 1;
    std::string csv, missions_csv, out;
    double seconds = 0.0;
  };
  auto arguments = std::make_shared<Arguments>();
  command->add_option("PATH", arguments->paths, "mission files or directories of them")->required();
  command->add_option("--controller", arguments->controller,
                      "YAML file with a controller: mapping, merged key by key into every mission");
  command->add_option("--jobs", arguments->jobs, "missions run at once (same results)")
      ->capture_default_str();
  command->add_option("--csv", arguments->csv, "write the table as CSV");
  command->add_option("--missions-csv", arguments->missions_csv, "write one CSV row per mission");
  command->add_option("--out", arguments->out, "write each mission's NAME-summary.json here");
  command->add_option("--seconds", arguments->seconds,
                      "simulated seconds (default: each file's duration)");
  command->callback([arguments, status] {
    sim::BatchOptions options;
    options.jobs = arguments->jobs;
    options.simulation.seconds = arguments->seconds;
    std::string message;
    if (arguments->seconds < 0.0 || !options.IsValid(&message)) {
      std::cerr << "mtmr mission run: --jobs must be >= 1 and --seconds non-negative\n";
      *status = 2;
      return;
    }
    if (!arguments->controller.empty()) {
      const std::optional<std::string> text = internal::ReadFile(arguments->controller);
      if (!text) {
        std::cerr << arguments->controller << ":0:0: cannot read the file\n";
        *status = 2;
        return;
      }
      options.controller_yaml = *text;
      options.controller_file = arguments->controller;
    }
    std::vector<std::string> files;
    if (!CollectFiles(arguments->paths, &files)) {
      *status = 2;
      return;
    }
    Error error;
    const std::optional<std::vector<sim::MissionRun>> runs =
        sim::RunMissions(files, options, &error);
    if (!runs) {
      std::cerr << error << "\n";
      *status = 2;
      return;
    }
    const sim::MissionTable table = sim::Tabulate(*runs);
    std::vector<std::pair<std::string, std::string>> outputs;
    if (!arguments->csv.empty()) outputs.push_back({arguments->csv, sim::MissionTableCsv(table)});
    if (!arguments->missions_csv.empty())
      outputs.push_back({arguments->missions_csv, sim::MissionRunsCsv(*runs)});
    if (!arguments->out.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(arguments->out, ec);
      for (const sim::MissionRun& run : *runs)
        outputs.push_back(
            {(std::filesystem::path(arguments->out) / (run.name + "-summary.json")).string(),
             sim::SummaryJson(run.summary)});
    }
    if (!internal::WriteFilesAtomically(outputs, &message)) {
      std::cerr << "mtmr mission run: " << message << "\n";
      *status = 1;
      return;
    }
    std::cout << sim::MissionRunsCsv(*runs) << "\n" << table;
    for (const auto& file : outputs) std::cout << "wrote " << file.first << "\n";
    *status = 0;
  });
}

void AddMission(CLI::App& app, int* status) {
  CLI::App* command =
      app.add_subcommand("mission", "generated missions of the convoy family (docs/missions.md)");
  command->require_subcommand(1);
  AddGenerate(command, status);
  AddCheck(command, status);
  AddRun(command, status);
}

const CommandRegistration kMission("mission", &AddMission);

}  // namespace
}  // namespace mtmr
