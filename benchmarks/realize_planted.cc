// The documented planted-feasible run of Realize (docs/realize.md,
// "Planted-feasible scenarios"):
//
//   build/benchmarks/realize_planted [--count 2000] [--seed 1] [--min-robots 4]
//       [--max-robots 30] [--max-obstacles 10] [--write DIR] [--only I]
//       [--min-realized PERCENT]
//
// (The large run: --count 500 --min-robots 31 --max-robots 100
// --max-obstacles 16.)  Scenario i has PlantedMix(seed, i, max_robots,
// max_obstacles, min_robots) robots and obstacles; each is realized
// in-process with the default RealizeOptions (symbolic cross-check included)
// and its wall time measured.  Prints a markdown table per robot-count band:
// scenarios, realized, not found, proven infeasible (each one a false proof),
// median, p99 and maximum seconds, and how many were realized only by a
// random start (after the starts, the seeds; RealizeSummary::starts_by_origin,
// each listed on stderr).  --write DIR also writes every scenario as
// DIR/planted_NNNN.yaml and the results as DIR/mtmr.csv, the input of
// benchmarks/python/realize_vs_scipy.py --planted DIR.  Exit status 1 when
// any scenario is proven infeasible, or fewer than --min-realized percent
// are realized.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "mtmr/realize.h"
#include "realize/planted.h"

namespace {

struct Band {
  int count = 0, realized = 0, not_found = 0, proven = 0;
  int realized_random = 0;  // Realized by a random start (RealizeSummary).
  std::vector<double> seconds;
};

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5));
  return v[k];
}

int Usage(const char* argv0) {
  std::fprintf(stderr,
               "usage: %s [--count N] [--seed S] [--min-robots N] [--max-robots N] "
               "[--max-obstacles N] [--write DIR] [--only I] [--min-realized PERCENT]\n",
               argv0);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  int count = 2000, min_robots = 4, max_robots = 30, max_obstacles = 10;
  unsigned long long seed = 1;
  std::string write_dir;
  int only = -1;  // --only I: scenario I alone (to look at one miss).
  double min_realized = 0.0;  // --min-realized P: exit 1 below P % realized.
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (i + 1 >= argc) return Usage(argv[0]);
    const std::string value = argv[++i];
    if (arg == "--count") count = std::atoi(value.c_str());
    else if (arg == "--seed") seed = std::strtoull(value.c_str(), nullptr, 10);
    else if (arg == "--min-robots") min_robots = std::atoi(value.c_str());
    else if (arg == "--max-robots") max_robots = std::atoi(value.c_str());
    else if (arg == "--max-obstacles") max_obstacles = std::atoi(value.c_str());
    else if (arg == "--write") write_dir = value;
    else if (arg == "--only") only = std::atoi(value.c_str());
    else if (arg == "--min-realized") min_realized = std::atof(value.c_str());
    else return Usage(argv[0]);
  }
  if (count < 1 || min_robots < 2 || max_robots < min_robots || max_obstacles < 0) {
    return Usage(argv[0]);
  }
  std::ofstream csv;
  if (!write_dir.empty()) {
    csv.open(write_dir + "/mtmr.csv");
    if (!csv) {
      std::fprintf(stderr, "cannot write %s/mtmr.csv\n", write_dir.c_str());
      return 2;
    }
    csv << "index,robots,obstacles,status,certificate,seconds,violated\n";
  }
  const std::vector<std::pair<int, int>> bands = {{4, 10},  {11, 20}, {21, 30},     {31, 45},
                                                  {46, 60}, {61, 100}, {101, 1 << 30}};
  std::map<int, Band> by_band;
  Band all;
  double worst = 0.0;
  int worst_index = -1;
  for (int i = only >= 0 ? only : 0; i < (only >= 0 ? only + 1 : count); ++i) {
    const mtmr::PlantedOptions options = mtmr::PlantedMix(seed, i, max_robots, max_obstacles, min_robots);
    const mtmr::PlantedScenario planted = mtmr::GeneratePlanted(options);
    const auto t0 = std::chrono::steady_clock::now();
    mtmr::RealizeSummary summary;
    const mtmr::Realization r = mtmr::Realize(planted.scenario, mtmr::RealizeOptions{}, &summary);
    const bool by_random = r.realized() && summary.starts_by_origin.find("random") != std::string::npos;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    int band = 0;
    while (options.robots > bands[band].second) ++band;
    for (Band* b : {&by_band[band], &all}) {
      ++b->count;
      b->realized += r.realized();
      b->realized_random += by_random;
      b->not_found += r.status == mtmr::RealizeStatus::kNotFound;
      b->proven += r.status == mtmr::RealizeStatus::kProvenInfeasible;
      b->seconds.push_back(seconds);
    }
    if (seconds > worst) {
      worst = seconds;
      worst_index = i;
    }
    std::string violated;
    for (const std::string& v : r.ViolatedConstraints()) violated += (violated.empty() ? "" : " ") + v;
    if (by_random) {
      std::fprintf(stderr, "#%d (%d robots, %d obstacles): realized after %d starts (%s)\n", i,
                   options.robots, options.obstacles, summary.starts_tried,
                   summary.starts_by_origin.c_str());
    }
    if (!r.realized()) {
      std::fprintf(stderr, "#%d (%d robots, %d obstacles, seed %llu): %s %s\n", i,
                   options.robots, options.obstacles,
                   static_cast<unsigned long long>(options.seed),
                   mtmr::RealizeStatusName(r.status), r.reason.c_str());
    }
    if (!write_dir.empty()) {
      char name[64];
      std::snprintf(name, sizeof(name), "/planted_%04d.yaml", i);
      std::ofstream(write_dir + name) << planted.yaml;
      csv << i << "," << options.robots << "," << planted.scenario.obstacles.size() << ","
          << mtmr::RealizeStatusName(r.status) << "," << r.certificate << "," << seconds << ","
          << violated << "\n";
    }
  }
  std::printf("planted-feasible scenarios: count %d, seed %llu, robots %d..%d, obstacles 0..%d\n\n",
              count, seed, min_robots, max_robots, max_obstacles);
  std::printf("| robots | scenarios | realized | by random starts | not found | proven infeasible | median s | p99 s | max s |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  auto row = [](const std::string& name, const Band& b) {
    std::printf("| %s | %d | %d (%.2f %%) | %d | %d | %d | %.4f | %.4f | %.4f |\n", name.c_str(),
                b.count, b.realized, 100.0 * b.realized / std::max(1, b.count), b.realized_random,
                b.not_found,
                b.proven, Quantile(b.seconds, 0.5), Quantile(b.seconds, 0.99),
                Quantile(b.seconds, 1.0));
  };
  for (const auto& [band, b] : by_band) {
    const auto [lo, hi] = bands[band];
    row(hi > 1000 ? std::to_string(lo) + "+" : std::to_string(lo) + "-" + std::to_string(hi), b);
  }
  row("all", all);
  std::printf("\nslowest: #%d, %.4f s\n", worst_index, worst);
  const bool too_few = 100.0 * all.realized < min_realized * all.count;
  if (too_few) std::printf("realized below --min-realized %.2f %%\n", min_realized);
  return all.proven > 0 || too_few ? 1 : 0;
}
