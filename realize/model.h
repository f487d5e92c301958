// Internal to realize/: the scenario resolved into robot indices, fixed points
// and absolute tolerances.  The other concerns have files of their own:
// proofs.h (infeasibility certificates), recheck.h (the independent exact
// re-check), solve.h (Ceres).  No Ceres types here.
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
  bool warm = false;          // initial_positions named at least one robot.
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

// "%.6g".
std::string FormatNumber(double value);
std::string FormatPoint(Vec2 p);

}  // namespace realize_internal
}  // namespace mtmr

#endif  // MTMR_REALIZE_MODEL_H_
