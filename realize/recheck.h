// Internal to realize/: the exact re-check, the judge of every answer.
//
// It is independent of the solver by design: it reads only the model (the
// scenario's constraints) and the positions, never a residual, a cost, a
// margin the solver aimed for or anything else solve.cc computes.  Distances
// are computed in double precision; sight lines use the exact predicates of
// ObstacleMap::SegmentBlocked; separation tests all pairs.  A position set is
// realized only when every report here is satisfied.  No Ceres here.
#ifndef MTMR_REALIZE_RECHECK_H_
#define MTMR_REALIZE_RECHECK_H_

#include <vector>

#include "geometry/geometry.h"
#include "mtmr/realize.h"
#include "realize/model.h"

namespace mtmr {
namespace realize_internal {

// A re-checked constraint with the robots it involves (for re-seeding).
struct CheckedConstraint {
  ConstraintReport report;
  std::vector<int> robots;
  double violation = 0.0;  // max(0, -margin) for unsatisfied, else 0.
};

// Re-checks every constraint at `positions` with exact predicates, in the
// order documented for Realization::constraints.  With `details` false the
// reports' `detail` sentences are left empty, and a sight line that holds
// gets margin 0 instead of its clearance from every obstacle edge (an
// informational margin that costs a pass over all edges per line): the
// search's own judging needs only the verdicts and the violations, and
// formatting and the clearances were a good part of its cost.  Every report
// that reaches a Realization comes from a call with `details` true.
std::vector<CheckedConstraint> Recheck(const Model& model,
                                       const geometry::ObstacleMap& map,
                                       const std::vector<Vec2>& positions,
                                       bool details = true);

}  // namespace realize_internal
}  // namespace mtmr

#endif  // MTMR_REALIZE_RECHECK_H_
