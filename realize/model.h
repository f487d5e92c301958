// Internal to realize/: the scenario resolved into robot indices, fixed points
// and absolute tolerances, the cheap infeasibility proofs, and the exact
// re-check.  No Ceres types here.
#ifndef MTMR_REALIZE_MODEL_H_
#define MTMR_REALIZE_MODEL_H_

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "geometry/geometry.h"
#include "mtmr/error.h"
#include "mtmr/realize.h"
#include "mtmr/scenario.h"
#include "mtmr/vec2.h"

namespace mtmr {
namespace realize_internal {

// An entity a constraint refers to: a robot (a variable) or a fixed point.
struct Anchor {
  int robot = -1;  // Index into Model::ids, or -1 for a fixed point.
  Vec2 point;      // The fixed point when robot == -1.
  std::string id;
  bool is_robot() const { return robot >= 0; }
};

enum class Kind { kRange, kSight, kCentroid, kRelayRange, kRelaySight, kValue };
const char* KindName(Kind kind);

// One numeric constraint of a task.
//  kRange, kRelayRange: |p(robot) - p(other)| <= range.
//  kSight, kRelaySight: segment p(robot)-p(other) not through an obstacle.
//  kCentroid: |sum terms + constant| <= tolerance.
//  kValue:    |sum terms + constant| <= tolerance (an equality; tolerance is
//             the value tolerance).
struct TaskConstraint {
  Kind kind = Kind::kRange;
  int task = -1;
  std::string task_id;
  int robot = -1;
  Anchor other;
  double range = 0.0;
  std::vector<std::pair<int, double>> terms;  // Unique robots, ascending.
  Vec2 constant;
  double tolerance = 0.0;
  std::string what;  // "centroid of v1, v2, v3 at t0", "R(v1, v2) = [1, 0]"
};

struct Model {
  std::vector<std::string> ids;
  std::vector<Vec2> start;    // Movement reference (given or default).
  std::vector<Vec2> initial;  // First initial guess.
  std::vector<double> radius;
  std::vector<TaskConstraint> constraints;
  std::optional<Workspace> workspace;
  std::vector<geometry::PolygonWithHoles> polygons;
  std::vector<std::string> obstacle_ids;
  double extent = 1.0;
  double feasibility_tolerance = 0.0;  // Absolute.
  double value_tolerance = 0.0;        // Absolute.
  double solve_margin = 0.0;           // Absolute.
  double max_radius = 0.0;
  Vec2 bounds_min, bounds_max;  // A box around everything (seeds).
};

// Resolves `scenario`.  False and *error (located) on input realize cannot
// use (a monitor or relay without range, a target without position, ...).
bool BuildModel(const Scenario& scenario, const RealizeOptions& options,
                Model* model, Error* error);

// A cheap proof that no positions exist, or "".
std::string ProveInfeasible(const Model& model,
                            const geometry::ObstacleMap& map);

// A re-checked constraint with the robots it involves (for re-seeding).
struct CheckedConstraint {
  ConstraintReport report;
  std::vector<int> robots;
  double violation = 0.0;  // max(0, -margin) for unsatisfied, else 0.
};

// Re-checks every constraint at `positions` with exact predicates, in the
// order documented for Realization::constraints.
std::vector<CheckedConstraint> Recheck(const Model& model,
                                       const geometry::ObstacleMap& map,
                                       const std::vector<Vec2>& positions);

// Pairs (i < j, ascending) of robots whose centres are closer than
// radius_i + radius_j + cutoff.  Sort-and-sweep; deterministic.
std::vector<std::pair<int, int>> NearPairs(const std::vector<Vec2>& positions,
                                           const std::vector<double>& radius,
                                           double cutoff);

// "%.6g".
std::string FormatNumber(double value);
std::string FormatPoint(Vec2 p);

}  // namespace realize_internal
}  // namespace mtmr

#endif  // MTMR_REALIZE_MODEL_H_
