// The paper's Solution Method: a multi-level graph of information instances,
// built bottom-up by rule application, with a footprint (the task constraints
// at its leaves) on every node.
#ifndef MTMR_CORE_GRAPH_CHECKER_H_
#define MTMR_CORE_GRAPH_CHECKER_H_

#include "mtmr/check.h"

namespace mtmr {
namespace internal {

// Fills verdict, graph_witness, graph_levels, graph_nodes of *result.
void GraphCheck(const Scenario& scenario, const CheckOptions& options, CheckResult* result);

// C(S) over the scenario's entities, unsorted.
std::vector<Instance> ClosureOf(const Scenario& scenario, const std::vector<Instance>& instances);

// Exact checker: fills verdict, exact_witness and rows of *result.
void ExactCheck(const Scenario& scenario, CheckResult* result);

}  // namespace internal
}  // namespace mtmr

#endif  // MTMR_CORE_GRAPH_CHECKER_H_
