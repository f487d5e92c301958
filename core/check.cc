#include "mtmr/check.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <set>
#include <sstream>

#include "core/expects.h"
#include "core/graph_checker.h"

namespace mtmr {

const char* CheckMethodName(CheckMethod method) {
  switch (method) {
    case CheckMethod::kExact: return "exact";
    case CheckMethod::kGraph: return "graph";
    case CheckMethod::kBoth: return "both";
  }
  return "?";
}

std::optional<CheckMethod> ParseCheckMethod(const std::string& name) {
  if (name == "exact") return CheckMethod::kExact;
  if (name == "graph") return CheckMethod::kGraph;
  if (name == "both") return CheckMethod::kBoth;
  return std::nullopt;
}

const char* VerdictName(Verdict verdict) {
  switch (verdict) {
    case Verdict::kCompatible: return "compatible";
    case Verdict::kIncompatible: return "incompatible";
    case Verdict::kLimitReached: return "limit reached";
  }
  return "?";
}

std::ostream& operator<<(std::ostream& os, Verdict verdict) { return os << VerdictName(verdict); }

bool CheckOptions::IsValid(std::string* error) const {
  if (max_graph_levels < 1) {
    if (error) *error = "max_graph_levels must be at least 1";
    return false;
  }
  if (max_graph_nodes < 1) {
    if (error) *error = "max_graph_nodes must be at least 1";
    return false;
  }
  if (max_graph_matches < 0) {
    if (error) *error = "max_graph_matches must be 0 (no limit) or positive";
    return false;
  }
  return true;
}

bool operator==(const ConstraintRef& a, const ConstraintRef& b) {
  return a.task == b.task && a.constraint == b.constraint;
}
bool operator<(const ConstraintRef& a, const ConstraintRef& b) {
  return a.task != b.task ? a.task < b.task : a.constraint < b.constraint;
}
std::ostream& operator<<(std::ostream& os, const ConstraintRef& ref) {
  return os << "task#" << ref.task << "." << ref.constraint;
}

bool operator==(const ExactWitness& a, const ExactWitness& b) {
  return a.constraints == b.constraints && a.coefficients == b.coefficients;
}
std::ostream& operator<<(std::ostream& os, const ExactWitness& w) {
  for (size_t i = 0; i < w.constraints.size(); ++i)
    os << (i ? " + " : "") << "(" << w.coefficients[i] << ") " << w.constraints[i];
  return os << " = 0";
}

bool operator==(const Derivation& a, const Derivation& b) {
  return a.instance == b.instance && a.rule == b.rule && a.leaf == b.leaf &&
         a.environment == b.environment && a.premises == b.premises;
}
std::ostream& operator<<(std::ostream& os, const Derivation& d) {
  os << d.instance;
  if (d.rule < 0) return os << (d.environment ? " [environment]" : "");
  os << " <= rule " << d.rule << " (";
  for (size_t i = 0; i < d.premises.size(); ++i) os << (i ? ", " : "") << d.premises[i];
  return os << ")";
}

bool operator==(const GraphWitness& a, const GraphWitness& b) {
  return a.instance == b.instance && a.first_footprint == b.first_footprint &&
         a.second_footprint == b.second_footprint && a.first == b.first &&
         a.second == b.second && a.level == b.level;
}
std::ostream& operator<<(std::ostream& os, const GraphWitness& w) {
  return os << w.instance << " at level " << w.level << ": " << w.first << " | " << w.second;
}

namespace {

std::string RefText(const Scenario& s, const ConstraintRef& ref) {
  const Task& task = s.tasks[ref.task];
  return task.id + ": " + task.constraints[ref.constraint].instance.ToString();
}

void PrintTree(const Scenario& s, const Derivation& d, int depth, std::ostream& os) {
  os << std::string(2 * depth + 4, ' ') << d.instance;
  if (d.rule < 0) {
    if (d.environment) os << "   [environment fact]";
    else os << "   [" << s.tasks[d.leaf.task].id << "]";
    os << "\n";
    return;
  }
  os << "   by " << s.domain.rules[d.rule] << "\n";
  for (const Derivation& p : d.premises) PrintTree(s, p, depth + 1, os);
}

nlohmann::json RefJson(const Scenario& s, const ConstraintRef& ref) {
  return {{"task", s.tasks[ref.task].id},
          {"constraint", s.tasks[ref.task].constraints[ref.constraint].instance.ToString()}};
}

nlohmann::json TreeJson(const Scenario& s, const Derivation& d) {
  nlohmann::json j = {{"instance", d.instance.ToString()}};
  if (d.rule < 0) {
    if (d.environment) j["environment"] = true;
    else j["task"] = s.tasks[d.leaf.task].id;
    return j;
  }
  j["rule"] = s.domain.rules[d.rule].ToString();
  j["premises"] = nlohmann::json::array();
  for (const Derivation& p : d.premises) j["premises"].push_back(TreeJson(s, p));
  return j;
}

}  // namespace

std::string CheckResult::BriefReport(const Scenario& s) const {
  std::ostringstream os;
  os << VerdictName(verdict) << " (method: " << CheckMethodName(method) << ")\n";
  if (disagreement)
    os << "DISAGREEMENT: exact says " << VerdictName(*exact_verdict) << ", graph says "
       << VerdictName(*graph_verdict) << "\n";
  if (!conflicting_tasks.empty()) {
    os << "conflicting tasks:";
    for (const std::string& id : conflicting_tasks) os << " " << id;
    os << "\n";
  }
  if (exact_witness) {
    os << "exact witness: a minimal dependent set of constraints, with the linear relation\n";
    for (size_t i = 0; i < exact_witness->constraints.size(); ++i)
      os << "    " << (i ? "+ " : "  ") << "(" << exact_witness->coefficients[i] << ") * "
         << RefText(s, exact_witness->constraints[i]) << "\n";
    os << "    = 0 over the robots' positions\n";
  }
  if (graph_witness) {
    const GraphWitness& w = *graph_witness;
    os << "graph witness: " << w.instance << " is derived twice (level " << w.level
       << ") and the intersection of the footprints does not infer it\n";
    auto footprint = [&](const std::vector<ConstraintRef>& refs) {
      std::string out;
      for (const ConstraintRef& r : refs) out += (out.empty() ? "" : ", ") + RefText(s, r);
      return "{" + out + "}";
    };
    os << "  first footprint:  " << footprint(w.first_footprint) << "\n";
    PrintTree(s, w.first, 0, os);
    os << "  second footprint: " << footprint(w.second_footprint) << "\n";
    PrintTree(s, w.second, 0, os);
  }
  os << "statistics:";
  if (exact_verdict) os << " " << rows << " task-chosen constraints";
  if (exact_verdict && graph_verdict) os << ",";
  if (graph_verdict) os << " graph " << graph_nodes << " nodes in " << graph_levels << " levels";
  return os.str();
}

std::string CheckResult::ToJson(const Scenario& s) const {
  nlohmann::json j;
  j["file"] = s.file;
  j["compatible"] = compatible();
  j["verdict"] = VerdictName(verdict);
  j["method"] = CheckMethodName(method);
  j["conflicting_tasks"] = conflicting_tasks;
  if (exact_verdict) j["exact_verdict"] = VerdictName(*exact_verdict);
  if (graph_verdict) j["graph_verdict"] = VerdictName(*graph_verdict);
  j["disagreement"] = disagreement;
  if (exact_witness) {
    nlohmann::json w = nlohmann::json::array();
    for (size_t i = 0; i < exact_witness->constraints.size(); ++i) {
      nlohmann::json e = RefJson(s, exact_witness->constraints[i]);
      e["coefficient"] = exact_witness->coefficients[i];
      w.push_back(e);
    }
    j["exact_witness"] = w;
  }
  if (graph_witness) {
    nlohmann::json w;
    w["instance"] = graph_witness->instance.ToString();
    w["level"] = graph_witness->level;
    for (const auto& [name, refs] :
         {std::pair{"first_footprint", &graph_witness->first_footprint},
          std::pair{"second_footprint", &graph_witness->second_footprint}}) {
      w[name] = nlohmann::json::array();
      for (const ConstraintRef& r : *refs) w[name].push_back(RefJson(s, r));
    }
    w["first_derivation"] = TreeJson(s, graph_witness->first);
    w["second_derivation"] = TreeJson(s, graph_witness->second);
    j["graph_witness"] = w;
  }
  j["statistics"] = nlohmann::json::object();
  if (exact_verdict) j["statistics"]["rows"] = rows;
  if (graph_verdict) {
    j["statistics"]["graph_nodes"] = graph_nodes;
    j["statistics"]["graph_levels"] = graph_levels;
  }
  // Ids are bytes from the input: invalid UTF-8 is replaced, never thrown.
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

namespace {

void CollectTasks(const std::vector<ConstraintRef>& refs, std::set<int>* tasks) {
  for (const ConstraintRef& r : refs) tasks->insert(r.task);
}

}  // namespace

CheckResult Check(const Scenario& scenario, const CheckOptions& options) {
  std::string problem;
  internal::Expects(options.IsValid(&problem), "invalid CheckOptions");
  CheckResult result;
  result.method = options.method;
  using Clock = std::chrono::steady_clock;
  if (options.method != CheckMethod::kGraph) {
    CheckResult exact;
    const auto start = Clock::now();
    internal::ExactCheck(scenario, &exact);
    result.exact_seconds = std::chrono::duration<double>(Clock::now() - start).count();
    result.exact_verdict = exact.verdict;
    result.exact_witness = std::move(exact.exact_witness);
    result.rows = exact.rows;
    result.verdict = exact.verdict;
  }
  if (options.method != CheckMethod::kExact) {
    CheckResult graph;
    const auto start = Clock::now();
    internal::GraphCheck(scenario, options, &graph);
    result.graph_seconds = std::chrono::duration<double>(Clock::now() - start).count();
    result.graph_verdict = graph.verdict;
    result.graph_witness = std::move(graph.graph_witness);
    result.graph_levels = graph.graph_levels;
    result.graph_nodes = graph.graph_nodes;
    if (options.method == CheckMethod::kGraph) {
      result.verdict = graph.verdict;
    } else {
      result.disagreement = *result.exact_verdict != graph.verdict;
    }
  }
  std::set<int> tasks;
  if (result.exact_witness) CollectTasks(result.exact_witness->constraints, &tasks);
  if (result.graph_witness) {
    CollectTasks(result.graph_witness->first_footprint, &tasks);
    CollectTasks(result.graph_witness->second_footprint, &tasks);
  }
  for (int t : tasks) result.conflicting_tasks.push_back(scenario.tasks[t].id);
  return result;
}

}  // namespace mtmr
