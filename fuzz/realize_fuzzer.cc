// libFuzzer target: load a scenario and realize it with small iteration and
// time limits.  Built as fuzz_realize (clang, MTMR_FUZZ=ON) and as
// fuzz_realize_replay, which replays fuzz/corpus/realize under CTest.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <string>

#include "mtmr/realize.h"
#include "mtmr/scenario.h"

namespace {

void Fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_realize: %s\n%s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 16 * 1024) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  mtmr::Error error;
  const std::optional<mtmr::Scenario> scenario = mtmr::ParseScenario(text, "fuzz.yaml", &error);
  if (!scenario) {
    if (error.message.empty()) Fail("rejected without a message", text);
    return 0;
  }
  size_t vertices = 0;
  for (const mtmr::Obstacle& o : scenario->obstacles) {
    vertices += o.polygon.size();
    for (const auto& h : o.holes) vertices += h.size();
  }
  if (scenario->robots.size() > 12 || scenario->tasks.size() > 16 || vertices > 64) return 0;
  mtmr::RealizeOptions options;
  options.max_starts = 2;
  options.movement_iterations = 5;
  options.max_iterations = 15;
  options.max_pair_rounds = 2;
  options.time_limit = 0.5;
  const mtmr::Realization r = mtmr::Realize(*scenario, options, nullptr);
  if (r.status == mtmr::RealizeStatus::kInvalidInput) {
    if (r.error.message.empty()) Fail("invalid input without a message", text);
    return 0;
  }
  if (r.positions.size() != scenario->robots.size()) Fail("not one position per robot", text);
  if (r.realized()) {
    for (const auto& [id, p] : r.positions)
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) Fail("realized with a non-finite position", text);
    for (const mtmr::ConstraintReport& c : r.constraints)
      if (!c.satisfied) Fail("realized with a violated constraint", text);
  }
  std::ostringstream os;
  os << r;
  return 0;
}
