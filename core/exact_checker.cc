// The exact checker: NOTES.md's rank condition.  The setting is compatible iff
// the robots' coefficient rows of all task-chosen constraints are linearly
// independent over the rationals.
#include <algorithm>
#include <numeric>

#include "core/graph_checker.h"
#include "core/rational.h"
#include "core/row_echelon.h"
#include "core/semantics.h"

namespace mtmr {
namespace internal {

void ExactCheck(const Scenario& scenario, CheckResult* result) {
  const RobotColumns columns(scenario);
  RowEchelon echelon(columns.size());
  std::vector<ConstraintRef> refs;
  std::vector<int> origins;
  std::vector<mpq_class> coefficients;
  result->verdict = Verdict::kCompatible;
  for (size_t t = 0; t < scenario.tasks.size(); ++t) {
    const Task& task = scenario.tasks[t];
    for (size_t c = 0; c < task.constraints.size(); ++c) {
      const SparseRow row = RobotRow(scenario.domain, columns, task.constraints[c].instance);
      if (row.empty()) continue;  // An environment fact.
      const int origin = static_cast<int>(refs.size());
      refs.push_back({static_cast<int>(t), static_cast<int>(c)});
      ++result->rows;
      if (echelon.Insert(row, origin, &origins, &coefficients)) continue;
      // row - sum coefficients[k] * row(origins[k]) == 0.
      std::vector<std::pair<ConstraintRef, mpq_class>> relation;
      relation.emplace_back(refs[origin], mpq_class(1));
      for (size_t k = 0; k < origins.size(); ++k)
        relation.emplace_back(refs[origins[k]], -coefficients[k]);
      std::sort(relation.begin(), relation.end(),
                [](const auto& a, const auto& b) { return a.first < b.first; });
      ExactWitness witness;
      for (const auto& [ref, coefficient] : relation) {
        witness.constraints.push_back(ref);
        witness.coefficients.push_back(MpqToString(coefficient));
      }
      result->verdict = Verdict::kIncompatible;
      result->exact_witness = std::move(witness);
      return;
    }
  }
}

}  // namespace internal
}  // namespace mtmr
