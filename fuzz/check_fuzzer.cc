// libFuzzer target: load a scenario and check it with both methods (small
// graph limits).  Any crash, sanitizer report or broken invariant below is a
// finding (docs/robustness.md).  Built as fuzz_check (clang, MTMR_FUZZ=ON)
// and as fuzz_check_replay, which replays fuzz/corpus/check under CTest.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "mtmr/check.h"
#include "mtmr/scenario.h"

namespace {

void Fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_check: %s\n%s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 64 * 1024) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  mtmr::Error error;
  const std::optional<mtmr::Scenario> scenario = mtmr::ParseScenario(text, "fuzz.yaml", &error);
  if (!scenario) {
    // Bad input must come with a message naming the file.
    if (error.message.empty()) Fail("rejected without a message", text);
    if (error.ToString().rfind("fuzz.yaml", 0) != 0) Fail("error not located", error.ToString());
    return 0;
  }
  if (scenario->robots.size() > 24 || scenario->tasks.size() > 24) return 0;
  mtmr::CheckOptions exact;
  const mtmr::CheckResult e = mtmr::Check(*scenario, exact);
  if (e.verdict == mtmr::Verdict::kIncompatible && !e.exact_witness)
    Fail("incompatible without an exact witness", text);
  (void)e.BriefReport(*scenario);
  (void)e.ToJson(*scenario);
  mtmr::CheckOptions graph;
  graph.method = mtmr::CheckMethod::kGraph;
  graph.max_graph_nodes = 5000;
  graph.max_graph_levels = 12;
  // The join work too: four-premise rules over thousands of nodes would
  // otherwise let one input run for minutes under ASan.
  graph.max_graph_matches = 2000000;
  const mtmr::CheckResult g = mtmr::Check(*scenario, graph);
  if (g.verdict == mtmr::Verdict::kIncompatible && !g.graph_witness)
    Fail("incompatible without a graph witness", text);
  (void)g.BriefReport(*scenario);
  // What is written back must load again, to the same exact verdict.
  const std::string yaml = mtmr::ScenarioToYaml(*scenario);
  mtmr::Error back_error;
  const std::optional<mtmr::Scenario> back = mtmr::ParseScenario(yaml, "back.yaml", &back_error);
  if (!back) Fail("ScenarioToYaml output does not load", back_error.ToString() + "\n" + yaml);
  if (mtmr::Check(*back, exact).verdict != e.verdict) Fail("verdict changed on write-back", yaml);
  return 0;
}
