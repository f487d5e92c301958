// The loop (world + controller), the figures of merit and the JSON log.
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "mtmr/simulation.h"

namespace mtmr {
namespace sim {

bool SimulationOptions::IsValid(std::string* error) const {
  if (!std::isfinite(seconds)) {
    if (error) *error = "seconds must be finite";
    return false;
  }
  return true;
}

SimulationResult RunSimulation(const SimulationConfig& config, const SimulationOptions& options) {
  KinematicWorld world(config);
  return RunSimulation(config, options, &world);
}

SimulationResult RunSimulation(const SimulationConfig& config, const SimulationOptions& options,
                               World* world) {
  std::string error;
  assert(options.IsValid(&error));
  const double seconds = options.seconds > 0.0 ? options.seconds : config.duration;
  // Ticks at 0, dt, ..., up to and including `seconds` (rounded to a tick).
  const int ticks = static_cast<int>(std::floor(seconds / config.time_step + 1e-9)) + 1;
  SimulationResult result;
  Controller controller(config);
  for (int k = 0; k < ticks; ++k) {
    WorldState observed = world->State();
    observed.time = k * config.time_step;  // no drift from summing steps
    result.ticks.push_back(controller.Step(observed));
    result.scenarios.push_back(controller.scenario());
    if (k + 1 < ticks) world->Advance(controller.goals(), controller.commands(), config.time_step);
  }
  result.metrics = ComputeMetrics(config, result.ticks);
  return result;
}

double SimulationMetrics::multitask_fraction() const {
  return intruder_ticks ? static_cast<double>(multitask_ticks) / intruder_ticks : 0.0;
}
double SimulationMetrics::escort_fraction() const {
  return escort_ticks ? static_cast<double>(escort_hold_ticks) / escort_ticks : 0.0;
}
double SimulationMetrics::relay_fraction() const {
  return relay_ticks ? static_cast<double>(relay_hold_ticks) / relay_ticks : 0.0;
}

std::ostream& operator<<(std::ostream& os, const SimulationMetrics& m) {
  os << "ticks " << m.ticks << "; multitasking " << m.multitask_ticks << "/" << m.intruder_ticks
     << " intruder ticks by {";
  for (size_t i = 0; i < m.multitaskers.size(); ++i) os << (i ? ", " : "") << m.multitaskers[i];
  os << "}; escort holds " << m.escort_hold_ticks << "/" << m.escort_ticks << "; relay holds "
     << m.relay_hold_ticks << "/" << m.relay_ticks << "; min separation margin "
     << m.min_separation_margin << " m; not realized " << m.not_realized_ticks;
  return os;
}

SimulationMetrics ComputeMetrics(const SimulationConfig& config,
                                 const std::vector<TickRecord>& ticks) {
  SimulationMetrics m;
  m.ticks = static_cast<int>(ticks.size());
  m.min_separation_margin = std::numeric_limits<double>::infinity();
  std::set<std::string> multitaskers;
  std::map<std::string, bool> formed;  // standing task id -> has held once
  for (const TickRecord& t : ticks) {
    if (t.realize_status != "realized" && t.realize_status != "none") ++m.not_realized_ticks;
    bool intruder = false;
    for (const std::string& target : config.monitoring.targets) {
      const EntityState* e = t.observed.Find(target);
      if (e && e->position.x >= config.area.min.x && e->position.x <= config.area.max.x &&
          e->position.y >= config.area.min.y && e->position.y <= config.area.max.y)
        intruder = true;
    }
    // Vehicles holding a centroid and a monitoring task at once.
    std::map<std::string, std::pair<bool, bool>> held;
    for (const TaskStatus& s : t.tasks)
      for (const std::string& r : s.robots) {
        if (s.type == "centroid") held[r].first = true;
        if (s.type == "monitor") held[r].second = true;
      }
    std::vector<std::string> both;
    for (const auto& [id, h] : held)
      if (h.first && h.second) both.push_back(id);
    if (intruder) {
      ++m.intruder_ticks;
      if (both.size() >= 2) {
        ++m.multitask_ticks;
        multitaskers.insert(both.begin(), both.end());
      }
    }
    for (const TaskSpec& spec : config.tasks) {
      bool exists = false, assigned = false;
      for (const TaskStatus& s : t.tasks)
        if (s.id == spec.id) {
          exists = true;
          assigned = !s.robots.empty();
        }
      if (!exists) continue;
      bool holds = assigned;
      for (const ConstraintReport& r : t.holds)
        if (r.task == spec.id && !r.satisfied) holds = false;
      if (holds) formed[spec.id] = true;
      if (!formed[spec.id]) continue;
      if (spec.type == TaskType::kCentroid) {
        ++m.escort_ticks;
        m.escort_hold_ticks += holds;
      } else {
        ++m.relay_ticks;
        m.relay_hold_ticks += holds;
      }
    }
    for (const ConstraintReport& r : t.holds)
      if (r.kind == "separation") m.min_separation_margin = std::min(m.min_separation_margin, r.margin);
  }
  m.multitaskers.assign(multitaskers.begin(), multitaskers.end());
  return m;
}

namespace {

nlohmann::json Number(double v) {
  if (!std::isfinite(v)) return nullptr;
  const double rounded = std::round(v * 1e4) / 1e4;
  return rounded == 0.0 ? 0.0 : rounded;  // no "-0.0"
}

nlohmann::json Point(Vec2 p) { return {Number(p.x), Number(p.y)}; }

}  // namespace

std::string TickToJson(const TickRecord& t) {
  nlohmann::json doc;
  doc["tick"] = t.tick;
  doc["time"] = Number(t.time);
  nlohmann::json tasks = nlohmann::json::array();
  std::map<std::string, std::vector<std::string>> assignments;
  for (const TaskStatus& s : t.tasks) {
    nlohmann::json task = {{"id", s.id}, {"type", s.type}, {"robots", s.robots},
                           {"since", Number(s.since)}};
    if (!s.target.empty()) task["target"] = s.target;
    tasks.push_back(task);
    for (const std::string& r : s.robots) assignments[r].push_back(s.id);
  }
  doc["tasks"] = tasks;
  doc["assignments"] = assignments;
  doc["events"] = t.events;
  nlohmann::json declined = nlohmann::json::array();
  for (const DeclinedTask& d : t.declined)
    declined.push_back({{"task", d.task}, {"reason", d.reason}});
  doc["declined"] = declined;
  if (!t.avoided.empty()) doc["avoided"] = t.avoided;
  doc["verdict"] = {{"compatible", t.compatible},
                    {"realize", t.realize_status},
                    {"violated", t.violated},
                    {"reason", t.reason},
                    {"goals_kept", t.goals_kept},
                    {"goals_kept_by", t.goals_kept_by}};
  if (!t.plan_bound.empty()) doc["verdict"]["plan_bound"] = t.plan_bound;
  nlohmann::json goals = nlohmann::json::object();
  for (const auto& [id, p] : t.goals) goals[id] = Point(p);
  doc["goals"] = goals;
  if (!t.commands.empty()) {
    nlohmann::json commands = nlohmann::json::object();
    for (const auto& [id, c] : t.commands)
      commands[id] = {{"heading", Number(c.heading)}, {"speed", Number(c.speed)}};
    doc["flight"] = commands;
  }
  nlohmann::json positions = nlohmann::json::object();
  for (const EntityState& e : t.observed.entities) {
    if (!e.present) continue;
    positions[e.id] = {{"p", Point(e.position)},
                       {"heading", Number(e.heading)},
                       {"speed", Number(e.speed)}};
  }
  doc["positions"] = positions;
  nlohmann::json holds = nlohmann::json::array();
  bool all = true;
  for (const ConstraintReport& r : t.holds) {
    holds.push_back({{"task", r.task},
                     {"kind", r.kind},
                     {"between", r.detail},
                     {"holds", r.satisfied},
                     {"margin", Number(r.margin)}});
    all = all && r.satisfied;
  }
  doc["constraints"] = holds;
  doc["all_hold"] = all;
  doc["solves"] = t.realize_solves;
  return doc.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string LogJsonl(const SimulationResult& result) {
  std::string out;
  for (const TickRecord& t : result.ticks) {
    out += TickToJson(t);
    out += '\n';
  }
  return out;
}

}  // namespace sim
}  // namespace mtmr

namespace mtmr {
namespace sim {

double TaskHeld::held_fraction() const {
  return ticks > 0 ? static_cast<double>(held) / ticks : 0.0;
}

bool operator==(const TaskHeld& a, const TaskHeld& b) {
  return a.id == b.id && a.type == b.type && a.ticks == b.ticks && a.held == b.held &&
         a.accepted_at == b.accepted_at;
}

std::ostream& operator<<(std::ostream& os, const TaskHeld& t) {
  return os << t.id << " (" << t.type << ") held " << t.held << "/" << t.ticks << " ticks";
}

double IntruderCoverage::coverage() const {
  return monitorable_ticks > 0 ? static_cast<double>(monitored_ticks) / monitorable_ticks : 0.0;
}

bool operator==(const IntruderCoverage& a, const IntruderCoverage& b) {
  return a.target == b.target && a.monitorable_ticks == b.monitorable_ticks &&
         a.monitored_ticks == b.monitored_ticks;
}

std::ostream& operator<<(std::ostream& os, const IntruderCoverage& c) {
  return os << c.target << " monitored " << c.monitored_ticks << "/" << c.monitorable_ticks
            << " monitorable ticks";
}

bool operator==(const ClosestApproach& a, const ClosestApproach& b) {
  return a.clearance == b.clearance && a.first == b.first && a.second == b.second &&
         a.time == b.time;
}

std::ostream& operator<<(std::ostream& os, const ClosestApproach& c) {
  return os << c.first << "-" << c.second << " " << c.clearance << " m at " << c.time << " s";
}

bool operator==(const DeclinedAt& a, const DeclinedAt& b) {
  return a.task == b.task && a.time == b.time && a.reason == b.reason;
}

std::ostream& operator<<(std::ostream& os, const DeclinedAt& d) {
  return os << d.task << " at " << d.time << " s: " << d.reason;
}

std::ostream& operator<<(std::ostream& os, const RunSummary& s) {
  for (const TaskHeld& t : s.tasks) os << t << "\n";
  for (const IntruderCoverage& c : s.intruders) os << c << "\n";
  if (s.closest_approach) os << "closest approach " << *s.closest_approach << "\n";
  if (s.closest_aircraft_approach)
    os << "closest aircraft approach " << *s.closest_aircraft_approach << "\n";
  return os << s.declined.size() << " declined offers";
}

bool operator==(const RunSummary& a, const RunSummary& b) {
  return a.tasks == b.tasks && a.intruders == b.intruders &&
         a.closest_approach == b.closest_approach &&
         a.closest_aircraft_approach == b.closest_aircraft_approach && a.declined == b.declined;
}

HeldCounter::HeldCounter(const SimulationConfig& config) : config_(&config) {
  for (const TaskSpec& task : config.tasks)
    if (task.type == TaskType::kCentroid && !task.at_entity.empty()) {
      convoy_ = task.at_entity;
      break;
    }
  for (const VehicleSpec& v : config.vehicles) aircraft_.push_back(!v.ground);
  for (const std::string& target : config.monitoring.targets)
    summary_.intruders.push_back({target, 0, 0});
}

namespace {

// Whether the task `status` has a coalition and every one of its
// constraints holds in `record` (at least one).
bool TaskHolds(const TaskStatus& status, const TickRecord& record) {
  bool holds = !status.robots.empty();
  bool any = false;
  for (const ConstraintReport& r : record.holds) {
    if (r.task != status.id) continue;
    any = true;
    holds = holds && r.satisfied;
  }
  return holds && any;
}

bool InArea(const Workspace& area, Vec2 p) {
  return p.x >= area.min.x && p.x <= area.max.x && p.y >= area.min.y && p.y <= area.max.y;
}

}  // namespace

void HeldCounter::Add(const TickRecord& record) {
  std::vector<TaskHeld>& tasks = summary_.tasks;
  for (const TaskStatus& status : record.tasks) {
    size_t index = 0;
    while (index < tasks.size() && tasks[index].id != status.id) ++index;
    if (index == tasks.size()) {
      TaskHeld task;
      task.id = status.id;
      task.type = status.type;
      tasks.push_back(task);
      met_.push_back(false);
    }
    if (!status.robots.empty() && !tasks[index].accepted_at)
      tasks[index].accepted_at = record.time;
    const bool holds = TaskHolds(status, record);
    if (holds) met_[index] = true;
    if (!met_[index]) continue;
    ++tasks[index].ticks;
    tasks[index].held += holds;
  }
  for (const DeclinedTask& d : record.declined)
    summary_.declined.push_back({d.task, record.time, d.reason});
  if (!config_) return;
  // Coverage: within detection range of the convoy, monitored or not.
  const EntityState* convoy = convoy_.empty() ? nullptr : record.observed.Find(convoy_);
  for (IntruderCoverage& c : summary_.intruders) {
    const EntityState* e = record.observed.Find(c.target);
    if (!convoy || !convoy->present || !e || !e->present || !InArea(config_->area, e->position) ||
        Norm(e->position - convoy->position) > config_->monitoring.detection_range)
      continue;
    ++c.monitorable_ticks;
    for (const TaskStatus& status : record.tasks)
      if (status.type == "monitor" && status.target == c.target && TaskHolds(status, record)) {
        ++c.monitored_ticks;
        break;
      }
  }
  // The closest approach of two present vehicles (radii from the file).
  const std::vector<EntityState>& entities = record.observed.entities;
  for (size_t i = 0; i < entities.size(); ++i) {
    if (!entities[i].present) continue;
    const int vi = config_->FindVehicle(entities[i].id);
    if (vi < 0) continue;
    for (size_t j = i + 1; j < entities.size(); ++j) {
      if (!entities[j].present) continue;
      const int vj = config_->FindVehicle(entities[j].id);
      if (vj < 0) continue;
      const double clearance = Norm(entities[i].position - entities[j].position) -
                               config_->vehicles[vi].radius - config_->vehicles[vj].radius;
      const ClosestApproach here{clearance, entities[i].id, entities[j].id, record.time};
      std::optional<ClosestApproach>& best = summary_.closest_approach;
      if (!best || clearance < best->clearance) best = here;
      if (!aircraft_[vi] || !aircraft_[vj]) continue;
      std::optional<ClosestApproach>& aircraft = summary_.closest_aircraft_approach;
      if (!aircraft || clearance < aircraft->clearance) aircraft = here;
    }
  }
}

std::vector<TaskHeld> HeldFractions(const std::vector<TickRecord>& ticks) {
  HeldCounter counter;
  for (const TickRecord& t : ticks) counter.Add(t);
  return counter.tasks();
}

RunSummary Summarize(const SimulationConfig& config, const std::vector<TickRecord>& ticks) {
  HeldCounter counter(config);
  for (const TickRecord& t : ticks) counter.Add(t);
  return counter.summary();
}

std::string SummaryJson(const RunSummary& summary) {
  // "tasks" first (the bridge appends its "bridge" object); inside each
  // object the keys in alphabetical order.
  using Ordered = nlohmann::ordered_json;
  auto number = [](double v) { return Ordered(Number(v)); };
  Ordered list = Ordered::array();
  for (const TaskHeld& t : summary.tasks)
    list.push_back({{"accepted_at", t.accepted_at ? number(*t.accepted_at) : Ordered(nullptr)},
                    {"held", t.held},
                    {"held_fraction", number(t.held_fraction())},
                    {"id", t.id},
                    {"ticks", t.ticks},
                    {"type", t.type}});
  Ordered intruders = Ordered::array();
  for (const IntruderCoverage& c : summary.intruders)
    intruders.push_back({{"coverage", number(c.coverage())},
                         {"monitorable_ticks", c.monitorable_ticks},
                         {"monitored_ticks", c.monitored_ticks},
                         {"target", c.target}});
  auto approach = [&](const std::optional<ClosestApproach>& c) -> Ordered {
    if (!c) return nullptr;
    return {{"between", {c->first, c->second}},
            {"clearance", number(c->clearance)},
            {"time", number(c->time)}};
  };
  Ordered declined = Ordered::array();
  for (const DeclinedAt& d : summary.declined)
    declined.push_back({{"reason", d.reason}, {"task", d.task}, {"time", number(d.time)}});
  Ordered doc;
  doc["tasks"] = list;
  doc["intruders"] = intruders;
  doc["closest_approach"] = approach(summary.closest_approach);
  doc["closest_aircraft_approach"] = approach(summary.closest_aircraft_approach);
  doc["declined"] = declined;
  return doc.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::string SummaryJson(const std::vector<TaskHeld>& tasks) {
  RunSummary summary;
  summary.tasks = tasks;
  return SummaryJson(summary);
}

}  // namespace sim
}  // namespace mtmr
