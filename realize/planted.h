// Planted-feasible scenarios for testing and measuring Realize (docs/realize.md,
// "Planted-feasible scenarios").  Positions come first; every task is built to
// hold at them with margin, obstacles are placed where they neither touch a
// robot nor block a sight line, and robots are shared between tasks.  So a
// solution is known to exist, and any `proven_infeasible` is a false proof.
//
// Example:
//   mtmr::PlantedScenario p = mtmr::GeneratePlanted({/*robots=*/12, /*obstacles=*/4, 7});
//   mtmr::Realization r = mtmr::Realize(p.scenario, {}, nullptr);   // expect realized
//   // p.positions satisfy every constraint (with margin), p.yaml is the file.
#ifndef MTMR_REALIZE_PLANTED_H_
#define MTMR_REALIZE_PLANTED_H_

#include <cstdint>
#include <map>
#include <string>

#include "mtmr/scenario.h"
#include "mtmr/vec2.h"

namespace mtmr {

struct PlantedOptions {
  int robots = 10;       // Number of robots, >= 2.
  int obstacles = 3;     // Obstacles placed (fewer if no room is found), >= 0.
  std::uint64_t seed = 1;
  // Centroid tolerance (m) of every centroid task.  Default 0.2.
  double centroid_tolerance = 0.2;
};

struct PlantedScenario {
  std::string yaml;                        // The scenario file (ParseScenario).
  Scenario scenario;                       // yaml, parsed.
  std::map<std::string, Vec2> positions;   // The planted solution, by robot id.
};

// Deterministic in the options (its own generator, no global state).  Aborts
// (asserts) if the generated text does not parse: that is a bug here.
PlantedScenario GeneratePlanted(const PlantedOptions& options);

// The options of scenario `index` of the documented mixed runs: robots drawn
// from min_robots..max_robots, obstacles from 0..max_obstacles, seed derived
// from (seed, index).  The defaults are the run of 2,000 up to 30 robots; the
// large run is (31, 100, 16).  With min_robots 4 the draws are those of
// before min_robots existed.
PlantedOptions PlantedMix(std::uint64_t seed, int index, int max_robots = 30,
                          int max_obstacles = 10, int min_robots = 4);

}  // namespace mtmr

#endif  // MTMR_REALIZE_PLANTED_H_
