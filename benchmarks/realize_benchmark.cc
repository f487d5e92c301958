// Benchmarks of the numeric stage (docs/realize.md, "Performance"):
//   BM_Realize/100/50/20      100 robots, 50 tasks, 20 obstacles: target 50 ms median
//   BM_Realize/1000/500/100   1,000 robots, 500 tasks, 100 obstacles: target 1 s
//   BM_RealizeWarmStart       10 robots re-solved after the targets move: 5 ms
//   BM_RealizeResolve/change/warm   a 50-robot planted scenario re-solved after
//     one small change (change 0: one target moved 1 m; 1: one monitor task
//     added), from the previous answer (warm 1) or cold (warm 0); issue 24's
//     goal: warm >= 5x faster than cold (docs/performance.md, "Warm starts").
// Scenarios are generated deterministically (fixed seed): obstacles are boxes
// on a jittered grid, starts and targets in free space, tasks a mix of
// monitors (60%), centroids of 2 or 3 (25%) and relays (15%), each robot in at
// most one task.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "mtmr/check.h"
#include "mtmr/realize.h"
#include "mtmr/scenario.h"
#include "realize/planted.h"

namespace mtmr {
namespace {

struct Box {
  Vec2 lo, hi;
};

bool InsideAny(const std::vector<Box>& boxes, Vec2 p, double pad) {
  for (const Box& b : boxes) {
    if (p.x > b.lo.x - pad && p.x < b.hi.x + pad && p.y > b.lo.y - pad &&
        p.y < b.hi.y + pad) {
      return true;
    }
  }
  return false;
}

Instance Parse(const std::string& text) {
  return *Instance::Parse(text, nullptr);
}

Scenario Generate(int robots, int tasks, int obstacles, unsigned seed) {
  std::mt19937 rng(seed);
  Scenario s;
  s.file = "<benchmark>";
  s.domain = BuiltinUavDomain();
  // About 50 m x 50 m per 10 robots.
  const double side = 50.0 * std::sqrt(robots / 10.0 + 1.0);
  s.workspace = Workspace{{0, 0}, {side, side}};
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Box> boxes;
  const int cells = static_cast<int>(std::ceil(std::sqrt(obstacles)));
  const double cell = side / cells;
  for (int k = 0; k < obstacles; ++k) {
    const double cx = (k % cells + 0.5) * cell, cy = (k / cells + 0.5) * cell;
    const double w = cell * (0.1 + 0.25 * unit(rng));
    const double h = cell * (0.1 + 0.25 * unit(rng));
    Box b{{cx - w / 2, cy - h / 2}, {cx + w / 2, cy + h / 2}};
    boxes.push_back(b);
    Obstacle o;
    o.id = "o" + std::to_string(k);
    o.polygon = {b.lo, {b.hi.x, b.lo.y}, b.hi, {b.lo.x, b.hi.y}};
    s.obstacles.push_back(o);
  }
  auto free_point = [&] {
    for (;;) {
      const Vec2 p{side * (0.02 + 0.96 * unit(rng)), side * (0.02 + 0.96 * unit(rng))};
      if (!InsideAny(boxes, p, 1.0)) return p;
    }
  };
  for (int i = 0; i < robots; ++i) {
    Robot r;
    r.id = "v" + std::to_string(i);
    r.start = free_point();
    r.radius = 0.5;
    s.robots.push_back(r);
  }
  int next_robot = 0;
  int next_target = 0;
  auto new_target = [&](Vec2 near) {
    Target t;
    t.id = "t" + std::to_string(next_target++);
    Vec2 p;
    do {
      p = near + Vec2{40.0 * (unit(rng) - 0.5), 40.0 * (unit(rng) - 0.5)};
      p.x = std::clamp(p.x, 2.0, side - 2.0);
      p.y = std::clamp(p.y, 2.0, side - 2.0);
    } while (InsideAny(boxes, p, 1.0));
    t.position = p;
    s.targets.push_back(t);
    return t.id;
  };
  for (int k = 0; k < tasks && next_robot < robots; ++k) {
    Task t;
    t.id = "k" + std::to_string(k);
    const double kind = unit(rng);
    const int left = robots - next_robot;
    if (kind < 0.6 || left < 3) {
      const Robot& r = s.robots[next_robot++];
      t.type = TaskType::kMonitor;
      t.robots = {r.id};
      t.target = new_target(*r.start);
      t.range = 8.0;
      t.constraints = {{Parse("G(" + t.target + ")"), std::nullopt, {}},
                       {Parse("R(" + r.id + ", " + t.target + ")"), std::nullopt, {}}};
    } else if (kind < 0.85) {
      const int n = unit(rng) < 0.5 ? 2 : 3;
      t.type = TaskType::kCentroid;
      std::string args;
      Vec2 mean;
      for (int m = 0; m < n; ++m) {
        const Robot& r = s.robots[next_robot++];
        t.robots.push_back(r.id);
        args += (m ? ", " : "") + r.id;
        mean = mean + *r.start;
      }
      mean = (1.0 / n) * mean;
      t.at_point = mean + Vec2{10.0 * (unit(rng) - 0.5), 10.0 * (unit(rng) - 0.5)};
      t.tolerance = 0.5;
      t.constraints = {{Parse((n == 2 ? "C2(" : "C3(") + args + ")"), std::nullopt, {}}};
    } else {
      const Robot& relay = s.robots[next_robot++];
      const Robot& end = s.robots[next_robot++];
      t.type = TaskType::kRelay;
      t.robots = {relay.id};
      const std::string fixed = new_target(*end.start);
      t.between = {end.id, fixed};
      t.range = 30.0;
      t.constraints = {{Parse("M(" + end.id + ", " + fixed + ", " + relay.id + ")"),
                        std::nullopt, {}}};
    }
    s.tasks.push_back(t);
  }
  return s;
}

void BM_Realize(benchmark::State& state) {
  const Scenario scenario = Generate(static_cast<int>(state.range(0)),
                                     static_cast<int>(state.range(1)),
                                     static_cast<int>(state.range(2)), 7);
  RealizeOptions options;
  options.symbolic_cross_check = state.range(3) != 0;
  RealizeSummary summary;
  Realization r;
  for (auto _ : state) {
    r = Realize(scenario, options, &summary);
    benchmark::DoNotOptimize(r);
  }
  state.counters["realized"] = r.realized();
  state.counters["violated"] = static_cast<double>(r.ViolatedConstraints().size());
  state.counters["starts"] = summary.starts_tried;
  state.counters["iterations"] = summary.iterations;
  state.counters["solves"] = summary.solves;
  state.counters["pairs"] = summary.separation_pairs;
}
BENCHMARK(BM_Realize)
    ->ArgNames({"robots", "tasks", "obstacles", "symbolic"})
    ->Args({100, 50, 20, 1})
    ->Args({1000, 500, 100, 1})
    ->Args({1000, 500, 100, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_RealizeWarmStart(benchmark::State& state) {
  Scenario scenario = Generate(10, 6, 4, 11);
  RealizeOptions options;
  options.symbolic_cross_check = state.range(0) != 0;
  Realization previous = Realize(scenario, options, nullptr);
  const std::vector<Target> original = scenario.targets;
  RealizeSummary summary;
  int tick = 0;
  int realized = 0, ticks = 0;
  for (auto _ : state) {
    // Targets drift by up to 0.5 m and back.
    const double phase = 0.5 * std::sin(0.3 * ++tick);
    for (size_t k = 0; k < original.size(); ++k) {
      scenario.targets[k].position =
          *original[k].position + Vec2{phase, 0.5 * phase};
    }
    // The robots start where they are: the previous solution.
    for (Robot& robot : scenario.robots) robot.start = previous.positions.at(robot.id);
    previous = Realize(scenario, options, previous, &summary);
    realized += previous.realized();
    ++ticks;
  }
  state.counters["realized_fraction"] = static_cast<double>(realized) / std::max(ticks, 1);
  state.counters["iterations"] = summary.iterations;
}
BENCHMARK(BM_RealizeWarmStart)
    ->ArgNames({"symbolic"})
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The previous answer of a 50-robot planted scenario and the scenario after
// one small change that the answer no longer meets (so the warm start has to
// repair it, not merely accept it).  Change 0: the first target (in order)
// whose move by 1 m (+x, -x, +y or -y) breaks the answer; change 1: a new
// monitor task (range 4, no sight line) of a new target 4.5 m east of the
// first robot's answer.  The robots' starts stay where they were.
struct Resolve {
  Scenario changed;
  Realization previous;
  std::string change;
};

Resolve MakeResolve(int change, const RealizeOptions& options) {
  const PlantedScenario p = GeneratePlanted({/*robots=*/50, /*obstacles=*/8, /*seed=*/3});
  Resolve out;
  out.previous = Realize(p.scenario, options, nullptr);
  if (change == 1) {
    out.changed = p.scenario;
    const Robot& robot = out.changed.robots.front();
    Target t;
    t.id = "t_added";
    t.position = out.previous.positions.at(robot.id) + Vec2{4.5, 0.0};
    out.changed.targets.push_back(t);
    Task task;
    task.id = "k_added";
    task.type = TaskType::kMonitor;
    task.robots = {robot.id};
    task.target = t.id;
    task.range = 4.0;
    task.line_of_sight = false;
    task.constraints = {{Parse("G(" + t.id + ")"), std::nullopt, {}},
                        {Parse("R(" + robot.id + ", " + t.id + ")"), std::nullopt, {}}};
    out.changed.tasks.push_back(task);
    out.change = "task " + task.id + " added";
    return out;
  }
  for (size_t k = 0; k < p.scenario.targets.size(); ++k) {
    for (Vec2 d : {Vec2{1, 0}, Vec2{-1, 0}, Vec2{0, 1}, Vec2{0, -1}}) {
      Scenario s = p.scenario;
      s.targets[k].position = *s.targets[k].position + d;
      RealizeSummary summary;
      Realize(s, options, out.previous, &summary);
      if (summary.warm_start != "accepted as is") {
        out.changed = std::move(s);
        out.change = "target " + p.scenario.targets[k].id + " moved 1 m";
        return out;
      }
    }
  }
  out.changed = p.scenario;  // No move breaks the answer (not expected).
  out.change = "none";
  return out;
}

void BM_RealizeResolve(benchmark::State& state) {
  RealizeOptions options;
  options.symbolic_cross_check = false;  // Only the numeric stage is timed.
  const Resolve resolve = MakeResolve(static_cast<int>(state.range(0)), options);
  const bool warm = state.range(1) != 0;
  RealizeSummary summary;
  Realization r;
  for (auto _ : state) {
    r = warm ? Realize(resolve.changed, options, resolve.previous, &summary)
             : Realize(resolve.changed, options, &summary);
    benchmark::DoNotOptimize(r);
  }
  state.SetLabel(resolve.change + (warm ? ", warm start " + summary.warm_start : ", cold"));
  state.counters["previous_realized"] = resolve.previous.realized();
  state.counters["realized"] = r.realized();
  state.counters["starts"] = summary.starts_tried;
  state.counters["iterations"] = summary.iterations;
  state.counters["solves"] = summary.solves;
}
BENCHMARK(BM_RealizeResolve)
    ->ArgNames({"change", "warm"})
    ->Args({0, 0})
    ->Args({0, 1})
    ->Args({1, 0})
    ->Args({1, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace mtmr
