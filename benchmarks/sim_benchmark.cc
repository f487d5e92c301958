// One tick of the convoy simulation (controller: tasks, assignment, realize,
// goals; plus the world's integration), measured over the whole run: each
// iteration is the next tick, wrapping around at the end.  Also the whole
// default run.  docs/simulation.md, "Performance".  And one generated mission
// (issue 28: under 5 s of CPU each, docs/missions.md "Cost"): its generation
// and its whole run, by seed.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <vector>
#include <memory>

#include "mtmr/mission.h"
#include "mtmr/simulation.h"

namespace {

const mtmr::sim::SimulationConfig& Convoy() {
  static const mtmr::sim::SimulationConfig* config = [] {
    mtmr::Error error;
    auto c = mtmr::sim::LoadSimulationConfig(
        std::string(MTMR_SOURCE_DIR) + "/data/scenarios/convoy.yaml", &error);
    if (!c) {
      std::cerr << error << "\n";
      std::exit(2);
    }
    return new mtmr::sim::SimulationConfig(*c);
  }();
  return *config;
}

void BM_ConvoyTick(benchmark::State& state) {
  const mtmr::sim::SimulationConfig& config = Convoy();
  const int ticks = static_cast<int>(config.duration / config.time_step) + 1;
  auto world = std::make_unique<mtmr::sim::KinematicWorld>(config);
  auto controller = std::make_unique<mtmr::sim::Controller>(config);
  int tick = 0;
  std::vector<double> seconds;  // per tick, for the median counter
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    if (tick == ticks) {
      state.PauseTiming();
      world = std::make_unique<mtmr::sim::KinematicWorld>(config);
      controller = std::make_unique<mtmr::sim::Controller>(config);
      tick = 0;
      state.ResumeTiming();
    }
    mtmr::sim::WorldState observed = world->State();
    observed.time = tick * config.time_step;
    benchmark::DoNotOptimize(controller->Step(observed));
    world->Advance(controller->goals(), config.time_step);
    ++tick;
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(seconds.begin(), seconds.end());
  state.counters["tick_median_ms"] = 1e3 * seconds[seconds.size() / 2];
  state.counters["tick_max_ms"] = 1e3 * seconds.back();
}
BENCHMARK(BM_ConvoyTick)->Unit(benchmark::kMillisecond)->Iterations(401);

void BM_ConvoyRun(benchmark::State& state) {
  for (auto _ : state) {
    mtmr::sim::SimulationResult result = mtmr::sim::RunSimulation(Convoy(), {});
    benchmark::DoNotOptimize(result.metrics);
  }
}
BENCHMARK(BM_ConvoyRun)->Unit(benchmark::kMillisecond);

mtmr::sim::SimulationConfig Mission(uint64_t seed) {
  std::string message;
  const auto mission = mtmr::sim::GenerateMission(seed, {}, &message);
  mtmr::Error error;
  const auto config =
      mission ? mtmr::sim::ParseSimulationConfig(mission->yaml, mission->name, &error)
              : std::nullopt;
  if (!config) {
    std::cerr << message << error << "\n";
    std::exit(2);
  }
  return *config;
}

void BM_GenerateMission(benchmark::State& state) {
  uint64_t seed = 1;
  for (auto _ : state) {
    std::string error;
    benchmark::DoNotOptimize(mtmr::sim::GenerateMission(seed++, {}, &error));
  }
}
BENCHMARK(BM_GenerateMission)->Unit(benchmark::kMillisecond);

// The whole run of the mission of seed state.range(0) (the tuning set's
// first, its slowest (seed 5), the evaluation set's first and its slowest
// at dcdd295 (seed 1087).
void BM_GeneratedMissionRun(benchmark::State& state) {
  const mtmr::sim::SimulationConfig config = Mission(state.range(0));
  for (auto _ : state) {
    mtmr::sim::SimulationResult result = mtmr::sim::RunSimulation(config, {});
    benchmark::DoNotOptimize(result.metrics);
  }
}
BENCHMARK(BM_GeneratedMissionRun)
    ->Arg(1)
    ->Arg(5)
    ->Arg(1001)
    ->Arg(1087)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
