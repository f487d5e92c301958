#include "validation/crossval.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "core/file_util.h"

namespace mtmr {
namespace validation {

void JudgeTiming::Add(double seconds) {
  ++runs;
  total_seconds += seconds;
  max_seconds = std::max(max_seconds, seconds);
}

namespace {

uint64_t CaseSeed(uint64_t seed, int64_t index) {
  return Mix64(Mix64(seed) ^ static_cast<uint64_t>(index));
}

std::string Fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::stringstream in(s);
  std::string part;
  while (std::getline(in, part, sep)) parts.push_back(part);
  return parts;
}


}  // namespace

Scenario CrossvalSetting(uint64_t seed, int64_t index, const DrawOptions& draw) {
  Random random(CaseSeed(seed, index));
  return BuildSetting(DrawSetting(random, draw));
}

Scenario CrossvalNumericSetting(const Scenario& setting, uint64_t seed, int64_t index) {
  return WithRandomValues(setting, Mix64(CaseSeed(seed, index)));
}

std::string CrossvalReport::Csv() const {
  std::string csv = "exact,graph,numeric,count\n";
  for (const auto& [combination, count] : combinations) {
    const std::vector<std::string> p = Split(combination, '/');
    csv += p[0] + "," + p[1] + "," + p[2] + "," + std::to_string(count) + "\n";
  }
  return csv;
}

std::string CrossvalReport::Markdown() const {
  std::ostringstream md;
  if (!options.command.empty()) md << "Command: `" << options.command << "`\n\n";
  md << cases << " settings (seed " << options.seed << ", " << options.draw.min_robots << " to "
     << options.draw.max_robots << " robots, up to " << options.draw.max_targets << " targets and "
     << options.draw.max_tasks << " tasks); numeric judge on "
     << (options.numeric_every <= 1 ? std::string("every setting")
                                    : "every " + std::to_string(options.numeric_every) + "th setting")
     << " (" << numeric.runs << " runs). Disagreements: " << disagreements
     << "; graph checker undecided (limit " << options.judge.max_graph_nodes
     << " nodes): " << undecided << ".\n\n";
  md << "| exact | graph | numeric | count | agree |\n|---|---|---|---:|---|\n";
  for (const auto& [combination, count] : combinations) {
    const std::vector<std::string> p = Split(combination, '/');
    bool agree = p[1] == p[0] || p[1] == "limit_reached";
    if (p[2] != "-") agree = agree && ((p[2] == "realized") == (p[0] == "compatible"));
    md << "| " << p[0] << " | " << p[1] << " | " << p[2] << " | " << count << " | "
       << (agree ? (p[1] == "limit_reached" ? "undecided" : "yes") : "**no**") << " |\n";
  }
  md << "\n| judge | runs | total s | mean us | max ms |\n|---|---:|---:|---:|---:|\n";
  auto row = [&](const char* name, const JudgeTiming& t) {
    md << "| " << name << " | " << t.runs << " | " << Fixed(t.total_seconds, 2) << " | "
       << Fixed(t.runs ? 1e6 * t.total_seconds / t.runs : 0.0, 1) << " | "
       << Fixed(1e3 * t.max_seconds, 2) << " |\n";
  };
  row("exact", exact);
  row("graph", graph);
  row("numeric", numeric);
  md << "\nWall time " << Fixed(wall_seconds, 1) << " s.\n";
  return md.str();
}

Judgement JudgeCrossvalCase(const CrossvalOptions& options, int64_t index, Scenario* setting,
                            Scenario* numeric) {
  const int every = std::max(1, options.numeric_every);
  Scenario drawn = CrossvalSetting(options.seed, index, options.draw);
  JudgeOptions judge = options.judge;
  judge.run_numeric = options.judge.run_numeric && index % every == 0;
  Scenario numeric_setting;
  if (judge.run_numeric) numeric_setting = CrossvalNumericSetting(drawn, options.seed, index);
  const Judgement j = JudgeSetting(drawn, numeric_setting, judge);
  if (setting) *setting = std::move(drawn);
  if (numeric) *numeric = std::move(numeric_setting);
  return j;
}

void AddCrossvalCase(int64_t index, const Judgement& j, CrossvalReport* report) {
  ++report->cases;
  ++report->combinations[j.Combination()];
  report->exact.Add(j.exact_seconds);
  report->graph.Add(j.graph_seconds);
  if (j.numeric_run) report->numeric.Add(j.numeric_seconds);
  if (j.Undecided()) ++report->undecided;
  if (j.Disagrees()) {
    ++report->disagreements;
    report->disagreeing_cases.push_back(index);
  }
}

std::string DisagreementFileText(uint64_t seed, int64_t index, const Judgement& judgement,
                                 const Scenario& scenario) {
  return "# mtmr crossval --seed " + std::to_string(seed) + ", case " + std::to_string(index) +
         ": exact/graph/numeric = " + judgement.Combination() + "\n" + ScenarioToYaml(scenario);
}

CrossvalReport RunCrossval(const CrossvalOptions& options, std::ostream* progress,
                           std::string* error) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  CrossvalReport report;
  report.options = options;
  std::string disagreement_dir;
  if (!options.out_dir.empty()) {
    std::error_code ec;
    disagreement_dir = options.out_dir + "/disagreements";
    std::filesystem::create_directories(disagreement_dir, ec);
    if (ec) {
      if (error) *error = "cannot create " + disagreement_dir + ": " + ec.message();
      return report;
    }
    // Idempotent: a rerun replaces the previous run's disagreements.
    for (const auto& entry : std::filesystem::directory_iterator(disagreement_dir, ec)) {
      if (entry.path().extension() == ".yaml") std::filesystem::remove(entry.path(), ec);
    }
  }
  for (int64_t i = 0; i < options.cases; ++i) {
    Scenario setting, numeric;
    const Judgement j = JudgeCrossvalCase(options, i, &setting, &numeric);
    AddCrossvalCase(i, j, &report);
    if (j.Disagrees()) {
      if (!disagreement_dir.empty()) {
        const std::string base = disagreement_dir + "/case-" + std::to_string(i);
        if (internal::WriteFileAtomically(
                base + ".yaml", DisagreementFileText(options.seed, i, j, setting), error))
          report.files.push_back(base + ".yaml");
        if (j.numeric_run &&
            internal::WriteFileAtomically(base + "-numeric.yaml",
                                          DisagreementFileText(options.seed, i, j, numeric),
                                          error))
          report.files.push_back(base + "-numeric.yaml");
      }
    }
    if (progress && ((i + 1) % 500 == 0 || i + 1 == options.cases)) {
      *progress << "\rcrossval: " << (i + 1) << "/" << options.cases << " settings, "
                << report.disagreements << " disagreements" << std::flush;
      if (i + 1 == options.cases) *progress << "\n";
    }
  }
  report.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  if (!options.out_dir.empty()) {
    internal::WriteFileAtomically(options.out_dir + "/agreement.csv", report.Csv(), error);
    internal::WriteFileAtomically(options.out_dir + "/agreement.md", report.Markdown(), error);
  }
  return report;
}

}  // namespace validation
}  // namespace mtmr
