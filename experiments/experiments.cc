#include "experiments/experiments.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "core/expects.h"

#ifdef MTMR_HAVE_REALIZE
#include "mtmr/realize.h"
#endif

extern char** environ;

namespace mtmr {
namespace experiments {

using internal::Expects;

bool HaveNumericSynergy() {
#ifdef MTMR_HAVE_REALIZE
  return true;
#else
  return false;
#endif
}

// ---------------------------------------------------------------------------
// Generation.

bool GenerationOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& message) {
    if (error) *error = "generation options: " + message;
    return false;
  };
  if (vehicles < 1) return fail("vehicles must be >= 1");
  if (monitoring_tasks < 0 || centroid_tasks < 0) return fail("task counts must be >= 0");
  if (!(centroid3_probability >= 0.0 && centroid3_probability <= 1.0))
    return fail("centroid3_probability must be in [0, 1]");
  if (centroid_tasks > 0 && vehicles < 3 && centroid3_probability > 0.0)
    return fail("C3 tasks need at least 3 vehicles");
  if (centroid_tasks > 0 && vehicles < 2) return fail("centroid tasks need at least 2 vehicles");
  if (!(world_size > 0.0 && std::isfinite(world_size))) return fail("world_size must be > 0");
  if (!(monitoring_range > 0.0)) return fail("monitoring_range must be > 0");
  if (!(centroid_tolerance > 0.0)) return fail("centroid_tolerance must be > 0");
  if (obstacles < 0) return fail("obstacles must be >= 0");
  if (!(obstacle_size > 0.0 && obstacle_size < world_size / 2))
    return fail("obstacle_size must be in (0, world_size / 2)");
  if (!(robot_radius > 0.0)) return fail("robot_radius must be > 0");
  return true;
}

bool operator==(const Problem& a, const Problem& b) {
  if (a.offers != b.offers || a.team.robots.size() != b.team.robots.size() ||
      a.team.targets.size() != b.team.targets.size() ||
      a.team.obstacles.size() != b.team.obstacles.size())
    return false;
  for (size_t i = 0; i < a.team.robots.size(); ++i)
    if (a.team.robots[i].id != b.team.robots[i].id || a.team.robots[i].start != b.team.robots[i].start)
      return false;
  for (size_t i = 0; i < a.team.targets.size(); ++i)
    if (a.team.targets[i].id != b.team.targets[i].id ||
        a.team.targets[i].position != b.team.targets[i].position)
      return false;
  for (size_t i = 0; i < a.team.obstacles.size(); ++i)
    if (a.team.obstacles[i].polygon != b.team.obstacles[i].polygon) return false;
  return true;
}

std::ostream& operator<<(std::ostream& os, const Problem& problem) {
  os << problem.team.size() << " robots, " << problem.offers.size() << " offers:";
  for (const TaskOffer& offer : problem.offers) os << "\n  " << offer;
  return os;
}

namespace {

bool InsideSquare(Vec2 p, const Obstacle& o, double margin) {
  const Vec2 lo = o.polygon[0], hi = o.polygon[2];
  return p.x > lo.x - margin && p.x < hi.x + margin && p.y > lo.y - margin &&
         p.y < hi.y + margin;
}

// A point uniform in [lo, hi]^2 outside every obstacle (by `margin`), by
// rejection; after 1000 tries the last draw is kept.
Vec2 FreePoint(double lo, double hi, const std::vector<Obstacle>& obstacles, double margin,
               Random* random) {
  Vec2 p;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    p = {random->UniformReal(lo, hi), random->UniformReal(lo, hi)};
    bool free = true;
    for (const Obstacle& o : obstacles) free = free && !InsideSquare(p, o, margin);
    if (free) break;
  }
  return p;
}

}  // namespace

Problem GenerateProblem(const GenerationOptions& options, Random* random) {
  std::string error;
  Expects(options.IsValid(&error), "GenerateProblem: invalid options");
  Problem problem;
  Team& team = problem.team;
  const double size = options.world_size;
  team.workspace = Workspace{{0.0, 0.0}, {size, size}};
  for (int k = 0; k < options.obstacles; ++k) {
    const double x = random->UniformReal(0.0, size - options.obstacle_size);
    const double y = random->UniformReal(0.0, size - options.obstacle_size);
    const double s = options.obstacle_size;
    Obstacle o;
    o.id = "b" + std::to_string(k + 1);
    o.polygon = {{x, y}, {x + s, y}, {x + s, y + s}, {x, y + s}};  // counter-clockwise
    team.obstacles.push_back(o);
  }
  const double clearance = 2.0 * options.robot_radius;
  for (int k = 0; k < options.vehicles; ++k) {
    Robot robot;
    robot.id = "v" + std::to_string(k + 1);
    robot.radius = options.robot_radius;
    robot.start = FreePoint(clearance, size - clearance, team.obstacles, clearance, random);
    team.robots.push_back(robot);
  }
  // The kinds in offer order.
  std::vector<OfferKind> kinds;
  int monitoring = options.monitoring_tasks, centroid = options.centroid_tasks;
  bool centroid_turn = options.centroid_first;
  while (monitoring + centroid > 0) {
    if ((centroid_turn && centroid > 0) || monitoring == 0) {
      kinds.push_back(OfferKind::kCentroid);
      --centroid;
    } else {
      kinds.push_back(OfferKind::kMonitoring);
      --monitoring;
    }
    centroid_turn = !centroid_turn;
  }
  const double margin = size / 4.0;
  for (size_t k = 0; k < kinds.size(); ++k) {
    const std::string number = std::to_string(k + 1);
    TaskOffer offer;
    offer.id = "o" + number;
    offer.kind = kinds[k];
    if (kinds[k] == OfferKind::kMonitoring) {
      offer.coalition_size = 1;
      offer.target = "t" + number;
      offer.range = options.monitoring_range;
      offer.line_of_sight = options.line_of_sight;
      Target target;
      target.id = offer.target;
      target.position = FreePoint(0.0, size, team.obstacles, 1.0, random);
      team.targets.push_back(target);
    } else {
      offer.coalition_size = random->Bernoulli(options.centroid3_probability) ? 3 : 2;
      offer.at_point = Vec2{random->UniformReal(margin, size - margin),
                            random->UniformReal(margin, size - margin)};
      offer.tolerance = options.centroid_tolerance;
    }
    problem.offers.push_back(offer);
  }
  return problem;
}

// ---------------------------------------------------------------------------
// Configurations and the runner.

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

std::string Format(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.4f", value);
  return buffer;
}

// Mean and sample standard deviation.
void Statistics(const std::vector<double>& values, double* mean, double* std) {
  *mean = 0.0;
  *std = 0.0;
  if (values.empty()) return;
  double sum = 0.0;
  for (double v : values) sum += v;
  *mean = sum / values.size();
  if (values.size() < 2) return;
  double squares = 0.0;
  for (double v : values) squares += (v - *mean) * (v - *mean);
  *std = std::sqrt(squares / (values.size() - 1));
}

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
  realize.max_seconds = 1e9;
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

void Progress(const ExperimentOptions& options, int64_t done, int64_t total) {
  if (options.progress) options.progress(done, total);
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
  for (int i = 0; i < options.iterations; ++i) {
    Random random(IterationSeed(options, name, i));
    GenerationOptions g = options.generation;
    g.vehicles = static_cast<int>(random.UniformInt(options.min_vehicles, options.max_vehicles));
    g.monitoring_tasks = counts.Monitoring(g.vehicles);
    g.centroid_tasks = counts.Centroid(g.vehicles);
    const Problem problem = GenerateProblem(g, &random);
    const std::vector<std::vector<int>> result =
        Evaluate(problem, table.methods, options, false, true);
    Collect(result, 0, &samples[g.vehicles - options.min_vehicles]);
    Progress(options, i + 1, options.iterations);
  }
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
  for (int i = 0; i < options.iterations; ++i) {
    Random random(IterationSeed(options, name, i));
    GenerationOptions g = options.generation;
    g.vehicles = options.fig2_vehicles;
    g.monitoring_tasks = tasks / 2;
    g.centroid_tasks = tasks - tasks / 2;
    const Problem problem = GenerateProblem(g, &random);
    const std::vector<std::vector<int>> result = Evaluate(problem, table.methods, options, true, true);
    for (int k = 0; k < tasks; ++k) Collect(result, k, &samples[k]);
    Progress(options, i + 1, options.iterations);
  }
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
  const int64_t total = static_cast<int64_t>(tasks + 1) * options.iterations;
  int64_t done = 0;
  for (int monitoring = tasks; monitoring >= 0; --monitoring) {
    std::vector<std::vector<double>> samples(table.methods.size());
    for (int i = 0; i < options.iterations; ++i) {
      Random random(IterationSeed(options, name,
                                  static_cast<int64_t>(monitoring) * options.iterations + i));
      GenerationOptions g = options.generation;
      g.vehicles = options.fig2_vehicles;
      g.monitoring_tasks = monitoring;
      g.centroid_tasks = tasks - monitoring;
      const Problem problem = GenerateProblem(g, &random);
      const std::vector<std::vector<int>> result =
          Evaluate(problem, table.methods, options, false,
                   options.numeric_ratio_iterations == 0 || i < options.numeric_ratio_iterations);
      Collect(result, 0, &samples);
      Progress(options, ++done, total);
    }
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

std::string ExperimentTable::ToCsv() const {
  std::ostringstream os;
  os << x_column;
  for (Method m : methods) os << "," << MethodName(m) << "_mean," << MethodName(m) << "_std";
  os << ",samples";
  for (size_t m = 1; m < methods.size(); ++m)
    if (methods[m] == Method::kNumeric) os << "," << MethodName(methods[m]) << "_samples";
  os << "\n";
  for (const Row& row : rows) {
    os << row.x;
    for (size_t m = 0; m < methods.size(); ++m)
      os << "," << Format(row.mean[m]) << "," << Format(row.std[m]);
    os << "," << row.samples[0];
    for (size_t m = 1; m < methods.size(); ++m)
      if (methods[m] == Method::kNumeric) os << "," << row.samples[m];
    os << "\n";
  }
  return os.str();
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

// ---------------------------------------------------------------------------
// Output.

bool WriteFileAtomically(const std::string& path, const std::string& text, std::string* error) {
  const std::string temporary = path + ".tmp." + std::to_string(static_cast<long>(::getpid()));
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    if (!file) {
      if (error) *error = "cannot write " + temporary + ": " + std::strerror(errno);
      return false;
    }
    file << text;
    file.flush();
    if (!file) {
      if (error) *error = "cannot write " + temporary;
      std::remove(temporary.c_str());
      return false;
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    if (error) *error = "cannot rename " + temporary + " to " + path + ": " + std::strerror(errno);
    std::remove(temporary.c_str());
    return false;
  }
  return true;
}

PlotOptions DefaultPlotOptions() {
  PlotOptions options;
#ifdef MTMR_PLOT_SCRIPT
  options.script = MTMR_PLOT_SCRIPT;
#endif
  if (const char* python = std::getenv("MTMR_PYTHON")) options.python = python;
  if (const char* script = std::getenv("MTMR_PLOT_SCRIPT")) options.script = script;
  return options;
}

namespace {

std::string MethodLabel(Method method, const std::string& synergy_test) {
  switch (method) {
    case Method::kBaseline: return "baseline (single-tasking)";
    case Method::kSynergy: return "synergy (" + synergy_test + " checker)";
    case Method::kOptimal: return "optimal symbolic (exact search)";
    case Method::kNumeric: return "numeric synergy (realize)";
  }
  return "?";
}

}  // namespace

namespace {

std::string JsonString(const std::string& text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
      out += buffer;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

std::string JobsJson(const std::vector<PlotJob>& jobs) {
  std::ostringstream os;
  os << "[\n";
  for (size_t j = 0; j < jobs.size(); ++j) {
    const ExperimentTable& t = *jobs[j].table;
    os << "  {\"csv\": " << JsonString(jobs[j].csv_path)
       << ", \"prefix\": " << JsonString(jobs[j].prefix) << ", \"title\": " << JsonString(t.title)
       << ", \"xlabel\": " << JsonString(t.x_label)
       << ", \"ylabel\": \"tasks assigned\", \"labels\": {";
    for (size_t m = 0; m < t.methods.size(); ++m)
      os << (m ? ", " : "") << JsonString(MethodName(t.methods[m])) << ": "
         << JsonString(MethodLabel(t.methods[m], t.synergy_test));
    const int ratio_total = t.name == "fig2-ratio" && !t.rows.empty() ? t.rows.front().x : 0;
    os << "}, \"ratio_total\": " << ratio_total << "}" << (j + 1 < jobs.size() ? "," : "")
       << "\n";
  }
  os << "]\n";
  return os.str();
}

}  // namespace

bool PlotTable(const ExperimentTable& table, const std::string& csv_path,
               const std::string& prefix, const PlotOptions& options, std::string* message) {
  return PlotTables({PlotJob{&table, csv_path, prefix}}, options, message);
}

bool PlotTables(const std::vector<PlotJob>& jobs, const PlotOptions& options,
                std::string* message) {
  if (jobs.empty()) return true;
  if (::access(options.python.c_str(), X_OK) != 0) {
    *message = "plot skipped: " + options.python + " is not available (the CSV is written)";
    return false;
  }
  if (options.script.empty() || ::access(options.script.c_str(), R_OK) != 0) {
    *message = "plot skipped: the plot script '" + options.script +
               "' is not readable (set MTMR_PLOT_SCRIPT; the CSV is written)";
    return false;
  }
  const std::string jobs_path =
      jobs.front().prefix + ".plotjobs." + std::to_string(static_cast<long>(::getpid())) + ".json";
  std::string error;
  if (!WriteFileAtomically(jobs_path, JobsJson(jobs), &error)) {
    *message = "plot skipped: " + error + " (the CSV is written)";
    return false;
  }
  std::vector<std::string> args = {options.python, options.script, "--jobs", jobs_path};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned =
      ::posix_spawn(&pid, options.python.c_str(), nullptr, nullptr, argv.data(), environ);
  if (spawned != 0) {
    std::remove(jobs_path.c_str());
    *message = "plot skipped: cannot run " + options.python + ": " + std::strerror(spawned);
    return false;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      std::remove(jobs_path.c_str());
      *message = "plot skipped: waiting for the plot script failed";
      return false;
    }
  }
  std::remove(jobs_path.c_str());
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return true;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 3) {
    *message = "plot skipped: matplotlib is not available to " + options.python +
               " (the CSV is written)";
  } else {
    *message = "plot skipped: the plot script failed (status " +
               std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
               "; the CSV is written)";
  }
  return false;
}

}  // namespace experiments
}  // namespace mtmr
