#include "validation/setting.h"

#include <cassert>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>

#include "mtmr/info.h"

namespace mtmr {
namespace validation {

int64_t Random::UniformInt(int64_t lo, int64_t hi) {
  assert(lo <= hi);
  const uint64_t span = static_cast<uint64_t>(hi) - static_cast<uint64_t>(lo);
  if (span == UINT64_MAX) return static_cast<int64_t>(Next());
  const uint64_t n = span + 1;
  const uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  uint64_t x;
  do {
    x = Next();
  } while (x >= limit);
  return lo + static_cast<int64_t>(x % n);
}

uint64_t Mix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::string RobotName(int i) { return "v" + std::to_string(i + 1); }
std::string TargetName(int i) { return "t" + std::to_string(i + 1); }

namespace {

int Mod(int x, int n) {
  const int r = x % n;
  return r < 0 ? r + n : r;
}

// Picks distinct members of a pool of `size` entities, starting at
// index mod size and stepping to the next free one.  -1 when exhausted.
class Picker {
 public:
  explicit Picker(std::set<int>* used) : used_(used) {}
  // Pool [first, first + size).
  int Pick(int index, int first, int size) {
    if (size <= 0) return -1;
    for (int step = 0; step < size; ++step) {
      const int e = first + Mod(index + step, size);
      if (used_->insert(e).second) return e;
    }
    return -1;
  }

 private:
  std::set<int>* used_;
};

const char* const kTypes[] = {"G", "R", "C2", "C3", "M"};

int Arity(const std::string& type) {
  if (type == "G") return 1;
  if (type == "R") return 2;
  if (type == "C2") return 2;
  return 3;  // C3, M
}

std::string Header(const SettingSpec& spec) {
  std::string yaml = "robots: [";
  for (int i = 0; i < spec.robots; ++i) yaml += (i ? ", " : "") + RobotName(i);
  yaml += "]\ntargets: [";
  for (int i = 0; i < spec.targets; ++i) yaml += (i ? ", " : "") + TargetName(i);
  yaml += "]\ntasks:\n";
  return yaml;
}

bool Valid(const std::string& yaml) {
  Error error;
  return ParseScenario(yaml, "<setting>", &error).has_value();
}

// The YAML line of one task, or "" when it cannot be formed.
std::string TaskLine(const SettingSpec& spec, const TaskSpec& task, int index,
                     const std::string& header) {
  const int robots = spec.robots;
  const int entities = spec.robots + spec.targets;
  auto name = [&](int e) { return e < robots ? RobotName(e) : TargetName(e - robots); };
  auto entity = [&](size_t i) { return i < task.entities.size() ? task.entities[i] : static_cast<int>(i); };
  const std::string id = "k" + std::to_string(index + 1);
  std::set<int> used;
  Picker picker(&used);
  switch (task.kind) {
    case TaskKind::kMonitor: {
      const int v = picker.Pick(entity(0), 0, robots);
      const int t = picker.Pick(entity(1), robots, spec.targets);
      if (v < 0 || t < 0) return "";
      return "  - {id: " + id + ", type: monitor, robot: " + name(v) + ", target: " + name(t) + "}\n";
    }
    case TaskKind::kCentroid: {
      const size_t size = task.entities.size() >= 3 ? 3 : 2;
      std::string line = "  - {id: " + id + ", type: centroid, robots: [";
      for (size_t i = 0; i < size; ++i) {
        const int v = picker.Pick(entity(i), 0, robots);
        if (v < 0) return "";
        line += (i ? ", " : "") + name(v);
      }
      return line + "]}\n";
    }
    case TaskKind::kRelay: {
      const int relay = picker.Pick(entity(0), 0, robots);
      const int a = picker.Pick(entity(1), 0, entities);
      const int b = picker.Pick(entity(2), 0, entities);
      if (relay < 0 || a < 0 || b < 0) return "";
      return "  - {id: " + id + ", type: relay, robot: " + name(relay) + ", between: [" + name(a) +
             ", " + name(b) + "]}\n";
    }
    case TaskKind::kRaw: {
      // Greedy: keep each constraint that leaves the task valid.
      std::vector<std::string> kept;
      std::set<std::string> seen;
      for (const ConstraintSpec& c : task.constraints) {
        std::string type = c.type;
        bool known = false;
        for (const char* t : kTypes) known = known || type == t;
        if (!known) type = "G";
        std::set<int> used_here;
        Picker here(&used_here);
        std::string instance = type + "(";
        bool ok = true;
        for (int i = 0; i < Arity(type); ++i) {
          const int r = static_cast<size_t>(i) < c.referents.size() ? c.referents[i] : i;
          const int e = here.Pick(r, 0, entities);
          if (e < 0) {
            ok = false;
            break;
          }
          instance += (i ? ", " : "") + name(e);
        }
        instance += ")";
        if (!ok || !seen.insert(instance).second) continue;
        kept.push_back("\"" + instance + "\"");
        std::string line = "  - {id: " + id + ", constraints: [";
        for (size_t i = 0; i < kept.size(); ++i) line += (i ? ", " : "") + kept[i];
        line += "]}\n";
        if (!Valid(header + line)) kept.pop_back();
      }
      if (kept.empty()) return "";
      std::string line = "  - {id: " + id + ", constraints: [";
      for (size_t i = 0; i < kept.size(); ++i) line += (i ? ", " : "") + kept[i];
      return line + "]}\n";
    }
  }
  return "";
}

}  // namespace

Scenario BuildSetting(const SettingSpec& spec_in, std::vector<int>* kept) {
  SettingSpec spec = spec_in;
  spec.robots = std::max(1, spec.robots);
  spec.targets = std::max(0, spec.targets);
  const std::string header = Header(spec);
  std::string yaml = header;
  if (kept) kept->clear();
  for (size_t i = 0; i < spec.tasks.size(); ++i) {
    const std::string line = TaskLine(spec, spec.tasks[i], static_cast<int>(i), header);
    if (line.empty() || !Valid(header + line)) continue;
    yaml += line;
    if (kept) kept->push_back(static_cast<int>(i));
  }
  if (yaml == header) yaml = header.substr(0, header.size() - 1) + " []\n";
  Error error;
  std::optional<Scenario> s = ParseScenario(yaml, "<setting>", &error);
  if (!s) {
    std::cerr << "BuildSetting: generated setting does not load: " << error << "\n" << yaml;
    std::abort();
  }
  return *s;
}

SettingSpec DrawSetting(Random& random, const DrawOptions& options) {
  SettingSpec spec;
  spec.robots = static_cast<int>(random.UniformInt(options.min_robots, options.max_robots));
  spec.targets = static_cast<int>(random.UniformInt(0, options.max_targets));
  const int entities = spec.robots + spec.targets;
  const int tasks = static_cast<int>(random.UniformInt(1, std::max(1, options.max_tasks)));
  for (int k = 0; k < tasks; ++k) {
    TaskSpec task;
    const int64_t kind = random.UniformInt(0, 7);
    auto any = [&] { return static_cast<int>(random.UniformInt(0, entities - 1)); };
    auto robot = [&] { return static_cast<int>(random.UniformInt(0, spec.robots - 1)); };
    if (kind < 2) {
      task.kind = TaskKind::kMonitor;
      task.entities = {robot(), static_cast<int>(random.UniformInt(0, std::max(0, spec.targets - 1)))};
    } else if (kind < 4) {
      task.kind = TaskKind::kCentroid;
      const int size = static_cast<int>(random.UniformInt(2, 3));
      for (int i = 0; i < size; ++i) task.entities.push_back(robot());
    } else if (kind < 5) {
      task.kind = TaskKind::kRelay;
      task.entities = {robot(), any(), any()};
    } else {
      task.kind = TaskKind::kRaw;
      const int count = static_cast<int>(random.UniformInt(1, 3));
      for (int c = 0; c < count; ++c) {
        ConstraintSpec constraint;
        constraint.type = kTypes[random.UniformInt(0, 4)];
        for (int i = 0; i < Arity(constraint.type); ++i) constraint.referents.push_back(any());
        task.constraints.push_back(constraint);
      }
    }
    spec.tasks.push_back(task);
  }
  return spec;
}

Scenario Reparse(const Scenario& scenario) {
  const std::string yaml = ScenarioToYaml(scenario);
  Error error;
  std::optional<Scenario> s = ParseScenario(yaml, "<setting>", &error);
  if (!s) {
    std::cerr << "Reparse: setting does not load back: " << error << "\n" << yaml;
    std::abort();
  }
  return *s;
}

Scenario WithRandomValues(const Scenario& scenario, uint64_t seed, double scale) {
  Random random(Mix64(seed));
  const int64_t steps = static_cast<int64_t>(std::llround(scale * 1e4));
  auto coordinate = [&] { return static_cast<double>(random.UniformInt(-steps, steps)) * 1e-4; };
  auto point = [&] {
    const double x = coordinate();
    return Vec2{x, coordinate()};
  };
  Scenario out;
  out.file = scenario.file;
  out.domain = scenario.domain;
  for (const Robot& r : scenario.robots) {
    Robot robot;
    robot.id = r.id;
    robot.start = point();
    robot.radius = 0.0;
    out.robots.push_back(robot);
  }
  for (const Target& t : scenario.targets) {
    Target target;
    target.id = t.id;
    target.position = point();
    out.targets.push_back(target);
  }
  for (const Task& t : scenario.tasks) {
    Task task;
    task.id = t.id;
    task.type = TaskType::kRaw;
    for (const Constraint& c : t.constraints) {
      Constraint constraint;
      constraint.instance = c.instance;
      bool robot = false;
      for (const std::string& r : c.instance.referents) robot = robot || scenario.FindRobot(r) >= 0;
      if (robot) constraint.value = point();
      task.constraints.push_back(constraint);
    }
    out.tasks.push_back(task);
  }
  return Reparse(out);
}

RealizeOptions NumericJudgeOptions() {
  RealizeOptions options;
  options.symbolic_cross_check = false;
  options.max_starts = 2;
  options.time_limit = 2.0;
  return options;
}

bool Judgement::Disagrees() const {
  if (graph != Verdict::kLimitReached && graph != exact) return true;
  if (!numeric_run) return false;
  const bool realized = numeric == RealizeStatus::kRealized;
  return realized != (exact == Verdict::kCompatible);
}

std::string Judgement::Combination() const {
  std::string s = std::string(VerdictName(exact)) + "/" + VerdictName(graph) + "/";
  s += numeric_run ? RealizeStatusName(numeric) : "-";
  return s;
}

namespace {

std::optional<Domain> WithUavTypes(std::optional<Domain> domain, const std::string& file,
                                   Error* error) {
  if (domain && !(domain->types == BuiltinUavDomain().types)) {
    *error = Error{Location{file, 0, 0}, "the domain's types must be the uav domain's"};
    return std::nullopt;
  }
  return domain;
}

}  // namespace

std::optional<Domain> LoadGraphDomain(const std::string& path, Error* error) {
  return WithUavTypes(LoadDomain(path, error), path, error);
}

std::optional<Domain> ParseGraphDomain(const std::string& yaml, const std::string& file,
                                       Error* error) {
  return WithUavTypes(ParseDomain(yaml, file, error), file, error);
}

Judgement JudgeSetting(const Scenario& scenario, const Scenario& numeric,
                       const JudgeOptions& options) {
  using Clock = std::chrono::steady_clock;
  auto seconds = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  };
  Judgement j;
  CheckOptions exact;
  exact.method = CheckMethod::kExact;
  Clock::time_point t0 = Clock::now();
  j.exact = Check(scenario, exact).verdict;
  Clock::time_point t1 = Clock::now();
  CheckOptions graph;
  graph.method = CheckMethod::kGraph;
  graph.max_graph_nodes = options.max_graph_nodes;
  graph.max_graph_levels = options.max_graph_levels;
  graph.graph_inference_test = options.inference;
  graph.graph_deep_rules = options.deep_rules;
  CheckResult g;
  if (options.graph_domain) {
    Scenario with_rules = scenario;
    with_rules.domain = *options.graph_domain;
    t1 = Clock::now();
    g = Check(with_rules, graph);
  } else {
    g = Check(scenario, graph);
  }
  Clock::time_point t2 = Clock::now();
  j.graph = g.verdict;
  j.graph_nodes = g.graph_nodes;
  j.exact_seconds = seconds(t0, t1);
  j.graph_seconds = seconds(t1, t2);
  if (options.run_numeric) {
    j.numeric_run = true;
    j.numeric = Realize(numeric, NumericJudgeOptions(), nullptr).status;
    j.numeric_seconds = seconds(t2, Clock::now());
  }
  return j;
}

}  // namespace validation
}  // namespace mtmr
