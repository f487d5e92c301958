// The paper's experiment configurations (Fig. 1, Fig. 2) and the runner: each
// problem assigned by every method, the counts gathered into a table.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "experiments/experiments.h"
#include "experiments/statistics.h"

#ifdef MTMR_HAVE_REALIZE
#include "mtmr/realize.h"
#endif

namespace mtmr {
namespace experiments {

bool HaveNumericSynergy() {
#ifdef MTMR_HAVE_REALIZE
  return true;
#else
  return false;
#endif
}

const char* MethodName(Method method) {
  switch (method) {
    case Method::kBaseline: return "baseline";
    case Method::kSynergy: return "synergy";
    case Method::kOptimal: return "optimal";
    case Method::kNumeric: return "numeric";
  }
  return "?";
}

int TaskCounts::Monitoring(int vehicles) const {
  return std::max(1, static_cast<int>(std::floor(monitoring_per_vehicle * vehicles + 1e-9)));
}
int TaskCounts::Centroid(int vehicles) const {
  return std::max(1, static_cast<int>(std::floor(centroid_per_vehicle * vehicles + 1e-9)));
}

bool ExperimentOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& message) {
    if (error) *error = message;
    return false;
  };
  if (iterations < 1) return fail("--iterations must be >= 1");
  if (method == SettingTest::kCustom) return fail("the synergy method must be exact or graph");
  if (numeric && !HaveNumericSynergy())
    return fail("numeric synergy needs mtmr_realize, which this build lacks");
  if (numeric_max_candidates < 1) return fail("numeric_max_candidates must be >= 1");
  if (numeric_max_starts < 1) return fail("numeric_max_starts must be >= 1");
  if (numeric_max_iterations < 1) return fail("numeric_max_iterations must be >= 1");
  if (numeric_ratio_iterations < 0) return fail("numeric_ratio_iterations must be >= 0");
  if (threads < 0) return fail("threads must be >= 0");
  if (min_vehicles < 3 || min_vehicles > max_vehicles || max_vehicles > 12)
    return fail("vehicles must satisfy 3 <= min <= max <= 12");
  if (fig2_vehicles < 3 || fig2_vehicles > 12) return fail("fig2_vehicles must be in 3..12");
  if (fig2_tasks < 1) return fail("fig2_tasks must be >= 1");
  for (const TaskCounts& c : {balanced, monitoring_heavy, saturated})
    if (!(c.monitoring_per_vehicle >= 0 && c.centroid_per_vehicle >= 0))
      return fail("task counts must be >= 0");
  GenerationOptions g = generation;
  g.vehicles = 3;
  std::string generation_error;
  if (!g.IsValid(&generation_error)) return fail(generation_error);
  return true;
}

const std::vector<std::string>& ExperimentNames() {
  static const std::vector<std::string> names = {"fig1-balanced", "fig1-monitoring-heavy",
                                                 "fig1-saturated", "fig2-growth", "fig2-ratio"};
  return names;
}

namespace {

uint64_t IterationSeed(const ExperimentOptions& options, const std::string& name, int64_t unit) {
  return Mix64(Mix64(options.seed ^ HashName(name)) + static_cast<uint64_t>(unit));
}

std::vector<Method> Methods(const ExperimentOptions& options) {
  std::vector<Method> methods = {Method::kBaseline, Method::kSynergy, Method::kOptimal};
  if (options.numeric) methods.push_back(Method::kNumeric);
  return methods;
}

#ifdef MTMR_HAVE_REALIZE
// Numeric synergy: the candidate setting is acceptable when Realize finds
// positions meeting every task.  Each call starts from the positions of the
// last realized setting of this problem (warm start); no wall-time limit, so
// that the result does not depend on the machine's load.
CustomSettingTest NumericTest(const ExperimentOptions& options) {
  RealizeOptions realize;
  realize.symbolic_cross_check = false;
  realize.max_starts = options.numeric_max_starts;
  realize.max_iterations = options.numeric_max_iterations;
  realize.time_limit = 1e9;
  // The guess is only the first iterate (as before warm starts held): the
  // documented runs' numbers stay those of docs/experiments.md.
  realize.hold_warm_start = false;
  realize.solve_when_proven = false;  // Only the status counts here,
  realize.movement_weight = 0.0;      // not where the robots go,
  realize.max_al_rounds = 2;          // and a decline costs a few rounds only.
  realize.max_side_rounds = 1;
  realize.max_pair_rounds = 2;
  auto last = std::make_shared<std::map<std::string, Vec2>>();
  return [realize, last](const Scenario& setting) {
    RealizeOptions warm = realize;
    warm.initial_positions = *last;
    const Realization r = Realize(setting, warm, nullptr);
    if (r.realized()) *last = r.positions;
    return r.realized();
  };
}
#endif

AssignmentOptions RuleOptions(Method method, const ExperimentOptions& options) {
  AssignmentOptions rule;
  rule.preference = options.preference;
  switch (method) {
    case Method::kBaseline: rule.rule = AssignmentRule::kBaseline; break;
    case Method::kSynergy:
      rule.rule = AssignmentRule::kSynergy;
      rule.test = options.method;
      break;
    case Method::kOptimal: rule.rule = AssignmentRule::kOptimal; break;
    case Method::kNumeric:
      rule.rule = AssignmentRule::kSynergy;
      rule.test = SettingTest::kCustom;
      rule.max_candidates = options.numeric_max_candidates;
#ifdef MTMR_HAVE_REALIZE
      rule.custom_test = NumericTest(options);
#endif
      break;
  }
  return rule;
}

// Tasks assigned by each method on `problem`; with `prefixes`, after each
// offer (optimal: the optimum of each prefix), else after the last.
// Numeric synergy runs only when `numeric` is true; its entry is empty
// otherwise.
std::vector<std::vector<int>> Evaluate(const Problem& problem, const std::vector<Method>& methods,
                                       const ExperimentOptions& options, bool prefixes,
                                       bool numeric) {
  std::vector<std::vector<int>> counts;
  const int offers = static_cast<int>(problem.offers.size());
  for (Method method : methods) {
    std::vector<int> c;
    if (method == Method::kNumeric && !numeric) {
      counts.push_back(c);
      continue;
    }
    const AssignmentOptions rule = RuleOptions(method, options);
    if (method == Method::kOptimal && prefixes) {
      for (int k = 1; k <= offers; ++k) {
        const std::vector<TaskOffer> prefix(problem.offers.begin(), problem.offers.begin() + k);
        c.push_back(Assign(problem.team, prefix, rule, nullptr).assigned());
      }
    } else {
      const AssignmentResult result = Assign(problem.team, problem.offers, rule, nullptr);
      if (prefixes) {
        for (int k = 1; k <= offers; ++k) c.push_back(result.AssignedAfter(k));
      } else {
        c.push_back(result.assigned());
      }
    }
    counts.push_back(c);
  }
  return counts;
}

ExperimentTable::Row MakeRow(int x, const std::vector<std::vector<double>>& samples) {
  ExperimentTable::Row row;
  row.x = x;
  for (const std::vector<double>& s : samples) {
    double mean, std;
    Statistics(s, &mean, &std);
    row.mean.push_back(mean);
    row.std.push_back(std);
    row.samples.push_back(static_cast<int>(s.size()));
  }
  return row;
}

// Appends the counts of one problem to samples[method] (per x: `at`).
void Collect(const std::vector<std::vector<int>>& counts, int at,
             std::vector<std::vector<double>>* samples) {
  for (size_t m = 0; m < counts.size(); ++m)
    if (!counts[m].empty()) (*samples)[m].push_back(counts[m][at]);
}

// What Evaluate gave for one problem, and the row (bucket) it belongs to.
struct Evaluation {
  int bucket = 0;
  std::vector<std::vector<int>> counts;
};

// evaluate(0), ..., evaluate(count - 1) on options.threads threads, in index
// order; progress after each, counted from `done` of `total`.
std::vector<Evaluation> EvaluateAll(int64_t count, const ExperimentOptions& options,
                                    int64_t done, int64_t total,
                                    const std::function<Evaluation(int64_t)>& evaluate) {
  std::vector<Evaluation> results(static_cast<size_t>(count));
  std::atomic<int64_t> next{0};
  std::mutex progress_mutex;
  auto work = [&] {
    for (int64_t i = next++; i < count; i = next++) {
      results[static_cast<size_t>(i)] = evaluate(i);
      std::lock_guard<std::mutex> lock(progress_mutex);
      ++done;
      if (options.progress) options.progress(done, total);
    }
  };
  const int threads = std::max<int64_t>(
      1, std::min<int64_t>(count, options.threads > 0
                                      ? options.threads
                                      : std::max(1u, std::thread::hardware_concurrency())));
  std::vector<std::thread> pool;
  for (int k = 1; k < threads; ++k) pool.emplace_back(work);
  work();
  for (std::thread& thread : pool) thread.join();
  return results;
}

std::string CountsNote(const char* what, const TaskCounts& c) {
  std::ostringstream os;
  os << what << ": monitoring = max(1, floor(" << c.monitoring_per_vehicle
     << " n)), centroid = max(1, floor(" << c.centroid_per_vehicle << " n))";
  return os.str();
}

std::vector<std::string> CommonNotes(const ExperimentOptions& options) {
  std::ostringstream os;
  os << "iterations " << options.iterations << ", seed " << options.seed << ", synergy checker "
     << SettingTestName(options.method) << ", coalition preference "
     << CoalitionPreferenceName(options.preference) << ", C3 probability "
     << options.generation.centroid3_probability << ", offers alternate starting with "
     << (options.generation.centroid_first ? "centroid" : "monitoring");
  std::vector<std::string> notes = {os.str()};
  if (options.numeric) {
    std::ostringstream n;
    n << "numeric synergy: workspace " << options.generation.world_size << " m square, "
      << options.generation.obstacles << " obstacles of " << options.generation.obstacle_size
      << " m, monitoring range " << options.generation.monitoring_range << " m"
      << (options.generation.line_of_sight ? " with sight" : "") << ", centroid tolerance "
      << options.generation.centroid_tolerance << " m, " << options.numeric_max_candidates
      << " coalitions tried per offer, Realize with " << options.numeric_max_starts
      << " start(s) of " << options.numeric_max_iterations
      << " Ceres iterations (warm-started); fig2-ratio: on the first "
      << (options.numeric_ratio_iterations > 0 ? std::to_string(options.numeric_ratio_iterations)
                                               : std::string("all"))
      << " iterations of each ratio";
    notes.push_back(n.str());
  }
  return notes;
}

ExperimentTable RunFig1(const std::string& name, const TaskCounts& counts, const std::string& title,
                        const ExperimentOptions& options) {
  ExperimentTable table;
  table.name = name;
  table.title = title;
  table.x_column = "vehicles";
  table.x_label = "number of vehicles";
  table.methods = Methods(options);
  table.synergy_test = SettingTestName(options.method);
  const int buckets = options.max_vehicles - options.min_vehicles + 1;
  // samples[bucket][method] = tasks assigned per iteration.
  std::vector<std::vector<std::vector<double>>> samples(
      buckets, std::vector<std::vector<double>>(table.methods.size()));
  const std::vector<Evaluation> evaluations =
      EvaluateAll(options.iterations, options, 0, options.iterations, [&](int64_t i) {
        Random random(IterationSeed(options, name, i));
        GenerationOptions g = options.generation;
        g.vehicles =
            static_cast<int>(random.UniformInt(options.min_vehicles, options.max_vehicles));
        g.monitoring_tasks = counts.Monitoring(g.vehicles);
        g.centroid_tasks = counts.Centroid(g.vehicles);
        const Problem problem = GenerateProblem(g, &random);
        return Evaluation{g.vehicles - options.min_vehicles,
                          Evaluate(problem, table.methods, options, false, true)};
      });
  for (const Evaluation& e : evaluations) Collect(e.counts, 0, &samples[e.bucket]);
  for (int b = 0; b < buckets; ++b)
    if (!samples[b][0].empty()) table.rows.push_back(MakeRow(options.min_vehicles + b, samples[b]));
  table.notes = CommonNotes(options);
  table.notes.push_back("team size uniform in " + std::to_string(options.min_vehicles) + ".." +
                        std::to_string(options.max_vehicles) +
                        " per iteration; iterations bucketed by team size");
  table.notes.push_back(CountsNote("tasks for n vehicles", counts));
  return table;
}

ExperimentTable RunFig2Growth(const ExperimentOptions& options) {
  const std::string name = "fig2-growth";
  ExperimentTable table;
  table.name = name;
  table.title = "Tasks assigned as offers grow (" + std::to_string(options.fig2_vehicles) +
                " vehicles)";
  table.x_column = "offers";
  table.x_label = "number of tasks generated (offered)";
  table.methods = Methods(options);
  table.synergy_test = SettingTestName(options.method);
  const int tasks = options.fig2_tasks;
  std::vector<std::vector<std::vector<double>>> samples(
      tasks, std::vector<std::vector<double>>(table.methods.size()));
  const std::vector<Evaluation> evaluations =
      EvaluateAll(options.iterations, options, 0, options.iterations, [&](int64_t i) {
        Random random(IterationSeed(options, name, i));
        GenerationOptions g = options.generation;
        g.vehicles = options.fig2_vehicles;
        g.monitoring_tasks = tasks / 2;
        g.centroid_tasks = tasks - tasks / 2;
        const Problem problem = GenerateProblem(g, &random);
        return Evaluation{0, Evaluate(problem, table.methods, options, true, true)};
      });
  for (const Evaluation& e : evaluations)
    for (int k = 0; k < tasks; ++k) Collect(e.counts, k, &samples[k]);
  for (int k = 0; k < tasks; ++k) table.rows.push_back(MakeRow(k + 1, samples[k]));
  table.notes = CommonNotes(options);
  table.notes.push_back(std::to_string(options.fig2_vehicles) + " vehicles, " +
                        std::to_string(tasks) + " tasks (" + std::to_string(tasks / 2) +
                        " monitoring, " + std::to_string(tasks - tasks / 2) +
                        " centroid) per iteration; row k = tasks assigned after k offers "
                        "(optimal: the optimum of the first k offers)");
  return table;
}

ExperimentTable RunFig2Ratio(const ExperimentOptions& options) {
  const std::string name = "fig2-ratio";
  ExperimentTable table;
  table.name = name;
  const int tasks = options.fig2_tasks;
  table.title = std::to_string(tasks) + " tasks, monitoring:centroid ratio (" +
                std::to_string(options.fig2_vehicles) + " vehicles)";
  table.x_column = "monitoring_tasks";
  table.x_label = "monitoring : centroid tasks";
  table.methods = Methods(options);
  table.synergy_test = SettingTestName(options.method);
  // Unit u: the ratio with tasks - u / iterations monitoring tasks, its
  // iteration u % iterations.
  const int64_t total = static_cast<int64_t>(tasks + 1) * options.iterations;
  const std::vector<Evaluation> evaluations = EvaluateAll(total, options, 0, total, [&](int64_t u) {
    const int monitoring = tasks - static_cast<int>(u / options.iterations);
    const int i = static_cast<int>(u % options.iterations);
    Random random(
        IterationSeed(options, name, static_cast<int64_t>(monitoring) * options.iterations + i));
    GenerationOptions g = options.generation;
    g.vehicles = options.fig2_vehicles;
    g.monitoring_tasks = monitoring;
    g.centroid_tasks = tasks - monitoring;
    const Problem problem = GenerateProblem(g, &random);
    return Evaluation{
        tasks - monitoring,
        Evaluate(problem, table.methods, options, false,
                 options.numeric_ratio_iterations == 0 || i < options.numeric_ratio_iterations)};
  });
  for (int monitoring = tasks; monitoring >= 0; --monitoring) {
    std::vector<std::vector<double>> samples(table.methods.size());
    for (const Evaluation& e : evaluations)
      if (e.bucket == tasks - monitoring) Collect(e.counts, 0, &samples);
    table.rows.push_back(MakeRow(monitoring, samples));
  }
  table.notes = CommonNotes(options);
  table.notes.push_back(std::to_string(options.fig2_vehicles) + " vehicles, " +
                        std::to_string(tasks) + " tasks per iteration, " +
                        std::to_string(options.iterations) + " iterations per ratio");
  return table;
}

}  // namespace

int64_t ExperimentWork(const std::string& name, const ExperimentOptions& options) {
  if (name == "fig2-ratio") return static_cast<int64_t>(options.fig2_tasks + 1) * options.iterations;
  return options.iterations;
}

std::optional<ExperimentTable> RunExperiment(const std::string& name,
                                             const ExperimentOptions& options,
                                             std::string* error) {
  if (!options.IsValid(error)) return std::nullopt;
  if (name == "fig1-balanced")
    return RunFig1(name, options.balanced, "Both task counts half the vehicles", options);
  if (name == "fig1-monitoring-heavy")
    return RunFig1(name, options.monitoring_heavy, "Many more monitoring tasks", options);
  if (name == "fig1-saturated")
    return RunFig1(name, options.saturated, "More tasks of both kinds (saturated)", options);
  if (name == "fig2-growth") return RunFig2Growth(options);
  if (name == "fig2-ratio") return RunFig2Ratio(options);
  std::string names;
  for (const std::string& n : ExperimentNames()) names += (names.empty() ? "" : ", ") + n;
  if (error) *error = "unknown experiment '" + name + "' (expected one of " + names + ", all)";
  return std::nullopt;
}

}  // namespace experiments
}  // namespace mtmr
