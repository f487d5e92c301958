// Test helper: the simulation file of generated mission `seed`
// (GenerateMission with the default options), parsed.  Failures are
// reported as test failures.
#ifndef MTMR_TESTS_GENERATED_MISSION_H_
#define MTMR_TESTS_GENERATED_MISSION_H_

#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <string>

#include "mtmr/mission.h"
#include "mtmr/simulation.h"

namespace mtmr {
namespace sim {

inline SimulationConfig Generated(uint64_t seed) {
  std::string error;
  const std::optional<GeneratedMission> mission = GenerateMission(seed, {}, &error);
  EXPECT_TRUE(mission.has_value()) << error;
  if (!mission) return {};
  Error parse_error;
  const std::optional<SimulationConfig> config =
      ParseSimulationConfig(mission->yaml, mission->name + ".yaml", &parse_error);
  EXPECT_TRUE(config.has_value()) << parse_error;
  return config ? *config : SimulationConfig{};
}

}  // namespace sim
}  // namespace mtmr

#endif  // MTMR_TESTS_GENERATED_MISSION_H_
