// The cross-validation run behind `mtmr crossval` (docs/validation.md):
// random settings judged by the exact checker, the graph checker and the
// numeric stage, with a table of agreement and every disagreement written as
// a scenario file.
//
// Example:
//   mtmr::validation::CrossvalOptions options;
//   options.cases = 1000;
//   mtmr::validation::CrossvalReport report = mtmr::validation::RunCrossval(options, nullptr);
//   std::cout << report.Markdown();
#ifndef MTMR_VALIDATION_CROSSVAL_H_
#define MTMR_VALIDATION_CROSSVAL_H_

#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "validation/setting.h"

namespace mtmr {
namespace validation {

struct CrossvalOptions {
  int64_t cases = 1000;
  uint64_t seed = 1;
  DrawOptions draw;
  JudgeOptions judge;
  // Run the numeric judge on every k-th case only (1: all).
  int numeric_every = 1;
  // Write agreement.csv, agreement.md and disagreements/ here ("" = nowhere).
  std::string out_dir;
  // The command line, recorded in the markdown.
  std::string command;
};

struct JudgeTiming {
  int64_t runs = 0;
  double total_seconds = 0.0;
  double max_seconds = 0.0;
  void Add(double seconds);
};

struct CrossvalReport {
  CrossvalOptions options;
  int64_t cases = 0;
  // Combination ("compatible/compatible/realized") -> count.
  std::map<std::string, int64_t> combinations;
  int64_t disagreements = 0;
  int64_t undecided = 0;
  JudgeTiming exact, graph, numeric;
  double wall_seconds = 0.0;
  // Case numbers of the disagreeing settings, and the files written.
  std::vector<int64_t> disagreeing_cases;
  std::vector<std::string> files;

  std::string Csv() const;
  std::string Markdown() const;
};

// The setting of case `index` of a run with `seed` (deterministic), and its
// numeric version.
Scenario CrossvalSetting(uint64_t seed, int64_t index, const DrawOptions& draw);
Scenario CrossvalNumericSetting(const Scenario& setting, uint64_t seed, int64_t index);

// Judges case `index` of the run `options` describes, exactly as RunCrossval
// does (the numeric judge only on every options.numeric_every-th case).
// Cases are independent, so a run may be split over processes and machines
// (python/mtmr/crossval.py) and merged with AddCrossvalCase.  `setting` and
// `numeric` (may be null) receive the case's scenarios.
Judgement JudgeCrossvalCase(const CrossvalOptions& options, int64_t index,
                            Scenario* setting = nullptr, Scenario* numeric = nullptr);
// Counts case `index`'s judgement into `report` as RunCrossval does.
void AddCrossvalCase(int64_t index, const Judgement& judgement, CrossvalReport* report);
// The text of disagreements/case-N.yaml (N = index) for `scenario`: a comment
// line naming the seed, the case and the combination, then its YAML.
std::string DisagreementFileText(uint64_t seed, int64_t index, const Judgement& judgement,
                                 const Scenario& scenario);

// Runs the cross-validation.  `progress` (may be null) receives a
// carriage-return progress line now and then.  Returns the report; files are
// written when options.out_dir is set (errors go to *error, if not null).
CrossvalReport RunCrossval(const CrossvalOptions& options, std::ostream* progress,
                           std::string* error = nullptr);

}  // namespace validation
}  // namespace mtmr

#endif  // MTMR_VALIDATION_CROSSVAL_H_
