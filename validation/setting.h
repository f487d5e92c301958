// Random settings for property tests and the cross-validation run (issue 5):
// a compact description of a setting (SettingSpec) that shrinks well, the
// scenario it builds, its numeric version with random values, and the three
// judges (exact, graph, numeric).
//
// Example:
//   mtmr::validation::Random random(42);
//   mtmr::validation::SettingSpec spec = mtmr::validation::DrawSetting(random, {});
//   mtmr::Scenario s = mtmr::validation::BuildSetting(spec);
//   mtmr::Scenario n = mtmr::validation::WithRandomValues(s, 7);
#ifndef MTMR_VALIDATION_SETTING_H_
#define MTMR_VALIDATION_SETTING_H_

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "mtmr/check.h"
#include "mtmr/realize.h"
#include "mtmr/scenario.h"

namespace mtmr {
namespace validation {

// std::mt19937_64 (whose sequence the standard fixes) with our own mappings,
// so a seed gives the same settings with every standard library.
class Random {
 public:
  explicit Random(uint64_t seed) : engine_(seed) {}
  uint64_t Next() { return engine_(); }
  // Uniform on [lo, hi], inclusive.  Asserts lo <= hi.
  int64_t UniformInt(int64_t lo, int64_t hi);
  // Uniform on [0, 1).
  double Uniform01() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }

 private:
  std::mt19937_64 engine_;
};

// SplitMix64's finaliser, for deriving independent seeds.
uint64_t Mix64(uint64_t x);

// Task kinds: the three typed tasks and raw tasks of instances.
enum class TaskKind { kMonitor, kCentroid, kRelay, kRaw };

// One raw constraint: a type of the uav domain ("G", "R", "C2", "C3", "M")
// and entity indices (see SettingSpec).
struct ConstraintSpec {
  std::string type;
  std::vector<int> referents;
};

// Entity indices: 0 .. robots-1 are robots v1.., robots .. robots+targets-1
// are targets t1...  Any int is accepted: BuildSetting maps it onto the
// entities (non-negative modulo, and onto robots where a robot is required)
// and resolves repeats by taking the next free entity.
struct TaskSpec {
  TaskKind kind = TaskKind::kRaw;
  // monitor: {robot, target}; centroid: the coalition (2 or 3 entities);
  // relay: {relay, end a, end b}.
  std::vector<int> entities;
  std::vector<ConstraintSpec> constraints;  // raw only
};

struct SettingSpec {
  int robots = 1;
  int targets = 0;
  std::vector<TaskSpec> tasks;
};

std::string RobotName(int i);   // "v1" for 0
std::string TargetName(int i);  // "t1" for 0

// The scenario of `spec`: robots v1.., targets t1.. (no positions), tasks as
// given after normalising the indices.  A task that cannot be formed (a
// monitor without targets, a centroid or relay without enough entities) or
// that is over-specified is dropped, so the result is always valid input.
// `kept` (optional) receives the indices into spec.tasks of the tasks kept.
Scenario BuildSetting(const SettingSpec& spec, std::vector<int>* kept = nullptr);

// Options of DrawSetting.
struct DrawOptions {
  int min_robots = 1;
  int max_robots = 6;
  int max_targets = 3;
  int max_tasks = 6;
};

// A random setting: robot count uniform in [min_robots, max_robots], targets
// in [0, max_targets], 1..max_tasks tasks of every kind (typed monitor,
// centroid of 2 or 3, relay; raw tasks of 1 to 3 G/R/C2/C3/M instances).
SettingSpec DrawSetting(Random& random, const DrawOptions& options);

// The numeric version of a setting: every task becomes a raw task of the same
// instances; each instance that refers to a robot gets a value drawn
// uniformly on a 1e-4 grid in [-scale, scale]^2, instances over targets alone
// none (they are environment facts); every target gets a position on the same
// grid, every robot a start and radius 0 (no separation constraint binds); no
// obstacles, no workspace.  Symbolically the same setting.
Scenario WithRandomValues(const Scenario& scenario, uint64_t seed, double scale = 40.0);

// A scenario's YAML that ParseScenario reads back (ScenarioToYaml), parsed
// again; asserts it loads.
Scenario Reparse(const Scenario& scenario);

// Numeric judge options: small limits, no symbolic cross-check (the caller
// runs the symbolic judges itself).
RealizeOptions NumericJudgeOptions();

// The three judges of the cross-validation run.
struct Judgement {
  Verdict exact = Verdict::kCompatible;
  Verdict graph = Verdict::kCompatible;
  bool numeric_run = false;
  RealizeStatus numeric = RealizeStatus::kNotFound;
  double exact_seconds = 0.0;
  double graph_seconds = 0.0;
  double numeric_seconds = 0.0;
  int graph_nodes = 0;

  // The graph checker decided and its verdict differs from the exact one,
  // or the numeric judge ran and its answer (realized or not) differs from
  // the exact verdict.
  bool Disagrees() const;
  // The graph checker hit a limit (no verdict to compare).
  bool Undecided() const { return graph == Verdict::kLimitReached; }
  // "compatible/compatible/realized" (numeric "-" when not run).
  std::string Combination() const;
};

struct JudgeOptions {
  int max_graph_nodes = 200000;
  int max_graph_levels = 64;
  bool run_numeric = true;
  // The graph checker's test of a footprint intersection.  Default kSemantic.
  CheckOptions::InferenceTest inference = CheckOptions::InferenceTest::kSemantic;
  // The nodes the graph checker's deep rules join.  Default kSingleConstraint.
  CheckOptions::DeepRules deep_rules = CheckOptions::DeepRules::kSingleConstraint;
  // The graph checker's rules: the scenario's domain (the builtin uav domain)
  // when unset, else this domain (same types).  A copy shares its rules.
  std::optional<Domain> graph_domain;
};

// A domain for JudgeOptions::graph_domain: the domain file at `path`, or
// its text `yaml` (`file` names it in errors), which must declare exactly
// the uav domain's types.  nullopt and a located *error otherwise.
std::optional<Domain> LoadGraphDomain(const std::string& path, Error* error);
std::optional<Domain> ParseGraphDomain(const std::string& yaml, const std::string& file,
                                       Error* error);

// Runs the exact and graph checkers on `scenario` and, when asked, Realize on
// `numeric` (its numeric version).
Judgement JudgeSetting(const Scenario& scenario, const Scenario& numeric,
                       const JudgeOptions& options);

}  // namespace validation
}  // namespace mtmr

#endif  // MTMR_VALIDATION_SETTING_H_
