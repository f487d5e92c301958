// A planner built against the installed mtmr package (tests/consumer/).  It
// includes every public header, so the build shows that they need no private
// include path, then loads a scenario, checks it and realizes it.
//
//   consumer SCENARIO.yaml
//
// Prints "compatible: yes|no", "realized: yes|no" and every robot position;
// exits 0 when realized, 1 when not, 2 on bad input.
#include <iostream>
#include <optional>

#include "mtmr/assignment.h"
#include "mtmr/check.h"
#include "mtmr/error.h"
#include "mtmr/incremental.h"
#include "mtmr/info.h"
#include "mtmr/realize.h"
#include "mtmr/scenario.h"
#include "mtmr/simulation.h"
#include "mtmr/vec2.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: consumer SCENARIO.yaml\n";
    return 2;
  }
  mtmr::Error error;
  std::optional<mtmr::Scenario> scenario = mtmr::LoadScenario(argv[1], &error);
  if (!scenario) {
    std::cerr << error << "\n";
    return 2;
  }
  const mtmr::CheckResult check = mtmr::Check(*scenario, mtmr::CheckOptions{});
  std::cout << "compatible: " << (check ? "yes" : "no") << "\n";
  mtmr::RealizeSummary summary;
  const mtmr::Realization r = mtmr::Realize(*scenario, mtmr::RealizeOptions{}, &summary);
  std::cout << "realized: " << (r ? "yes" : "no") << "\n";
  for (const auto& [id, p] : r.positions) std::cout << id << " " << p << "\n";
  return r ? 0 : 1;
}
