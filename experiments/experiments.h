// The paper's synthetic evaluation (Fig. 1 and Fig. 2): task generation, the
// experiment configurations, the runner, and CSV / plot output
// (docs/experiments.md).
//
// Example:
//   mtmr::experiments::ExperimentOptions options;   // 100 iterations, seed 1
//   std::string error;
//   std::optional<mtmr::experiments::ExperimentTable> table =
//       mtmr::experiments::RunExperiment("fig1-balanced", options, &error);
//   if (!table) { std::cerr << error << "\n"; return 2; }
//   std::cout << table->ToCsv();
#ifndef MTMR_EXPERIMENTS_EXPERIMENTS_H_
#define MTMR_EXPERIMENTS_EXPERIMENTS_H_

#include <cstdint>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "experiments/random.h"
#include "mtmr/assignment.h"

namespace mtmr {
namespace experiments {

// True when this build has the numeric stage (mtmr_realize), so that the
// numeric-synergy method is available.
bool HaveNumericSynergy();

// How one random problem is generated: a team, and the offers in the order
// they are made.
struct GenerationOptions {
  // Team size.  Default 5.  Must be >= 1 (>= 3 when C3 tasks can occur).
  int vehicles = 5;
  // Monitoring tasks {G(t), R(v, t)}, each with its own new target.
  // Default 3.  Must be >= 0.
  int monitoring_tasks = 3;
  // Centroid tasks {C2} or {C3}.  Default 3.  Must be >= 0.
  int centroid_tasks = 3;
  // A centroid task is over 3 robots with this probability, else over 2.
  // Default 0.5 (the paper does not say).  Must be in [0, 1].
  double centroid3_probability = 0.5;
  // The offers alternate between the kinds, starting with a centroid task
  // ("alternately between centroid and monitoring"); when one kind runs out
  // the rest of the other follows.  false: start with monitoring.
  // Default true.
  bool centroid_first = true;

  // Physical data, read only by numeric synergy.  Every position is drawn
  // whether or not it is used, so the symbolic results do not depend on it.
  // The workspace is the square [0, world_size]^2 (metres).  Default 100.
  double world_size = 100.0;
  // Robot starts and targets are uniform in the workspace; centroid points
  // uniform in its central [margin, size - margin]^2 with margin =
  // world_size / 4, so that a coalition can reach them.
  // Monitoring range (metres).  Default 15.  Must be > 0.
  double monitoring_range = 15.0;
  // Monitoring needs a clear sight line.  Default true.
  bool line_of_sight = true;
  // Centroid tolerance (metres).  Default 5.  Must be > 0.
  double centroid_tolerance = 5.0;
  // Random axis-aligned square obstacles of this side (metres), uniform in
  // the workspace, drawn first; robot starts and targets are redrawn until
  // they lie outside every obstacle (starts by a robot diameter, targets by
  // 1 m).  Default 2 obstacles of side 10.  Must be >= 0, and the side in
  // (0, world_size / 2).
  int obstacles = 2;
  double obstacle_size = 10.0;
  // Robot radius (metres).  Default 0.5.  Must be > 0.
  double robot_radius = 0.5;

  bool IsValid(std::string* error) const;
};

// One generated problem.
struct Problem {
  Team team;                     // robots v1..vN (with starts), targets t*
  std::vector<TaskOffer> offers; // in offer order, ids o1, o2, ...
};
bool operator==(const Problem& a, const Problem& b);
std::ostream& operator<<(std::ostream& os, const Problem& problem);

// Draws one problem.  Asserts options.IsValid().
Problem GenerateProblem(const GenerationOptions& options, Random* random);

// The methods a figure compares, in column order.
enum class Method {
  kBaseline,  // single-tasking
  kSynergy,   // symbolic synergy (ExperimentOptions::method decides the checker)
  kOptimal,   // the best any compatible assignment of the same offers takes
  kNumeric,   // numeric synergy: Realize finds positions (needs mtmr_realize)
};
const char* MethodName(Method method);  // "baseline", "synergy", "optimal", "numeric"

// Task counts of one Fig. 1 configuration, as multiples of the team size n:
// count = max(1, floor(factor * n)).
struct TaskCounts {
  double monitoring_per_vehicle = 0.5;
  double centroid_per_vehicle = 0.5;

  int Monitoring(int vehicles) const;
  int Centroid(int vehicles) const;
};

struct ExperimentOptions {
  // Iterations (random problems) per figure, or per x value for fig2-ratio.
  // Default 100 (the paper's).  Must be >= 1.
  int iterations = 100;
  // Seed of everything random.  Default 1.
  uint64_t seed = 1;
  // The checker the synergy rule consults: kExact (IncrementalChecker) or
  // kGraph (the paper's graph checker, from scratch per candidate).
  // Default kExact.  kCustom is not allowed.
  SettingTest method = SettingTest::kExact;
  // The order in which coalitions are tried.  Default kLeastLoaded.
  CoalitionPreference preference = CoalitionPreference::kLeastLoaded;
  // Add the numeric-synergy column (needs HaveNumericSynergy()).  Default
  // false: it costs a Realize call per coalition tried (milliseconds each),
  // minutes for `all` where the symbolic methods take seconds.
  bool numeric = false;
  // Numeric synergy: coalitions tried per offer, in preference order, before
  // it is declined (each try is one Realize call).  Default 4.  Must be >= 1.
  int numeric_max_candidates = 4;
  // Numeric synergy: Realize starts per call.  Default 1.  Must be >= 1.
  int numeric_max_starts = 1;
  // Numeric synergy: Ceres iterations per phase.  Default 50.  Must be >= 1.
  int numeric_max_iterations = 50;
  // fig2-ratio: numeric synergy runs on the first numeric_ratio_iterations
  // iterations of each ratio only (26 ratios make it the costliest figure);
  // 0 = all.  Fig. 1 and fig2-growth always run it on every iteration.
  // Default 20.  Must be >= 0.
  int numeric_ratio_iterations = 20;

  // Fig. 1: the team size of each iteration is uniform in
  // [min_vehicles, max_vehicles].  Default 3 and 7.  3 <= min <= max <= 12.
  int min_vehicles = 3;
  int max_vehicles = 7;
  // Fig. 1 configurations.  fig1-balanced: both counts half the team
  // (floor(n/2) each); fig1-monitoring-heavy: 2n monitoring, floor(n/2)
  // centroid; fig1-saturated: 2n of each.
  TaskCounts balanced = {0.5, 0.5};
  TaskCounts monitoring_heavy = {2.0, 0.5};
  TaskCounts saturated = {2.0, 2.0};
  // Fig. 2: the team size.  Default 7 (the largest of Fig. 1).  3..12.
  int fig2_vehicles = 7;
  // Fig. 2: the number of tasks.  Default 25 (the paper's, bottom).  >= 1.
  // fig2-growth offers floor(tasks/2) monitoring and the rest centroid tasks,
  // alternately, and reports the tasks assigned after each offer.
  int fig2_tasks = 25;
  // Everything else about a problem (centroid sizes, physical data).
  GenerationOptions generation;

  // Problems are evaluated on this many threads at once; 0 = one per core
  // (std::thread::hardware_concurrency).  The tables do not depend on it:
  // every problem has its own seed and results are gathered in order.
  // Default 0.  Must be >= 0.
  int threads = 0;

  // Called after each unit of work with (done, total), from one thread at a
  // time (not always the caller's); may be empty.
  std::function<void(int64_t, int64_t)> progress;

  bool IsValid(std::string* error) const;
};

// One figure's numbers: one row per x value, the mean and sample standard
// deviation (0 for a single sample) of the tasks assigned, per method.
struct ExperimentTable {
  std::string name;      // "fig1-balanced"
  std::string title;     // plot title
  std::string x_column;  // CSV header of the x value: "vehicles"
  std::string x_label;   // plot axis label
  std::vector<Method> methods;
  std::string synergy_test;  // "exact" or "graph": the checker synergy used
  struct Row {
    int x = 0;
    std::vector<double> mean;  // per method
    std::vector<double> std;   // per method
    std::vector<int> samples;  // per method (numeric may have fewer)
  };
  std::vector<Row> rows;
  // Free-text lines saying how the table was made (parameters).
  std::vector<std::string> notes;

  // Header "x_column,baseline_mean,baseline_std,...,samples" (and
  // ",numeric_samples" with the numeric column), then one line per row;
  // numbers with 4 decimals.  Same table, same bytes.
  std::string ToCsv() const;
};

// "fig1-balanced", "fig1-monitoring-heavy", "fig1-saturated", "fig2-growth",
// "fig2-ratio" (not "all").
const std::vector<std::string>& ExperimentNames();

// Runs one experiment.  nullopt and *error on an unknown name or invalid
// options.  Deterministic: the same name and options give the same table.
std::optional<ExperimentTable> RunExperiment(const std::string& name,
                                             const ExperimentOptions& options,
                                             std::string* error);

// The number of progress units RunExperiment reports for `name`.
int64_t ExperimentWork(const std::string& name, const ExperimentOptions& options);


struct PlotOptions {
  // The interpreter.  Default /usr/bin/python3 (environment MTMR_PYTHON
  // overrides).
  std::string python = "/usr/bin/python3";
  // The script.  Default the source tree's experiments/plot.py (environment
  // MTMR_PLOT_SCRIPT overrides).
  std::string script;
};
// The defaults, with the environment overrides applied.
PlotOptions DefaultPlotOptions();

// Draws `csv_path` (written from `table`) to `prefix`.png and `prefix`.svg
// with plot.py.  false and *message when the plot could not be made (no
// python, no matplotlib, the script failed); the CSV is untouched.
bool PlotTable(const ExperimentTable& table, const std::string& csv_path,
               const std::string& prefix, const PlotOptions& options,
               std::string* message);

// One plot of PlotTables.  `table` must outlive the call.
struct PlotJob {
  const ExperimentTable* table = nullptr;
  std::string csv_path;
  std::string prefix;
};
// PlotTable for several tables with one interpreter start (importing
// matplotlib is most of a plot's cost).  The job list goes to plot.py in a
// temporary JSON file beside the first prefix, removed afterwards.
bool PlotTables(const std::vector<PlotJob>& jobs, const PlotOptions& options,
                std::string* message);

}  // namespace experiments
}  // namespace mtmr

#endif  // MTMR_EXPERIMENTS_EXPERIMENTS_H_
