// Warm starts over a distribution of planted scenarios (docs/performance.md,
// "Warm starts"; issue 24, item 1):
//
//   build/benchmarks/realize_warm [--count 200] [--seed 1] [--min-robots 30]
//       [--max-robots 60] [--max-obstacles 10]
//
// Scenario i is GeneratePlanted(PlantedMix(seed, i, ...)).  Three re-solves,
// each timed cold (Realize from the robots' starts) and warm, the better of
// 3 runs each, in-process, without the symbolic cross-check (only the numeric
// stage is timed), default RealizeOptions otherwise:
//   feasible: warm from the planted positions (a feasible guess);
//   moved:    the cold answer re-solved after target (i mod targets) moved
//             1 m (direction i * 1.3 rad), warm from that answer;
//   added:    the cold answer re-solved after a monitor task (range 4, no
//             sight line) of a new target 4.5 m from robot (i mod robots)'s
//             answer (direction i * 2.1 rad) was added, warm from that answer
//             (which it breaks: the robot must move at least 0.5 m).
// Prints per robot band and case: scenarios, realized cold and warm, the
// warm starts' outcomes (accepted / repaired / abandoned), the median and
// 90th-percentile warm/cold time ratio, the median speed-up, and the median
// speed-up of the repaired warm starts alone.  Exit
// status 1 when a feasible guess is not realized.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "mtmr/realize.h"
#include "mtmr/info.h"
#include "realize/planted.h"

namespace {

struct Case {
  int count = 0, cold_realized = 0, warm_realized = 0;
  std::map<std::string, int> outcomes;  // RealizeSummary::warm_start
  std::vector<double> ratio;            // warm / cold seconds
  std::vector<double> repaired_ratio;   // ... of the repaired warm starts
};

mtmr::Instance Parse(const std::string& text) { return *mtmr::Instance::Parse(text, nullptr); }

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5));
  return v[k];
}

// The better of three timed runs.
template <typename F>
double Time(const F& f, mtmr::Realization* out) {
  double best = 1e300;
  for (int run = 0; run < 3; ++run) {
    const auto t0 = std::chrono::steady_clock::now();
    *out = f();
    best = std::min(best,
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

void Measure(const mtmr::Scenario& scenario, const mtmr::RealizeOptions& options,
             const std::map<std::string, mtmr::Vec2>& guess, Case* c) {
  mtmr::Realization cold, warm;
  const double cold_s = Time([&] { return mtmr::Realize(scenario, options, nullptr); }, &cold);
  mtmr::RealizeOptions warm_options = options;
  warm_options.initial_positions = guess;
  mtmr::RealizeSummary summary;
  const double warm_s =
      Time([&] { return mtmr::Realize(scenario, warm_options, &summary); }, &warm);
  ++c->count;
  c->cold_realized += cold.realized();
  c->warm_realized += warm.realized();
  ++c->outcomes[summary.warm_start];
  c->ratio.push_back(warm_s / cold_s);
  if (summary.warm_start == "repaired") c->repaired_ratio.push_back(warm_s / cold_s);
}

int Usage(const char* argv0) {
  std::fprintf(stderr,
               "usage: %s [--count N] [--seed S] [--min-robots N] [--max-robots N] "
               "[--max-obstacles N]\n",
               argv0);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  int count = 200, min_robots = 30, max_robots = 60, max_obstacles = 10;
  unsigned long long seed = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (i + 1 >= argc) return Usage(argv[0]);
    const std::string value = argv[++i];
    if (arg == "--count") count = std::atoi(value.c_str());
    else if (arg == "--seed") seed = std::strtoull(value.c_str(), nullptr, 10);
    else if (arg == "--min-robots") min_robots = std::atoi(value.c_str());
    else if (arg == "--max-robots") max_robots = std::atoi(value.c_str());
    else if (arg == "--max-obstacles") max_obstacles = std::atoi(value.c_str());
    else return Usage(argv[0]);
  }
  if (count < 1 || min_robots < 2 || max_robots < min_robots || max_obstacles < 0) {
    return Usage(argv[0]);
  }
  mtmr::RealizeOptions options;
  options.symbolic_cross_check = false;
  const std::vector<std::pair<int, int>> bands = {{2, 29}, {30, 40}, {41, 50}, {51, 60},
                                                  {61, 1 << 30}};
  const std::vector<std::string> kinds = {"feasible", "moved", "added"};
  std::map<std::pair<int, int>, Case> cases;  // (band, kind)
  for (int i = 0; i < count; ++i) {
    const mtmr::PlantedOptions po = mtmr::PlantedMix(seed, i, max_robots, max_obstacles, min_robots);
    const mtmr::PlantedScenario planted = mtmr::GeneratePlanted(po);
    int band = 0;
    while (po.robots > bands[band].second) ++band;
    Measure(planted.scenario, options, planted.positions, &cases[{band, 0}]);
    const mtmr::Realization previous = mtmr::Realize(planted.scenario, options, nullptr);
    if (!previous.realized()) continue;
    if (!planted.scenario.targets.empty()) {
      mtmr::Scenario moved = planted.scenario;
      mtmr::Target& t = moved.targets[i % moved.targets.size()];
      *t.position = *t.position + mtmr::Vec2{std::cos(1.3 * i), std::sin(1.3 * i)};
      Measure(moved, options, previous.positions, &cases[{band, 1}]);
    }
    mtmr::Scenario added = planted.scenario;
    const mtmr::Robot& robot = added.robots[i % added.robots.size()];
    mtmr::Target target;
    target.id = "t_added";
    target.position = previous.positions.at(robot.id) +
                      4.5 * mtmr::Vec2{std::cos(2.1 * i), std::sin(2.1 * i)};
    added.targets.push_back(target);
    mtmr::Task task;
    task.id = "k_added";
    task.type = mtmr::TaskType::kMonitor;
    task.robots = {robot.id};
    task.target = target.id;
    task.range = 4.0;
    task.line_of_sight = false;
    task.constraints = {{Parse("G(t_added)"), std::nullopt, {}},
                        {Parse("R(" + robot.id + ", t_added)"), std::nullopt, {}}};
    added.tasks.push_back(task);
    Measure(added, options, previous.positions, &cases[{band, 2}]);
  }
  std::printf("warm starts on planted scenarios: count %d, seed %llu, robots %d..%d, "
              "obstacles 0..%d\n\n",
              count, seed, min_robots, max_robots, max_obstacles);
  std::printf("| robots | case | scenarios | cold realized | warm realized | accepted / "
              "repaired / abandoned | warm/cold median | warm/cold p90 | speed-up median | "
              "speed-up median, repaired |\n");
  std::printf("|---|---|---:|---:|---:|---|---:|---:|---:|---:|\n");
  bool feasible_missed = false;
  for (const auto& [key, c] : cases) {
    const auto [lo, hi] = bands[key.first];
    const std::string name =
        hi > 1000 ? std::to_string(lo) + "+" : std::to_string(lo) + "-" + std::to_string(hi);
    auto outcome = [&c = c](const char* k) {
      const auto it = c.outcomes.find(k);
      return it == c.outcomes.end() ? 0 : it->second;
    };
    const double median = Quantile(c.ratio, 0.5);
    const double repaired = Quantile(c.repaired_ratio, 0.5);
    const std::string repaired_text =
        c.repaired_ratio.empty() ? "-" : std::to_string(1.0 / repaired).substr(0, 5) + "x";
    std::printf("| %s | %s | %d | %d | %d | %d / %d / %d | %.3f | %.3f | %.1fx | %s |\n",
                name.c_str(), kinds[key.second].c_str(), c.count, c.cold_realized,
                c.warm_realized, outcome("accepted as is"), outcome("repaired"),
                outcome("abandoned"), median, Quantile(c.ratio, 0.9),
                median > 0.0 ? 1.0 / median : 0.0, repaired_text.c_str());
    if (key.second == 0 && c.warm_realized < c.count) feasible_missed = true;
  }
  return feasible_missed ? 1 : 0;
}
