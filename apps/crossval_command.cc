// `mtmr crossval`: the cross-validation run of docs/validation.md.
//
//   mtmr crossval --cases 100000 --seed 1 --robots 1:6 --out crossval-out
//
// Draws settings (deterministic from the seed), judges each by the exact
// checker, the graph checker and the numeric stage (on the setting's raw
// version with random values), and writes OUT/agreement.csv,
// OUT/agreement.md and OUT/disagreements/case-N[-numeric].yaml.  Exit status
// 0 when every judge agrees, 1 on any disagreement, 2 on bad arguments or
// when an output cannot be written.
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <cstdint>
#include <iostream>
#include <memory>
#include <string>

#include "apps/commands.h"
#include "validation/crossval.h"
#include "validation/setting.h"

namespace mtmr {
namespace {

bool ParseRange(const std::string& text, int* lo, int* hi) {
  const size_t colon = text.find(':');
  try {
    size_t used = 0;
    if (colon == std::string::npos) {
      *lo = *hi = std::stoi(text, &used);
      return used == text.size();
    }
    const std::string a = text.substr(0, colon), b = text.substr(colon + 1);
    *lo = std::stoi(a, &used);
    if (used != a.size()) return false;
    *hi = std::stoi(b, &used);
    return used == b.size();
  } catch (const std::exception&) {
    return false;
  }
}

void AddCrossval(CLI::App& app, int* status) {
  CLI::App* command = app.add_subcommand(
      "crossval", "cross-validate the exact, graph and numeric judges on random settings");
  struct Arguments {
    int64_t cases = 1000;
    uint64_t seed = 1;
    std::string robots = "1:6";
    int max_targets = 3;
    int max_tasks = 6;
    int numeric_every = 1;
    int max_graph_nodes = 200000;
    bool no_numeric = false;
    std::string domain;
    std::string inference = "semantic";
    std::string deep_rules = "single";
    std::string out;
  };
  auto a = std::make_shared<Arguments>();
  command->add_option("--cases", a->cases, "number of settings (default 1000)")
      ->check(CLI::Range(int64_t{1}, int64_t{1} << 40));
  command->add_option("--seed", a->seed, "seed of the draw (default 1)");
  command->add_option("--robots", a->robots, "robot count range MIN:MAX (default 1:6)");
  command->add_option("--targets", a->max_targets, "largest target count (default 3)")
      ->check(CLI::Range(0, 50));
  command->add_option("--tasks", a->max_tasks, "largest task count (default 6)")
      ->check(CLI::Range(1, 100));
  command->add_option("--numeric-every", a->numeric_every,
                      "run the numeric judge on every k-th setting only (default 1)")
      ->check(CLI::Range(1, 1000000));
  command->add_flag("--no-numeric", a->no_numeric, "skip the numeric judge");
  command->add_option("--graph-max-nodes", a->max_graph_nodes,
                      "graph checker node limit (default 200000)")
      ->check(CLI::Range(1, 100000000));
  command->add_option("--domain", a->domain,
                      "rules for the graph checker: a domain file with the uav types "
                      "(default: the builtin uav domain)");
  command->add_option("--inference", a->inference,
                      "graph checker's intersection test: semantic (default) or rules")
      ->check(CLI::IsMember({"semantic", "rules"}));
  command->add_option("--deep-rules", a->deep_rules,
                      "graph checker: the nodes the rules of more than 4 premises or 6 "
                      "variables join: single (default, single-constraint nodes) or all")
      ->check(CLI::IsMember({"single", "all"}));
  command->add_option("--out", a->out, "write agreement.csv, agreement.md, disagreements/ here");
  command->callback([a, status] {
    validation::CrossvalOptions options;
    options.cases = a->cases;
    options.seed = a->seed;
    if (!ParseRange(a->robots, &options.draw.min_robots, &options.draw.max_robots) ||
        options.draw.min_robots < 1 || options.draw.min_robots > options.draw.max_robots ||
        options.draw.max_robots > 64) {
      std::cerr << "crossval: --robots must be MIN:MAX with 1 <= MIN <= MAX <= 64, not '"
                << a->robots << "'\n";
      *status = 2;
      return;
    }
    options.draw.max_targets = a->max_targets;
    options.draw.max_tasks = a->max_tasks;
    options.numeric_every = a->numeric_every;
    options.judge.run_numeric = !a->no_numeric;
    options.judge.max_graph_nodes = a->max_graph_nodes;
    options.judge.inference = a->inference == "rules" ? CheckOptions::InferenceTest::kRuleClosure
                                                      : CheckOptions::InferenceTest::kSemantic;
    options.judge.deep_rules = a->deep_rules == "all" ? CheckOptions::DeepRules::kAllNodes
                                                      : CheckOptions::DeepRules::kSingleConstraint;
    if (!a->domain.empty()) {
      Error error;
      std::optional<Domain> domain = validation::LoadGraphDomain(a->domain, &error);
      if (!domain) {
        std::cerr << error << "\n";
        *status = 2;
        return;
      }
      options.judge.graph_domain = std::move(*domain);
    }
    options.out_dir = a->out;
    options.command = "mtmr crossval --cases " + std::to_string(a->cases) + " --seed " +
                      std::to_string(a->seed) + " --robots " + a->robots + " --targets " +
                      std::to_string(a->max_targets) + " --tasks " +
                      std::to_string(a->max_tasks) +
                      (a->numeric_every > 1 ? " --numeric-every " + std::to_string(a->numeric_every)
                                            : std::string()) +
                      (a->no_numeric ? " --no-numeric" : "") +
                      (a->max_graph_nodes != 200000
                           ? " --graph-max-nodes " + std::to_string(a->max_graph_nodes)
                           : std::string()) +
                      (a->domain.empty() ? std::string() : " --domain " + a->domain) +
                      (a->inference != "semantic" ? " --inference " + a->inference
                                                  : std::string()) +
                      (a->deep_rules != "single" ? " --deep-rules " + a->deep_rules
                                                 : std::string()) +
                      (a->out.empty() ? std::string() : " --out " + a->out);
    std::string error;
    const validation::CrossvalReport report = validation::RunCrossval(
        options, ::isatty(STDERR_FILENO) == 1 ? &std::cerr : nullptr, &error);
    if (!error.empty()) {
      std::cerr << "crossval: " << error << "\n";
      *status = 2;
      return;
    }
    std::cout << report.Markdown();
    for (const std::string& file : report.files) std::cout << "wrote " << file << "\n";
    *status = report.disagreements == 0 ? 0 : 1;
  });
}

const CommandRegistration kCrossval("crossval", &AddCrossval);

}  // namespace
}  // namespace mtmr
