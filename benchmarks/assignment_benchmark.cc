// Cost of the assignment rules (issue 4): synergy assignment of 25 offers on
// 7 robots with each checker, the optimal search, and one incremental query.
#include <benchmark/benchmark.h>

#include <vector>

#include "experiments/experiments.h"
#include "mtmr/assignment.h"
#include "mtmr/incremental.h"

namespace mtmr {
namespace {

experiments::Problem MakeProblem(int vehicles, int tasks, uint64_t seed) {
  experiments::GenerationOptions g;
  g.vehicles = vehicles;
  g.monitoring_tasks = tasks / 2;
  g.centroid_tasks = tasks - tasks / 2;
  experiments::Random random(seed);
  return experiments::GenerateProblem(g, &random);
}

void Run(benchmark::State& state, AssignmentRule rule, SettingTest test) {
  const experiments::Problem p =
      MakeProblem(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), 1);
  AssignmentOptions options;
  options.rule = rule;
  options.test = test;
  int assigned = 0;
  for (auto _ : state) {
    const AssignmentResult r = Assign(p.team, p.offers, options, nullptr);
    assigned = r.assigned();
    benchmark::DoNotOptimize(assigned);
  }
  state.counters["assigned"] = assigned;
}

void BM_Baseline(benchmark::State& state) {
  Run(state, AssignmentRule::kBaseline, SettingTest::kExact);
}
void BM_SynergyExact(benchmark::State& state) {
  Run(state, AssignmentRule::kSynergy, SettingTest::kExact);
}
void BM_SynergyGraph(benchmark::State& state) {
  Run(state, AssignmentRule::kSynergy, SettingTest::kGraph);
}
void BM_Optimal(benchmark::State& state) {
  Run(state, AssignmentRule::kOptimal, SettingTest::kExact);
}
BENCHMARK(BM_Baseline)->Args({7, 25});
BENCHMARK(BM_SynergyExact)->Args({7, 25})->Args({12, 25});
BENCHMARK(BM_SynergyGraph)->Args({7, 25})->Args({5, 12});
BENCHMARK(BM_Optimal)->Args({7, 25})->Args({12, 25});

// One CanAdd on a setting holding k tasks (7 robots).
void BM_IncrementalCanAdd(benchmark::State& state) {
  const experiments::Problem p = MakeProblem(7, 25, 2);
  AssignmentOptions options;
  const AssignmentResult r = Assign(p.team, p.offers, options, nullptr);
  IncrementalChecker checker(BuiltinUavDomain(), {"v1", "v2", "v3", "v4", "v5", "v6", "v7"},
                             [&] {
                               std::vector<std::string> ids;
                               for (const Target& t : p.team.targets) ids.push_back(t.id);
                               return ids;
                             }());
  int held = 0;
  for (const OfferDecision& d : r.decisions) {
    if (!d.accepted || held >= state.range(0)) continue;
    checker.Add(MakeTask(p.offers[d.offer], p.team, d.coalition));
    ++held;
  }
  const Task probe = MakeTask(CentroidOffer("probe", 3), p.team, {0, 3, 6});
  for (auto _ : state) benchmark::DoNotOptimize(checker.CanAdd(probe));
  state.counters["held"] = held;
}
BENCHMARK(BM_IncrementalCanAdd)->Arg(0)->Arg(3)->Arg(6);

}  // namespace
}  // namespace mtmr
