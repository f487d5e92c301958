// Both checkers on random settings of growing size, and the incremental
// query.  Commands and results: docs/performance.md.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "mtmr/check.h"
#include "mtmr/incremental.h"
#include "mtmr/scenario.h"

namespace mtmr {
namespace {

// Draws tasks of the kinds in tests/data/symbolic.jsonl (monitor, centroid of
// 2 or 3, relay, raw G, raw R) over `robots` robots and robots/2 targets.
class SettingGenerator {
 public:
  SettingGenerator(int robots, uint64_t seed, const Domain& domain = BuiltinUavDomain())
      : robots_(robots), rng_(seed) {
    scenario_.domain = domain;
    for (int i = 0; i < robots; ++i) scenario_.robots.push_back(Robot{"v" + std::to_string(i)});
    for (int i = 0; i < std::max(1, robots / 2); ++i)
      scenario_.targets.push_back(Target{"t" + std::to_string(i)});
  }

  Task Draw() {
    auto robot = [&] { return scenario_.robots[rng_() % robots_].id; };
    auto distinct = [&](int k) {
      std::vector<std::string> out;
      while (static_cast<int>(out.size()) < k) {
        std::string r = robot();
        if (std::find(out.begin(), out.end(), r) == out.end()) out.push_back(r);
      }
      return out;
    };
    Task task;
    task.id = "task " + std::to_string(++drawn_);
    const int kind = static_cast<int>(rng_() % 6);
    if (kind == 0) {
      const std::string t = scenario_.targets[rng_() % scenario_.targets.size()].id;
      task.constraints = {{{"G", {t}}}, {{"R", {robot(), t}}}};
    } else if (kind == 1) {
      task.constraints = {{{"C2", distinct(2)}}};
    } else if (kind == 2) {
      task.constraints = {{{"C3", distinct(3)}}};
    } else if (kind == 3) {
      task.constraints = {{{"M", distinct(3)}}};
    } else if (kind == 4) {
      task.constraints = {{{"G", {robot()}}}};
    } else {
      task.constraints = {{{"R", distinct(2)}}};
    }
    return task;
  }

  // `tasks` drawn tasks, as drawn (usually incompatible once tasks approach
  // robots).
  Scenario Random(int tasks) {
    Scenario s = scenario_;
    for (int i = 0; i < tasks; ++i) s.tasks.push_back(Draw());
    return s;
  }

  // Up to `tasks` drawn tasks that keep the setting compatible (the checker
  // must then read every row).
  Scenario Compatible(int tasks) {
    Scenario s = scenario_;
    IncrementalChecker checker(s);
    for (int attempts = 0; static_cast<int>(s.tasks.size()) < tasks && attempts < 20 * tasks;
         ++attempts) {
      Task t = Draw();
      if (checker.CanAdd(t)) {
        checker.Add(t);
        s.tasks.push_back(std::move(t));
      }
    }
    return s;
  }

 private:
  int robots_;
  std::mt19937_64 rng_;
  Scenario scenario_;
  int drawn_ = 0;
};

void BM_ExactCheckCompatible(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  SettingGenerator gen(n, 1);
  const Scenario s = gen.Compatible(n);
  for (auto _ : state) benchmark::DoNotOptimize(Check(s, CheckOptions{}).verdict);
  state.counters["robots"] = n;
  state.counters["tasks"] = static_cast<double>(s.tasks.size());
}
BENCHMARK(BM_ExactCheckCompatible)->RangeMultiplier(10)->Range(10, 10000)->Unit(benchmark::kMillisecond);

void BM_ExactCheckRandom(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  SettingGenerator gen(n, 2);
  const Scenario s = gen.Random(n);
  for (auto _ : state) benchmark::DoNotOptimize(Check(s, CheckOptions{}).verdict);
  state.counters["robots"] = n;
  state.counters["tasks"] = n;
}
BENCHMARK(BM_ExactCheckRandom)->RangeMultiplier(10)->Range(10, 10000)->Unit(benchmark::kMillisecond);

// A domain file of data/domains/.
Domain ShippedDomain(const std::string& file) {
  Error error;
  std::optional<Domain> d =
      LoadDomain(std::string(MTMR_SOURCE_DIR) + "/data/domains/" + file, &error);
  if (!d) {
    std::fprintf(stderr, "%s\n", error.ToString().c_str());
    std::abort();
  }
  return *d;
}

// The former builtin rule set, data/domains/uav-s8.yaml (58 rules of at most
// 4 premises over 5 variables, 8 together), for comparison.
const Domain& SmallBasis() {
  static const Domain domain = ShippedDomain("uav-s8.yaml");
  return domain;
}

// The 297 rules of at most 4 premises over at most 7 variables.
const Domain& SevenVariableBasis() {
  static const Domain domain = ShippedDomain("uav-v7.yaml");
  return domain;
}

// The 267 rules of at most 4 premises over at most 6 variables, the builtin
// rule set until 2026-12-19.
const Domain& FourPremiseSixVariableBasis() {
  static const Domain domain = ShippedDomain("uav-p4v6.yaml");
  return domain;
}

// The paper's experiment size: 7 robots, 25 tasks offered; the setting a
// synergy assignment accepts is compatible, so the graph runs to its end.
// With the builtin rules (5 premises over 7 variables, the deep ones over
// single-constraint nodes, and over every node), the small basis, the
// seven-variable basis and the 267-rule basis of 4 premises over 6.
void GraphCheckPaperSize(benchmark::State& state, const Domain& domain,
                         CheckOptions::DeepRules deep_rules =
                             CheckOptions::DeepRules::kSingleConstraint) {
  SettingGenerator gen(7, 3, domain);
  const Scenario s = gen.Compatible(25);
  CheckOptions options;
  options.method = CheckMethod::kGraph;
  options.graph_deep_rules = deep_rules;
  int nodes = 0;
  for (auto _ : state) nodes = Check(s, options).graph_nodes;
  state.counters["tasks"] = static_cast<double>(s.tasks.size());
  state.counters["nodes"] = nodes;
}
void BM_GraphCheckPaperSize(benchmark::State& state) {
  GraphCheckPaperSize(state, BuiltinUavDomain());
}
BENCHMARK(BM_GraphCheckPaperSize)->Unit(benchmark::kMillisecond);
void BM_GraphCheckPaperSizeSmallBasis(benchmark::State& state) {
  GraphCheckPaperSize(state, SmallBasis());
}
BENCHMARK(BM_GraphCheckPaperSizeSmallBasis)->Unit(benchmark::kMillisecond);
void BM_GraphCheckPaperSizeSevenVariableBasis(benchmark::State& state) {
  GraphCheckPaperSize(state, SevenVariableBasis());
}
BENCHMARK(BM_GraphCheckPaperSizeSevenVariableBasis)->Unit(benchmark::kMillisecond);
void BM_GraphCheckPaperSizeDeepRulesOverEveryNode(benchmark::State& state) {
  GraphCheckPaperSize(state, BuiltinUavDomain(), CheckOptions::DeepRules::kAllNodes);
}
BENCHMARK(BM_GraphCheckPaperSizeDeepRulesOverEveryNode)->Unit(benchmark::kMillisecond);
void BM_GraphCheckPaperSizeFourPremiseSixVariableBasis(benchmark::State& state) {
  GraphCheckPaperSize(state, FourPremiseSixVariableBasis());
}
BENCHMARK(BM_GraphCheckPaperSizeFourPremiseSixVariableBasis)->Unit(benchmark::kMillisecond);

// Growth of the graph checker with the number of robots (compatible settings
// of about one task per robot), with the builtin rules, with their 267
// shallow rules alone and with the small basis.
void GraphCheckGrowth(benchmark::State& state, const Domain& domain) {
  const int n = static_cast<int>(state.range(0));
  SettingGenerator gen(n, 4, domain);
  const Scenario s = gen.Compatible(n);
  CheckOptions options;
  options.method = CheckMethod::kGraph;
  int nodes = 0;
  for (auto _ : state) nodes = Check(s, options).graph_nodes;
  state.counters["robots"] = n;
  state.counters["tasks"] = static_cast<double>(s.tasks.size());
  state.counters["nodes"] = nodes;
}
void BM_GraphCheckGrowth(benchmark::State& state) { GraphCheckGrowth(state, BuiltinUavDomain()); }
BENCHMARK(BM_GraphCheckGrowth)->DenseRange(4, 14, 2)->Arg(18)->Unit(benchmark::kMillisecond);
void BM_GraphCheckGrowthFourPremiseSixVariableBasis(benchmark::State& state) {
  GraphCheckGrowth(state, FourPremiseSixVariableBasis());
}
BENCHMARK(BM_GraphCheckGrowthFourPremiseSixVariableBasis)
    ->DenseRange(4, 14, 2)
    ->Arg(18)
    ->Unit(benchmark::kMillisecond);
void BM_GraphCheckGrowthSmallBasis(benchmark::State& state) {
  GraphCheckGrowth(state, SmallBasis());
}
BENCHMARK(BM_GraphCheckGrowthSmallBasis)
    ->DenseRange(4, 14, 2)
    ->Arg(18)
    ->Arg(22)
    ->Arg(26)
    ->Unit(benchmark::kMillisecond);

// "Would adding this task keep the setting compatible?" with about 0.9 tasks
// per robot already held.
void BM_IncrementalCanAdd(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  SettingGenerator gen(n, 5);
  const Scenario s = gen.Compatible(n * 9 / 10);
  IncrementalChecker checker(s);
  for (const Task& t : s.tasks) checker.Add(t);
  std::vector<Task> probes;
  for (int i = 0; i < 256; ++i) probes.push_back(gen.Draw());
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(checker.CanAdd(probes[i++ % probes.size()]));
  state.counters["robots"] = n;
  state.counters["held"] = checker.size();
}
BENCHMARK(BM_IncrementalCanAdd)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace mtmr
