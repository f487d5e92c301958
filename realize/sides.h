// Internal to realize/: the non-convex constraints made convex by choosing a
// side.  Clearance from a convex obstacle piece holds when the robot is on
// the outer side of one of its edges (shifted by the radius); a sight line
// to a fixed point misses a convex piece when both ends are outside one of
// its edges, or when the whole piece lies on one side of the line through
// them; two robots are apart when they are ordered along a direction.  Each
// choice is a linear restriction, so the convex part plus the chosen sides
// is a convex problem (solved by realize/solve.cc) whose solutions satisfy
// the original constraints they replace.  No Ceres here.
#ifndef MTMR_REALIZE_SIDES_H_
#define MTMR_REALIZE_SIDES_H_

#include <utility>
#include <vector>

#include "geometry/geometry.h"
#include "realize/model.h"

namespace mtmr {
namespace realize_internal {

// sum_k terms[k].second . p(terms[k].first) >= bound.
struct Side {
  std::vector<std::pair<int, Vec2>> terms;
  double bound = 0.0;
  bool between_robots = false;  // Of a sight line between two robots.
};

// The sides chosen at positions `at` for every clearance (robot, convex
// piece) pair, sight line to a fixed point (convex piece near the segment)
// and robot pair closer than `cutoff` beyond what the constraint needs.  The
// side chosen is the one least violated at `at` (for clearance: the edge
// whose outer half-plane `at` is deepest in).  `rank` (one per robot, or
// empty for all 0) picks, for robot i, the rank[i]-th best side instead
// (cyclically): later starts try the other sides of the obstacles and the
// other orders of the pairs their violated robots are in.  A sight line
// between two robots gets a side (an edge with both outside) only when
// `between_robots`: the other way to pass, the line through both, is not
// linear, so that choice is the more restrictive.  Deterministic.
std::vector<Side> ChooseSides(const Model& model, const geometry::ObstacleMap& map,
                              const std::vector<Vec2>& at, double cutoff,
                              const std::vector<int>& rank, bool between_robots);

}  // namespace realize_internal
}  // namespace mtmr

#endif  // MTMR_REALIZE_SIDES_H_
