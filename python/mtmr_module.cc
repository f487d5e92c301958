// mtmr._mtmr: the pybind11 extension behind the Python package mtmr
// (python/mtmr/__init__.py, docs/python.md).  It is a thin layer over the
// public C++ API: each function converts plain Python values (str, float,
// dict, list) to the C++ structs, runs the call with the GIL released, and
// returns plain values that python/mtmr/ wraps in documented classes.
//
// Bad input raises mtmr.ScenarioError (python/mtmr/_errors.py) with the
// located message of mtmr::Error, the same text the command line prints.
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "mtmr/assignment.h"
#include "mtmr/check.h"
#include "mtmr/error.h"
#include "mtmr/incremental.h"
#include "mtmr/info.h"
#include "mtmr/realize.h"
#include "mtmr/scenario.h"
#include "mtmr/simulation.h"
#include "validation/crossval.h"
#include "validation/setting.h"

namespace py = pybind11;

namespace mtmr {
namespace {

// Thrown for bad input; translated into mtmr.ScenarioError.
struct InputError {
  Error error;
};

[[noreturn]] void ThrowInput(const Error& error) { throw InputError{error}; }

[[noreturn]] void ThrowValue(const std::string& message) { throw py::value_error(message); }

Scenario ParseOrThrow(const std::string& text, const std::string& file) {
  Error error;
  std::optional<Scenario> scenario;
  {
    py::gil_scoped_release release;
    scenario = ParseScenario(text, file, &error);
  }
  if (!scenario) ThrowInput(error);
  return std::move(*scenario);
}

Scenario LoadOrThrow(const std::string& path) {
  Error error;
  std::optional<Scenario> scenario;
  {
    py::gil_scoped_release release;
    scenario = LoadScenario(path, &error);
  }
  if (!scenario) ThrowInput(error);
  return std::move(*scenario);
}

// Written by the timing functions so that the compiler keeps the calls.
volatile int internal_sink = 0;

py::tuple Pair(Vec2 v) { return py::make_tuple(v.x, v.y); }

Vec2 ToVec2(py::handle value, const std::string& what) {
  py::sequence s = py::reinterpret_borrow<py::sequence>(value);
  if (py::len(s) != 2) ThrowValue(what + ": expected 2 coordinates");
  const Vec2 v{s[0].cast<double>(), s[1].cast<double>()};
  if (!std::isfinite(v.x) || !std::isfinite(v.y)) ThrowValue(what + ": coordinates must be finite");
  return v;
}

std::map<std::string, Vec2> ToPositions(const py::dict& positions, const std::string& what) {
  std::map<std::string, Vec2> out;
  for (auto [key, value] : positions) {
    const std::string id = key.cast<std::string>();
    out[id] = ToVec2(value, what + "[" + id + "]");
  }
  return out;
}

// ---------------------------------------------------------------- scenario

// {robot id: (x, y)} of the robots that have a start, in order.
py::dict RobotStarts(const std::vector<Robot>& robots) {
  py::dict d;
  for (const Robot& r : robots) {
    if (r.start) d[py::str(r.id)] = Pair(*r.start);
  }
  return d;
}

// {target id: (x, y)} of the targets that have a position, in order.
py::dict TargetPositions(const std::vector<Target>& targets) {
  py::dict d;
  for (const Target& t : targets) {
    if (t.position) d[py::str(t.id)] = Pair(*t.position);
  }
  return d;
}

std::vector<std::string> ObstacleIds(const std::vector<Obstacle>& obstacles) {
  std::vector<std::string> ids;
  for (const Obstacle& o : obstacles) ids.push_back(o.id);
  return ids;
}



// Every location of a scenario's entities, tasks and constraints, in order.
std::vector<Location*> Locations(Scenario* s) {
  std::vector<Location*> out;
  for (Robot& r : s->robots) out.push_back(&r.location);
  for (Target& t : s->targets) out.push_back(&t.location);
  for (Obstacle& o : s->obstacles) out.push_back(&o.location);
  for (Task& t : s->tasks) {
    out.push_back(&t.location);
    for (Constraint& c : t.constraints) out.push_back(&c.location);
  }
  return out;
}

// The domain as a domain file (docs/domains.md), or "" for the builtin uav
// domain.  ScenarioToYaml names a custom domain only, so the pickled state
// carries its text.
std::string DomainText(const Domain& domain) {
  const Domain& builtin = BuiltinUavDomain();
  if (domain.name == builtin.name && domain.types == builtin.types &&
      domain.rules == builtin.rules) {
    return "";
  }
  std::ostringstream os;
  os << "name: " << nlohmann::json(domain.name).dump() << "\ntypes:\n";
  for (const InfoType& t : domain.types) {
    os << "  - {name: " << t.name << ", coefficients: [";
    for (int i = 0; i < t.arity(); ++i) os << (i ? ", " : "") << t.coefficients[i];
    os << "], description: " << nlohmann::json(t.description).dump() << "}\n";
  }
  os << "rules:\n";
  for (const Rule& r : domain.rules) {
    std::ostringstream rule;
    rule << r;
    os << "  - " << nlohmann::json(rule.str()).dump() << "\n";
  }
  return os.str();
}

// The scenario YAML `text` parsed with the domain of `domain_text` (a domain
// file's text; "" for the builtin one): the domain goes into a temporary
// file that the text's domain key names.
Scenario ParseWithDomain(const std::string& text, const std::string& domain_text,
                         const std::string& file) {
  if (domain_text.empty()) return ParseOrThrow(text, file);
  namespace fs = std::filesystem;
  std::random_device random;
  const fs::path path = fs::temp_directory_path() /
                        ("mtmr-domain-" + std::to_string(random()) + std::to_string(random()) +
                         ".yaml");
  {
    std::ofstream out(path);
    out << domain_text;
    if (!out) ThrowValue("Scenario: cannot write a temporary domain file " + path.string());
  }
  // ScenarioToYaml writes the domain key first, at column 0, when it writes one.
  std::string body = text;
  if (body.rfind("domain:", 0) == 0) body = body.substr(body.find('\n') + 1);
  std::optional<Scenario> scenario;
  Error error;
  {
    py::gil_scoped_release release;
    scenario = ParseScenario("domain: " + nlohmann::json(path.string()).dump() + "\n" + body, file,
                             &error);
  }
  std::error_code ignored;
  fs::remove(path, ignored);
  if (!scenario) ThrowInput(error);
  return std::move(*scenario);
}

// A Scenario for pickling: (its YAML, file name, [(line, column)] of every
// entity, task and constraint, its domain's text or ""), so that an
// unpickled scenario, on a Dask worker say, has the same domain and locates
// errors at the lines of the original file.
// [(line, column)] of `locations`, for a pickled state.
py::list LocationState(const std::vector<Location*>& locations) {
  py::list out;
  for (const Location* l : locations) out.append(py::make_tuple(l->line, l->column));
  return out;
}

// Sets `targets` (file, line, column) from a LocationState; `what` names the
// value in the error when the state is of another shape.
void RestoreLocations(const py::list& state, const std::string& file,
                      const std::vector<Location*>& targets, const std::string& what) {
  if (targets.size() != state.size()) ThrowValue(what + ": a pickled state of another shape");
  for (size_t i = 0; i < targets.size(); ++i) {
    const py::tuple l = state[i].cast<py::tuple>();
    targets[i]->file = file;
    targets[i]->line = l[0].cast<int>();
    targets[i]->column = l[1].cast<int>();
  }
}

py::tuple ScenarioState(const Scenario& s) {
  Scenario copy = s;
  return py::make_tuple(ScenarioToYaml(s), s.file, LocationState(Locations(&copy)),
                        DomainText(s.domain));
}

Scenario ScenarioFromState(const py::tuple& state) {
  if (state.size() != 4) ThrowValue("Scenario: not a pickled scenario state");
  const std::string file = state[1].cast<std::string>();
  Scenario s = ParseWithDomain(state[0].cast<std::string>(), state[3].cast<std::string>(), file);
  RestoreLocations(state[2].cast<py::list>(), file, Locations(&s), "Scenario");
  return s;
}

// A copy of `s` with new target positions and robot starts.
Scenario Moved(const Scenario& s, const py::dict& targets, const py::dict& robots) {
  Scenario moved = s;
  for (const auto& [id, p] : ToPositions(targets, "targets")) {
    const int i = moved.FindTarget(id);
    if (i < 0) ThrowValue("targets: no target '" + id + "' in the scenario");
    moved.targets[i].position = p;
  }
  for (const auto& [id, p] : ToPositions(robots, "robots")) {
    const int i = moved.FindRobot(id);
    if (i < 0) ThrowValue("robots: no robot '" + id + "' in the scenario");
    moved.robots[i].start = p;
  }
  return moved;
}

std::vector<std::string> ConstraintTexts(const Task& task) {
  std::vector<std::string> texts;
  for (const Constraint& c : task.constraints) texts.push_back(c.instance.ToString());
  return texts;
}

// A Task as plain values, for pickling: (id, type, [(instance type,
// referents, value or None, line, column)], robots, target, between, at
// point or None, at entity, range or None, line of sight, tolerance or None,
// (file, line, column)).
py::tuple TaskState(const Task& t) {
  py::list constraints;
  for (const Constraint& c : t.constraints) {
    constraints.append(py::make_tuple(c.instance.type, c.instance.referents,
                                      c.value ? py::object(Pair(*c.value)) : py::object(py::none()),
                                      c.location.line, c.location.column));
  }
  auto optional = [](const std::optional<double>& v) {
    return v ? py::object(py::float_(*v)) : py::object(py::none());
  };
  return py::make_tuple(t.id, TaskTypeName(t.type), constraints, t.robots, t.target, t.between,
                        t.at_point ? py::object(Pair(*t.at_point)) : py::object(py::none()),
                        t.at_entity, optional(t.range), t.line_of_sight, optional(t.tolerance),
                        py::make_tuple(t.location.file, t.location.line, t.location.column));
}

Task TaskFromState(const py::tuple& state) {
  if (state.size() != 12) ThrowValue("Task: not a pickled task state");
  Task t;
  t.id = state[0].cast<std::string>();
  const std::string type = state[1].cast<std::string>();
  bool known = false;
  for (TaskType candidate :
       {TaskType::kMonitor, TaskType::kCentroid, TaskType::kRelay, TaskType::kRaw}) {
    if (type == TaskTypeName(candidate)) {
      t.type = candidate;
      known = true;
    }
  }
  if (!known) ThrowValue("Task: unknown task type '" + type + "' in a pickled state");
  for (py::handle h : state[2].cast<py::list>()) {
    const py::tuple c = py::reinterpret_borrow<py::tuple>(h);
    Constraint constraint;
    constraint.instance.type = c[0].cast<std::string>();
    constraint.instance.referents = c[1].cast<std::vector<std::string>>();
    if (!c[2].is_none()) constraint.value = ToVec2(c[2], "Task: value");
    constraint.location.line = c[3].cast<int>();
    constraint.location.column = c[4].cast<int>();
    t.constraints.push_back(std::move(constraint));
  }
  t.robots = state[3].cast<std::vector<std::string>>();
  t.target = state[4].cast<std::string>();
  t.between = state[5].cast<std::vector<std::string>>();
  if (!state[6].is_none()) t.at_point = ToVec2(state[6], "Task: at");
  t.at_entity = state[7].cast<std::string>();
  if (!state[8].is_none()) t.range = state[8].cast<double>();
  t.line_of_sight = state[9].cast<bool>();
  if (!state[10].is_none()) t.tolerance = state[10].cast<double>();
  const py::tuple location = state[11].cast<py::tuple>();
  t.location.file = location[0].cast<std::string>();
  t.location.line = location[1].cast<int>();
  t.location.column = location[2].cast<int>();
  for (Constraint& c : t.constraints) c.location.file = t.location.file;
  return t;
}

// ------------------------------------------------------------------- check

CheckOptions MakeCheckOptions(const std::string& method, int max_graph_levels,
                              int max_graph_nodes, bool graph_environment_nodes,
                              const std::string& graph_inference_test,
                              const std::string& graph_deep_rules) {
  CheckOptions options;
  const std::optional<CheckMethod> parsed = ParseCheckMethod(method);
  if (!parsed) ThrowValue("method must be 'exact', 'graph' or 'both', not '" + method + "'");
  options.method = *parsed;
  options.max_graph_levels = max_graph_levels;
  options.max_graph_nodes = max_graph_nodes;
  options.graph_environment_nodes = graph_environment_nodes;
  // The command line's names (mtmr check --inference, --deep-rules); the
  // package maps its deprecated aliases onto them.
  if (graph_inference_test == "semantic") {
    options.graph_inference_test = CheckOptions::InferenceTest::kSemantic;
  } else if (graph_inference_test == "rules") {
    options.graph_inference_test = CheckOptions::InferenceTest::kRuleClosure;
  } else {
    ThrowValue("graph_inference_test must be 'semantic' or 'rules', not '" +
               graph_inference_test + "'");
  }
  if (graph_deep_rules == "single") {
    options.graph_deep_rules = CheckOptions::DeepRules::kSingleConstraint;
  } else if (graph_deep_rules == "all") {
    options.graph_deep_rules = CheckOptions::DeepRules::kAllNodes;
  } else {
    ThrowValue("graph_deep_rules must be 'single' or 'all', not '" + graph_deep_rules + "'");
  }
  std::string problem;
  if (!options.IsValid(&problem)) ThrowValue(problem);
  return options;
}

// (the JSON document of `mtmr check --json`, the brief report)
py::tuple RunCheck(const Scenario& scenario, const std::string& method, int max_graph_levels,
                   int max_graph_nodes, bool graph_environment_nodes,
                   const std::string& graph_inference_test, const std::string& graph_deep_rules) {
  const CheckOptions options =
      MakeCheckOptions(method, max_graph_levels, max_graph_nodes, graph_environment_nodes,
                       graph_inference_test, graph_deep_rules);
  std::string json, brief;
  {
    py::gil_scoped_release release;
    const CheckResult result = Check(scenario, options);
    json = result.ToJson(scenario);
    brief = result.BriefReport(scenario);
  }
  return py::make_tuple(json, brief);
}

// The bare C++ call, for the overhead benchmark (benchmarks/python/):
// seconds for `repetitions` calls of Check() with the default options.
double TimeCheck(const Scenario& scenario, int repetitions) {
  py::gil_scoped_release release;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < repetitions; ++i) {
    const CheckResult result = Check(scenario, CheckOptions{});
    internal_sink = internal_sink + (result.compatible() ? 1 : 0);  // keeps the call
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// ------------------------------------------------------------- incremental

// The checker with the scenario whose domain and entities it refers to.
class PyIncrementalChecker {
 public:
  explicit PyIncrementalChecker(const Scenario& scenario)
      : scenario_(std::make_unique<Scenario>(scenario)), checker_(*scenario_) {}

  bool CanAdd(const Task& task) {
    Validate(task);
    py::gil_scoped_release release;
    return checker_.CanAdd(task);
  }
  int Add(const Task& task) {
    Validate(task);
    py::gil_scoped_release release;
    const int handle = checker_.Add(task);
    handles_.push_back(handle);
    return handle;
  }
  void Remove(int handle) {
    auto it = std::find(handles_.begin(), handles_.end(), handle);
    if (it == handles_.end()) ThrowValue("no task with handle " + std::to_string(handle) + " is held");
    handles_.erase(it);
    py::gil_scoped_release release;
    checker_.Remove(handle);
  }
  bool compatible() const { return checker_.compatible(); }
  int size() const { return checker_.size(); }
  const Scenario& scenario() const { return *scenario_; }

 private:
  // IncrementalChecker asserts well-formed instances over known entities: a
  // task from another scenario is checked here and refused with ValueError.
  void Validate(const Task& task) const {
    for (const Constraint& c : task.constraints) {
      const InfoType* type = nullptr;
      for (const InfoType& t : scenario_->domain.types) {
        if (t.name == c.instance.type) type = &t;
      }
      if (!type || type->arity() != static_cast<int>(c.instance.referents.size())) {
        ThrowValue("task '" + task.id + "': " + c.instance.ToString() +
                   " is not an instance of the scenario's domain");
      }
      for (const std::string& id : c.instance.referents) {
        if (scenario_->FindRobot(id) < 0 && scenario_->FindTarget(id) < 0) {
          ThrowValue("task '" + task.id + "': '" + id + "' is not a robot or target of the scenario");
        }
      }
    }
  }

  std::unique_ptr<Scenario> scenario_;  // Owns the domain the checker refers to.
  IncrementalChecker checker_;
  std::vector<int> handles_;
};

// ----------------------------------------------------------------- realize

RealizeOptions MakeRealizeOptions(const py::dict& fields) {
  RealizeOptions o;
  for (auto [key, value] : fields) {
    const std::string name = key.cast<std::string>();
    if (name == "movement_weight") o.movement_weight = value.cast<double>();
    else if (name == "feasibility_tolerance") o.feasibility_tolerance = value.cast<double>();
    else if (name == "value_tolerance") o.value_tolerance = value.cast<double>();
    else if (name == "solve_margin") o.solve_margin = value.cast<double>();
    else if (name == "default_centroid_tolerance") o.default_centroid_tolerance = value.cast<double>();
    else if (name == "max_starts") o.max_starts = value.cast<int>();
    else if (name == "movement_iterations") o.movement_iterations = value.cast<int>();
    else if (name == "max_iterations") o.max_iterations = value.cast<int>();
    else if (name == "separation_cutoff") o.separation_cutoff = value.cast<double>();
    else if (name == "max_pair_rounds") o.max_pair_rounds = value.cast<int>();
    else if (name == "max_al_rounds") o.max_al_rounds = value.cast<int>();
    else if (name == "max_side_rounds") o.max_side_rounds = value.cast<int>();
    else if (name == "dense_robot_limit") o.dense_robot_limit = value.cast<int>();
    else if (name == "num_threads") o.num_threads = value.cast<int>();
    else if (name == "time_limit") o.time_limit = value.cast<double>();
    else if (name == "solve_when_proven") o.solve_when_proven = value.cast<bool>();
    else if (name == "symbolic_cross_check") o.symbolic_cross_check = value.cast<bool>();
    else if (name == "hold_warm_start") o.hold_warm_start = value.cast<bool>();
    else if (name == "initial_positions") {
      if (!value.is_none()) {
        o.initial_positions =
            ToPositions(py::reinterpret_borrow<py::dict>(value), "initial_positions");
      }
    } else {
      throw py::type_error("realize() got an unexpected option '" + name + "'");
    }
  }
  std::string problem;
  if (!o.IsValid(&problem)) ThrowValue(problem);
  return o;
}

py::dict RealizeOptionDefaults() {
  const RealizeOptions o;
  py::dict d;
  d["movement_weight"] = o.movement_weight;
  d["feasibility_tolerance"] = o.feasibility_tolerance;
  d["value_tolerance"] = o.value_tolerance;
  d["solve_margin"] = o.solve_margin;
  d["default_centroid_tolerance"] = o.default_centroid_tolerance;
  d["max_starts"] = o.max_starts;
  d["movement_iterations"] = o.movement_iterations;
  d["max_iterations"] = o.max_iterations;
  d["separation_cutoff"] = o.separation_cutoff;
  d["max_pair_rounds"] = o.max_pair_rounds;
  d["max_al_rounds"] = o.max_al_rounds;
  d["max_side_rounds"] = o.max_side_rounds;
  d["dense_robot_limit"] = o.dense_robot_limit;
  d["num_threads"] = o.num_threads;
  d["time_limit"] = o.time_limit;
  d["solve_when_proven"] = o.solve_when_proven;
  d["symbolic_cross_check"] = o.symbolic_cross_check;
  d["hold_warm_start"] = o.hold_warm_start;
  return d;
}

py::dict RealizationDict(const Scenario& scenario, const Realization& r,
                         const RealizeSummary& summary) {
  py::dict d;
  d["status"] = RealizeStatusName(r.status);
  d["realized"] = r.realized();
  d["reason"] = r.reason;
  d["certificate"] = r.certificate;
  d["certificate_constraints"] = r.certificate_constraints;
  // In the scenario's robot order (robot_ids), not the map's string order.
  py::dict positions;
  for (const Robot& robot : scenario.robots) {
    auto it = r.positions.find(robot.id);
    if (it != r.positions.end()) positions[py::str(robot.id)] = Pair(it->second);
  }
  d["positions"] = positions;
  d["violated"] = r.ViolatedConstraints();
  d["symbolic"] = r.symbolic ? py::object(py::str(VerdictName(*r.symbolic))) : py::object(py::none());
  d["cross_check"] = CrossCheckName(r.cross_check);
  d["cross_check_detail"] = r.cross_check_detail;
  py::dict s;
  s["starts_tried"] = summary.starts_tried;
  s["solves"] = summary.solves;
  s["iterations"] = summary.iterations;
  s["residual_blocks"] = summary.residual_blocks;
  s["separation_pairs"] = summary.separation_pairs;
  s["initial_cost"] = summary.initial_cost;
  s["final_cost"] = summary.final_cost;
  s["seconds"] = summary.seconds;
  s["linear_solver"] = summary.linear_solver;
  s["termination_message"] = summary.termination_message;
  s["warm_start"] = summary.warm_start;
  s["starts_by_origin"] = summary.starts_by_origin;
  s["stopped_by"] = summary.stopped_by;
  d["summary"] = s;
  return d;
}

// The per-constraint reports of one Realization, converted to Python tuples
// (task, kind, margin, satisfied, detail) only when asked for.
struct ConstraintReports {
  std::vector<ConstraintReport> reports;

  py::list Tuples() const {
    py::list out;
    for (const ConstraintReport& c : reports) {
      out.append(py::make_tuple(c.task, c.kind, c.margin, c.satisfied, c.detail));
    }
    return out;
  }
};

// (the result's fields as a dict, its ConstraintReports)
py::tuple RunRealize(const Scenario& scenario, const py::dict& fields) {
  const RealizeOptions options = MakeRealizeOptions(fields);
  Realization r;
  RealizeSummary summary;
  {
    py::gil_scoped_release release;
    r = Realize(scenario, options, &summary);
  }
  if (r.status == RealizeStatus::kInvalidInput) ThrowInput(r.error);
  py::dict d = RealizationDict(scenario, r, summary);
  return py::make_tuple(d, ConstraintReports{std::move(r.constraints)});
}

// The bare C++ call, for the overhead benchmark: seconds for `repetitions`.
double TimeRealize(const Scenario& scenario, const py::dict& fields, int repetitions) {
  const RealizeOptions options = MakeRealizeOptions(fields);
  py::gil_scoped_release release;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < repetitions; ++i) Realize(scenario, options, nullptr);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// -------------------------------------------------------------- assignment

TaskOffer ToOffer(const py::dict& d) {
  TaskOffer offer;
  offer.id = d["id"].cast<std::string>();
  const std::string kind = d["kind"].cast<std::string>();
  // "monitoring" is the deprecated alias of "monitor" (the package warns).
  if (kind == "monitor" || kind == "monitoring") offer.kind = OfferKind::kMonitoring;
  else if (kind == "centroid") offer.kind = OfferKind::kCentroid;
  else if (kind == "relay") offer.kind = OfferKind::kRelay;
  else ThrowValue("offer '" + offer.id + "': kind must be 'monitor', 'centroid' or 'relay', not '" + kind + "'");
  offer.coalition_size = d.contains("coalition_size") ? d["coalition_size"].cast<int>()
                                                      : (offer.kind == OfferKind::kCentroid ? 2 : 1);
  if (d.contains("between") && !d["between"].is_none())
    offer.between = d["between"].cast<std::vector<std::string>>();
  if (d.contains("robots") && !d["robots"].is_none())
    offer.robots = d["robots"].cast<std::vector<std::string>>();
  if (d.contains("at_entity") && !d["at_entity"].is_none())
    offer.at_entity = d["at_entity"].cast<std::string>();
  if (d.contains("target") && !d["target"].is_none()) offer.target = d["target"].cast<std::string>();
  if (d.contains("range") && !d["range"].is_none()) offer.range = d["range"].cast<double>();
  if (d.contains("line_of_sight")) offer.line_of_sight = d["line_of_sight"].cast<bool>();
  if (d.contains("at") && !d["at"].is_none()) offer.at_point = ToVec2(d["at"], "offer " + offer.id + ": at");
  if (d.contains("tolerance") && !d["tolerance"].is_none()) offer.tolerance = d["tolerance"].cast<double>();
  std::string problem;
  if (!offer.IsValid(&problem)) ThrowValue("offer '" + offer.id + "': " + problem);
  return offer;
}

// `starts` and `positions` ({id: (x, y)}, some of the robots and targets)
// go into the team, so that the settings a custom test sees have them.
py::dict RunAssign(const std::vector<std::string>& robots, const py::dict& starts,
                   const std::vector<std::string>& targets, const py::dict& positions,
                   const py::list& offer_dicts, const std::string& rule, const std::string& test,
                   const std::string& preference, int max_candidates, int64_t max_optimal_nodes,
                   const py::object& custom_test) {
  Team team = MakeTeam(robots);
  const std::map<std::string, Vec2> start_of = ToPositions(starts, "robots");
  for (Robot& robot : team.robots) {
    auto it = start_of.find(robot.id);
    if (it != start_of.end()) robot.start = it->second;
  }
  const std::map<std::string, Vec2> position_of = ToPositions(positions, "targets");
  for (const std::string& id : targets) {
    auto it = position_of.find(id);
    team.targets.push_back(Target{id, std::nullopt, {}});
    if (it != position_of.end()) team.targets.back().position = it->second;
  }
  std::vector<TaskOffer> offers;
  for (py::handle d : offer_dicts) offers.push_back(ToOffer(py::reinterpret_borrow<py::dict>(d)));
  AddTargets(offers, &team);
  std::string problem;
  if (!team.IsValid(&problem)) ThrowValue(problem);
  {
    std::vector<std::string> ids;
    const std::vector<std::string> robot_ids = IdsOf(team.robots), target_ids = IdsOf(team.targets);
    auto known = [&](const std::vector<std::string>& among, const std::string& id) {
      return std::find(among.begin(), among.end(), id) != among.end();
    };
    for (const TaskOffer& o : offers) {
      if (known(ids, o.id)) ThrowValue("offer id '" + o.id + "' is used twice");
      ids.push_back(o.id);
      for (const std::string& r : o.robots)
        if (!known(robot_ids, r)) ThrowValue("offer '" + o.id + "': no robot '" + r + "'");
      std::vector<std::string> entities = o.between;
      if (!o.at_entity.empty()) entities.push_back(o.at_entity);
      for (const std::string& e : entities)
        if (!known(robot_ids, e) && !known(target_ids, e))
          ThrowValue("offer '" + o.id + "': no robot or target '" + e + "'");
    }
  }
  AssignmentOptions options;
  const std::optional<AssignmentRule> parsed_rule = ParseAssignmentRule(rule);
  if (!parsed_rule) ThrowValue("rule must be 'baseline', 'synergy' or 'optimal', not '" + rule + "'");
  options.rule = *parsed_rule;
  if (test == "exact") options.test = SettingTest::kExact;
  else if (test == "graph") options.test = SettingTest::kGraph;
  else if (test == "custom") options.test = SettingTest::kCustom;
  else ThrowValue("test must be 'exact', 'graph' or 'custom', not '" + test + "'");
  std::string dashed = preference;  // Python spells "least_loaded", the C++ API "least-loaded".
  std::replace(dashed.begin(), dashed.end(), '_', '-');
  const std::optional<CoalitionPreference> parsed_preference = ParseCoalitionPreference(dashed);
  if (!parsed_preference) {
    ThrowValue("preference must be 'least_loaded' or 'lowest_index', not '" + preference + "'");
  }
  options.preference = *parsed_preference;
  options.max_candidates = max_candidates;
  options.max_optimal_nodes = max_optimal_nodes;
  if (options.test == SettingTest::kCustom) {
    if (custom_test.is_none()) ThrowValue("test='custom' needs custom_test, a callable");
    py::object callable = custom_test;
    // Called with the GIL released around it: take it back for the call.
    options.custom_test = [callable](const Scenario& setting) {
      py::gil_scoped_acquire acquire;
      return callable(setting).cast<bool>();
    };
  }
  if (!options.IsValid(&problem)) ThrowValue(problem);
  AssignmentResult result;
  AssignmentSummary summary;
  {
    py::gil_scoped_release release;
    result = Assign(team, offers, options, &summary);
  }
  py::dict d;
  py::list decisions;
  for (const OfferDecision& decision : result.decisions) {
    std::vector<std::string> coalition;
    for (int i : decision.coalition) coalition.push_back(team.robots[i].id);
    py::dict one;
    one["offer"] = offers[decision.offer].id;
    one["accepted"] = decision.accepted;
    one["coalition"] = coalition;
    decisions.append(one);
  }
  d["decisions"] = decisions;
  d["assigned"] = result.assigned();
  d["loads"] = result.Loads(team.size());
  d["setting_tests"] = summary.setting_tests;
  d["proven_optimal"] = summary.proven_optimal;
  d["setting"] = MakeSetting(team, offers, result);
  return d;
}

// ------------------------------------------------------ assignment problems

AssignmentProblem ProblemOrThrow(std::optional<AssignmentProblem> problem, const Error& error) {
  if (!problem) ThrowInput(error);
  std::string why;
  // The readers only return valid problems; SolveAssignment asserts it.
  if (!problem->IsValid(&why)) ThrowValue(why);
  return std::move(*problem);
}

AssignmentProblem ParseProblem(const std::string& text, const std::string& file) {
  Error error;
  std::optional<AssignmentProblem> problem;
  {
    py::gil_scoped_release release;
    problem = ParseAssignmentProblem(text, file, &error);
  }
  return ProblemOrThrow(std::move(problem), error);
}

AssignmentProblem LoadProblem(const std::string& path) {
  Error error;
  std::optional<AssignmentProblem> problem;
  {
    py::gil_scoped_release release;
    problem = LoadAssignmentProblem(path, &error);
  }
  return ProblemOrThrow(std::move(problem), error);
}

// Every location of a problem's robots, targets, obstacles and offers, in order.
std::vector<Location*> ProblemLocations(AssignmentProblem* p) {
  std::vector<Location*> out;
  for (Robot& r : p->team.robots) out.push_back(&r.location);
  for (Target& t : p->team.targets) out.push_back(&t.location);
  for (Obstacle& o : p->team.obstacles) out.push_back(&o.location);
  for (TaskOffer& o : p->offers) out.push_back(&o.location);
  return out;
}

// An AssignmentProblem for pickling: (its YAML, file name, [(line, column)]
// of every robot, target, obstacle and offer), so that an unpickled problem
// locates its errors (e.g. numeric=True's) at the lines of the original file.
py::tuple ProblemState(const AssignmentProblem& p) {
  AssignmentProblem copy = p;
  return py::make_tuple(AssignmentProblemToYaml(p), p.file, LocationState(ProblemLocations(&copy)));
}

AssignmentProblem ProblemFromState(const py::tuple& state) {
  if (state.size() != 3) ThrowValue("AssignmentProblem: not a pickled problem state");
  const std::string file = state[1].cast<std::string>();
  AssignmentProblem p = ParseProblem(state[0].cast<std::string>(), file);
  RestoreLocations(state[2].cast<py::list>(), file, ProblemLocations(&p), "AssignmentProblem");
  return p;
}

// (the JSON of `mtmr assign --json`, the brief report, seconds, the
// solution's setting).  numeric: Realize with its default options must
// realize every assignment returned, as `mtmr assign --numeric`; a problem
// Realize cannot take (a monitor offer without a range, ...) is bad input.
py::tuple SolveProblem(const AssignmentProblem& problem, const std::string& method, bool numeric,
                       double time_limit) {
  const std::optional<AssignmentMethod> parsed = ParseAssignmentMethod(method);
  if (!parsed) ThrowValue("method must be 'baseline', 'greedy' or 'optimal', not '" + method + "'");
  AssignmentSolveOptions options;
  options.method = *parsed;
  options.time_limit = time_limit;
  std::string problem_text;
  if (!options.IsValid(&problem_text)) ThrowValue(problem_text);
  if (!problem.IsValid(&problem_text)) ThrowValue(problem_text);
  Error error;
  bool realizable = true;
  std::string json, brief;
  AssignmentSolution solution;
  Scenario setting;
  {
    py::gil_scoped_release release;
    if (numeric) {
      realizable = RealizeCheckProblem(problem, RealizeOptions{}, &error);
      if (realizable) options.numeric_test = RealizeSettingTest(RealizeOptions{});
    }
    if (realizable) {
      solution = SolveAssignment(problem, options);
      json = solution.ToJson(problem);
      brief = solution.BriefReport();
      setting = SolutionSetting(problem, solution);
    }
  }
  if (!realizable) ThrowInput(error);
  return py::make_tuple(json, brief, solution.seconds, setting);
}

// -------------------------------------------------------------- simulation

py::dict RunSimulate(const std::string& path, double seconds, const std::string& out_dir) {
  Error error;
  std::optional<sim::SimulationConfig> config;
  {
    py::gil_scoped_release release;
    config = sim::LoadSimulationConfig(path, &error);
  }
  if (!config) ThrowInput(error);
  sim::SimulationOptions options;
  options.seconds = seconds;
  std::string problem;
  if (!options.IsValid(&problem)) ThrowValue(problem);
  sim::SimulationResult result;
  std::vector<std::string> notes;
  bool written = true;
  {
    py::gil_scoped_release release;
    result = sim::RunSimulation(*config, options);
    if (!out_dir.empty()) {
      written = sim::WriteOutputs(*config, result, out_dir, sim::OutputOptions{}, &notes, &problem);
    }
  }
  if (!written) throw py::value_error(out_dir + ": " + problem);
  py::dict d;
  std::vector<std::string> ticks;
  for (const sim::TickRecord& t : result.ticks) ticks.push_back(sim::TickToJson(t));
  d["ticks"] = ticks;
  const sim::SimulationMetrics& m = result.metrics;
  py::dict metrics;
  metrics["ticks"] = m.ticks;
  metrics["intruder_ticks"] = m.intruder_ticks;
  metrics["multitask_ticks"] = m.multitask_ticks;
  metrics["multitaskers"] = m.multitaskers;
  metrics["escort_ticks"] = m.escort_ticks;
  metrics["escort_hold_ticks"] = m.escort_hold_ticks;
  metrics["relay_ticks"] = m.relay_ticks;
  metrics["relay_hold_ticks"] = m.relay_hold_ticks;
  metrics["min_separation_margin"] = m.min_separation_margin;
  metrics["not_realized_ticks"] = m.not_realized_ticks;
  metrics["multitask_fraction"] = m.multitask_fraction();
  metrics["escort_fraction"] = m.escort_fraction();
  metrics["relay_fraction"] = m.relay_fraction();
  d["metrics"] = metrics;
  d["notes"] = notes;
  return d;
}

// ---------------------------------------------------------------- crossval

validation::CrossvalOptions MakeCrossvalOptions(const py::dict& d) {
  validation::CrossvalOptions o;
  o.cases = d["cases"].cast<int64_t>();
  o.seed = d["seed"].cast<uint64_t>();
  o.draw.min_robots = d["min_robots"].cast<int>();
  o.draw.max_robots = d["max_robots"].cast<int>();
  o.draw.max_targets = d["max_targets"].cast<int>();
  o.draw.max_tasks = d["max_tasks"].cast<int>();
  o.numeric_every = d["numeric_every"].cast<int>();
  o.judge.run_numeric = d["run_numeric"].cast<bool>();
  o.judge.max_graph_nodes = d["max_graph_nodes"].cast<int>();
  o.command = d["command"].cast<std::string>();
  const std::string inference = d.contains("inference") ? d["inference"].cast<std::string>()
                                                        : std::string("semantic");
  if (inference != "semantic" && inference != "rules")
    ThrowValue("inference must be 'semantic' or 'rules'");
  o.judge.inference = inference == "rules" ? CheckOptions::InferenceTest::kRuleClosure
                                           : CheckOptions::InferenceTest::kSemantic;
  const std::string deep_rules =
      d.contains("deep_rules") ? d["deep_rules"].cast<std::string>() : std::string("single");
  if (deep_rules != "single" && deep_rules != "all")
    ThrowValue("deep_rules must be 'single' or 'all'");
  o.judge.deep_rules = deep_rules == "all" ? CheckOptions::DeepRules::kAllNodes
                                           : CheckOptions::DeepRules::kSingleConstraint;
  const std::string domain_yaml =
      d.contains("domain_yaml") ? d["domain_yaml"].cast<std::string>() : std::string();
  if (!domain_yaml.empty()) {
    const std::string name = d.contains("domain_name") ? d["domain_name"].cast<std::string>()
                                                       : std::string("<domain>");
    Error error;
    std::optional<Domain> domain = validation::ParseGraphDomain(domain_yaml, name, &error);
    if (!domain) ThrowValue(error.ToString());
    o.judge.graph_domain = std::move(*domain);
  }
  if (o.cases < 1 || o.draw.min_robots < 1 || o.draw.min_robots > o.draw.max_robots ||
      o.draw.max_robots > 64 || o.draw.max_targets < 0 || o.draw.max_tasks < 1 ||
      o.numeric_every < 1 || o.judge.max_graph_nodes < 1) {
    ThrowValue("invalid cross-validation options");
  }
  return o;
}

// One tuple per case of [begin, end): (index, exact, graph, numeric_run,
// numeric, exact_s, graph_s, numeric_s, graph_nodes, files), the verdicts as
// ints and files the disagreement files {name: text} (empty when agreeing).
py::list CrossvalCases(const py::dict& fields, int64_t begin, int64_t end) {
  const validation::CrossvalOptions options = MakeCrossvalOptions(fields);
  struct Row {
    int64_t index;
    validation::Judgement j;
    std::vector<std::pair<std::string, std::string>> files;
  };
  std::vector<Row> rows;
  {
    py::gil_scoped_release release;
    for (int64_t i = begin; i < end; ++i) {
      Scenario setting, numeric;
      Row row{i, validation::JudgeCrossvalCase(options, i, &setting, &numeric), {}};
      if (row.j.Disagrees()) {
        const std::string base = "case-" + std::to_string(i);
        row.files.emplace_back(base + ".yaml",
                               validation::DisagreementFileText(options.seed, i, row.j, setting));
        if (row.j.numeric_run) {
          row.files.emplace_back(base + "-numeric.yaml",
                                 validation::DisagreementFileText(options.seed, i, row.j, numeric));
        }
      }
      rows.push_back(std::move(row));
    }
  }
  py::list out;
  for (const Row& r : rows) {
    py::dict files;
    for (const auto& [name, text] : r.files) files[py::str(name)] = text;
    out.append(py::make_tuple(r.index, static_cast<int>(r.j.exact), static_cast<int>(r.j.graph),
                              r.j.numeric_run, static_cast<int>(r.j.numeric), r.j.exact_seconds,
                              r.j.graph_seconds, r.j.numeric_seconds, r.j.graph_nodes, files));
  }
  return out;
}

// (agreement.csv, agreement.md, disagreements, undecided) of the cases, merged
// in index order exactly as RunCrossval merges them.
py::tuple CrossvalReportTexts(const py::dict& fields, const py::list& cases, double wall_seconds) {
  validation::CrossvalReport report;
  report.options = MakeCrossvalOptions(fields);
  for (py::handle h : cases) {
    const py::tuple t = py::reinterpret_borrow<py::tuple>(h);
    validation::Judgement j;
    j.exact = static_cast<Verdict>(t[1].cast<int>());
    j.graph = static_cast<Verdict>(t[2].cast<int>());
    j.numeric_run = t[3].cast<bool>();
    j.numeric = static_cast<RealizeStatus>(t[4].cast<int>());
    j.exact_seconds = t[5].cast<double>();
    j.graph_seconds = t[6].cast<double>();
    j.numeric_seconds = t[7].cast<double>();
    j.graph_nodes = t[8].cast<int>();
    validation::AddCrossvalCase(t[0].cast<int64_t>(), j, &report);
  }
  report.wall_seconds = wall_seconds;
  return py::make_tuple(report.Csv(), report.Markdown(), report.disagreements, report.undecided);
}

}  // namespace
}  // namespace mtmr

PYBIND11_MODULE(_mtmr, m) {
  using namespace mtmr;
  m.doc() = "The C++ core of the mtmr package (use the package mtmr, not this module).";
  // The CMake project version (CMakeLists.txt), as `mtmr --version` prints it.
  m.attr("__version__") = MTMR_VERSION;

  // Bad input -> mtmr.ScenarioError(message, file, line, column).
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::object cls = py::module_::import("mtmr._errors").attr("ScenarioError");
      py::object exception = cls(e.error.ToString(), e.error.message, e.error.location.file,
                                 e.error.location.line, e.error.location.column);
      PyErr_SetObject(cls.ptr(), exception.ptr());
    }
  });

  py::class_<Task>(m, "Task", "One task of a scenario and its coalition (read-only).")
      .def_readonly("id", &Task::id, "The task's id (given, or \"taskN\": task1 is the first task).")
      .def_property_readonly("type", [](const Task& t) { return std::string(TaskTypeName(t.type)); },
                             "\"monitor\", \"centroid\", \"relay\" or \"raw\".")
      .def_property_readonly("constraints", &ConstraintTexts,
                             "Its information instances in the paper's notation, e.g. \"R(v1, t1)\".")
      .def_property_readonly("robots", [](const Task& t) { return t.robots; },
                             "Typed tasks: the robots (monitor, relay: the one robot; centroid: the coalition).")
      .def_property_readonly("robot", [](const Task& t) -> py::object {
        if (t.type != TaskType::kMonitor && t.type != TaskType::kRelay) return py::none();
        return t.robots.empty() ? py::object(py::none()) : py::object(py::str(t.robots[0]));
      }, "Monitor and relay: the one robot's id; None for the other types.")
      .def_property_readonly("target", [](const Task& t) -> py::object {
        return t.target.empty() ? py::object(py::none()) : py::object(py::str(t.target));
      }, "Monitor: the monitored target's id; None for the other types.")
      .def_property_readonly("between", [](const Task& t) -> py::object {
        return t.between.empty() ? py::object(py::none()) : py::object(py::cast(t.between));
      }, "Relay: the two linked entities' ids, a list; None for the other types.")
      .def_property_readonly("at", [](const Task& t) -> py::object {
        if (t.at_point) return Pair(*t.at_point);
        return t.at_entity.empty() ? py::object(py::none()) : py::object(py::str(t.at_entity));
      }, "Centroid: the point to hold, (x, y), or the id of the entity whose position to hold; "
         "None when not given.")
      .def_property_readonly("range", [](const Task& t) -> py::object {
        return t.range ? py::object(py::float_(*t.range)) : py::object(py::none());
      }, "Monitor, relay: the range in metres; None when not given.")
      .def_property_readonly("line_of_sight", [](const Task& t) -> py::object {
        if (t.type != TaskType::kMonitor && t.type != TaskType::kRelay) return py::none();
        return py::bool_(t.line_of_sight);
      }, "Monitor, relay: whether sight is required (default True); None for the other types.")
      .def_property_readonly("tolerance", [](const Task& t) -> py::object {
        return t.tolerance ? py::object(py::float_(*t.tolerance)) : py::object(py::none());
      }, "Centroid: the tolerance in metres; None when not given.")
      .def_property_readonly("line", [](const Task& t) { return t.location.line; },
                             "Line of the task in its file, 1-based (0 when unknown).")
      .def("__repr__", [](const Task& t) {
        std::string s = "Task(id=" + py::repr(py::str(t.id)).cast<std::string>() + ", type='" +
                        TaskTypeName(t.type) + "', constraints=[";
        for (size_t i = 0; i < t.constraints.size(); ++i) {
          s += (i ? ", '" : "'") + t.constraints[i].instance.ToString() + "'";
        }
        return s + "])";
      })
      .def(py::pickle(&TaskState, &TaskFromState));

  py::class_<Scenario>(m, "Scenario")
      .def_static("_parse", &ParseOrThrow, py::arg("text"), py::arg("file"))
      .def_static("_load", &LoadOrThrow, py::arg("path"))
      .def_static("_parse_with_domain", &ParseWithDomain, py::arg("text"), py::arg("domain_text"),
                  py::arg("file"))
      .def_readonly("file", &Scenario::file, "Where it was loaded from (\"<string>\", \"<dict>\" otherwise).")
      .def_property_readonly("robot_ids", [](const Scenario& s) { return IdsOf(s.robots); }, "Ids of the robots (controlled entities), in file order.")
      .def_property_readonly("target_ids", [](const Scenario& s) { return IdsOf(s.targets); }, "Ids of the targets (uncontrolled entities), in file order.")
      .def_property_readonly("tasks", [](const Scenario& s) { return s.tasks; },
                             "The tasks, in file order (Task objects).")
      .def_property_readonly("obstacle_ids", [](const Scenario& s) { return ObstacleIds(s.obstacles); },
                             "Ids of the obstacles.")
      .def_property_readonly("robot_starts", [](const Scenario& s) { return RobotStarts(s.robots); },
                             "{robot id: (x, y)} of the robots that have a start.")
      .def_property_readonly("target_positions", [](const Scenario& s) { return TargetPositions(s.targets); },
                             "{target id: (x, y)} of the targets that have a position.")
      .def("_to_yaml", &ScenarioToYaml)
      .def("_domain_text", [](const Scenario& s) { return DomainText(s.domain); })
      .def("_moved", &Moved, py::arg("targets"), py::arg("robots"))
      .def(py::pickle(&ScenarioState, &ScenarioFromState))
      .def("_without_lines", [](const Scenario& s) {
        Scenario copy = s;
        for (Location* l : Locations(&copy)) l->line = l->column = 0;
        return copy;
      })
      .def("__copy__", [](const Scenario& s) { return Scenario(s); })
      .def("__deepcopy__", [](const Scenario& s, py::dict) { return Scenario(s); });

  m.def("_check", &RunCheck, py::arg("scenario"), py::arg("method"), py::arg("max_graph_levels"),
        py::arg("max_graph_nodes"), py::arg("graph_environment_nodes"),
        py::arg("graph_inference_test"), py::arg("graph_deep_rules"));
  m.def("_check_option_defaults", [] {
    const CheckOptions o;
    py::dict d;
    d["method"] = CheckMethodName(o.method);
    d["max_graph_levels"] = o.max_graph_levels;
    d["max_graph_nodes"] = o.max_graph_nodes;
    d["graph_environment_nodes"] = o.graph_environment_nodes;
    d["graph_inference_test"] =
        o.graph_inference_test == CheckOptions::InferenceTest::kSemantic ? "semantic" : "rules";
    d["graph_deep_rules"] =
        o.graph_deep_rules == CheckOptions::DeepRules::kSingleConstraint ? "single" : "all";
    return d;
  });
  m.def("_time_check", &TimeCheck, py::arg("scenario"), py::arg("repetitions"));

  py::class_<PyIncrementalChecker>(m, "_IncrementalChecker")
      .def(py::init<const Scenario&>(), py::arg("scenario"))
      .def("can_add", &PyIncrementalChecker::CanAdd, py::arg("task"))
      .def("add", &PyIncrementalChecker::Add, py::arg("task"))
      .def("remove", &PyIncrementalChecker::Remove, py::arg("handle"))
      .def_property_readonly("compatible", &PyIncrementalChecker::compatible)
      .def("__len__", &PyIncrementalChecker::size)
      .def_property_readonly("scenario", &PyIncrementalChecker::scenario,
                             py::return_value_policy::copy);

  py::class_<ConstraintReports>(m, "_ConstraintReports")
      .def("tuples", &ConstraintReports::Tuples)
      .def("__len__", [](const ConstraintReports& c) { return c.reports.size(); });
  m.def("_realize", &RunRealize, py::arg("scenario"), py::arg("options"));
  m.def("_realize_option_defaults", &RealizeOptionDefaults);
  m.def("_time_realize", &TimeRealize, py::arg("scenario"), py::arg("options"),
        py::arg("repetitions"));
  m.def("_assign", &RunAssign, py::arg("robots"), py::arg("starts"), py::arg("targets"),
        py::arg("positions"), py::arg("offers"),
        py::arg("rule"), py::arg("test"), py::arg("preference"), py::arg("max_candidates"),
        py::arg("max_optimal_nodes"), py::arg("custom_test"));
  py::class_<AssignmentProblem>(m, "AssignmentProblem")
      .def_static("_parse", &ParseProblem, py::arg("text"), py::arg("file"))
      .def_static("_load", &LoadProblem, py::arg("path"))
      .def_readonly("file", &AssignmentProblem::file,
                    "Where it was loaded from (\"<string>\", \"<dict>\" otherwise).")
      .def_property_readonly("robot_ids", [](const AssignmentProblem& p) { return IdsOf(p.team.robots); },
                             "Ids of the robots, in file order.")
      .def_property_readonly("target_ids", [](const AssignmentProblem& p) { return IdsOf(p.team.targets); },
                             "Ids of the targets, in file order.")
      .def_property_readonly("obstacle_ids",
                             [](const AssignmentProblem& p) { return ObstacleIds(p.team.obstacles); },
                             "Ids of the obstacles.")
      .def_property_readonly("capabilities", [](const AssignmentProblem& p) {
        py::dict d;
        for (int r = 0; r < p.team.size(); ++r) {
          d[py::str(p.team.robots[r].id)] =
              p.team.capabilities.empty() ? std::vector<std::string>{} : p.team.capabilities[r];
        }
        return d;
      }, "{robot id: [capability names]} of every robot ([] when it has none).")
      .def_property_readonly("max_tasks", [](const AssignmentProblem& p) {
        py::dict d;
        for (int r = 0; r < p.team.size(); ++r) {
          const int m = p.team.MaxTasks(r);
          d[py::str(p.team.robots[r].id)] = m > 0 ? py::object(py::int_(m)) : py::object(py::none());
        }
        return d;
      }, "{robot id: the most tasks it may hold, or None (unlimited)} of every robot.")
      .def_property_readonly("robot_starts",
                             [](const AssignmentProblem& p) { return RobotStarts(p.team.robots); },
                             "{robot id: (x, y)} of the robots that have a start.")
      .def_property_readonly("target_positions",
                             [](const AssignmentProblem& p) { return TargetPositions(p.team.targets); },
                             "{target id: (x, y)} of the targets that have a position.")
      .def("_to_yaml", &AssignmentProblemToYaml)
      .def("_solve", &SolveProblem, py::arg("method"), py::arg("numeric"), py::arg("time_limit"))
      .def("_without_lines", [](const AssignmentProblem& p) {
        AssignmentProblem copy = p;
        for (Location* l : ProblemLocations(&copy)) l->line = l->column = 0;
        return copy;
      })
      .def(py::pickle(&ProblemState, &ProblemFromState))
      .def("__copy__", [](const AssignmentProblem& p) { return AssignmentProblem(p); })
      .def("__deepcopy__", [](const AssignmentProblem& p, py::dict) { return AssignmentProblem(p); });
  m.def("_simulate", &RunSimulate, py::arg("path"), py::arg("seconds"), py::arg("out_dir"));
  m.def("_crossval_cases", &CrossvalCases, py::arg("options"), py::arg("begin"), py::arg("end"));
  m.def(
      "_crossval_check_options", [](const py::dict& d) { MakeCrossvalOptions(d); },
      py::arg("options"), "Raises ValueError (with a location) when the options are invalid.");
  m.def("_crossval_report", &CrossvalReportTexts, py::arg("options"), py::arg("cases"),
        py::arg("wall_seconds"));
  m.def("_verdict_names", [] {
    return std::vector<std::string>{VerdictName(Verdict::kCompatible),
                                    VerdictName(Verdict::kIncompatible),
                                    VerdictName(Verdict::kLimitReached)};
  });
}
