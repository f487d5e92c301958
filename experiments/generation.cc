// The paper's synthetic problems: vehicles, targets and obstacles drawn in a
// square, and the task offers of one problem (GenerateProblem).
#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>

#include "core/expects.h"
#include "experiments/experiments.h"

namespace mtmr {
namespace experiments {

using internal::Expects;

bool GenerationOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& message) {
    if (error) *error = "generation options: " + message;
    return false;
  };
  if (vehicles < 1) return fail("vehicles must be >= 1");
  if (monitoring_tasks < 0 || centroid_tasks < 0) return fail("task counts must be >= 0");
  if (!(centroid3_probability >= 0.0 && centroid3_probability <= 1.0))
    return fail("centroid3_probability must be in [0, 1]");
  if (centroid_tasks > 0 && vehicles < 3 && centroid3_probability > 0.0)
    return fail("C3 tasks need at least 3 vehicles");
  if (centroid_tasks > 0 && vehicles < 2) return fail("centroid tasks need at least 2 vehicles");
  if (!(world_size > 0.0 && std::isfinite(world_size))) return fail("world_size must be > 0");
  if (!(monitoring_range > 0.0)) return fail("monitoring_range must be > 0");
  if (!(centroid_tolerance > 0.0)) return fail("centroid_tolerance must be > 0");
  if (obstacles < 0) return fail("obstacles must be >= 0");
  if (!(obstacle_size > 0.0 && obstacle_size < world_size / 2))
    return fail("obstacle_size must be in (0, world_size / 2)");
  if (!(robot_radius > 0.0)) return fail("robot_radius must be > 0");
  return true;
}

bool operator==(const Problem& a, const Problem& b) {
  if (a.offers != b.offers || a.team.robots.size() != b.team.robots.size() ||
      a.team.targets.size() != b.team.targets.size() ||
      a.team.obstacles.size() != b.team.obstacles.size())
    return false;
  for (size_t i = 0; i < a.team.robots.size(); ++i)
    if (a.team.robots[i].id != b.team.robots[i].id || a.team.robots[i].start != b.team.robots[i].start)
      return false;
  for (size_t i = 0; i < a.team.targets.size(); ++i)
    if (a.team.targets[i].id != b.team.targets[i].id ||
        a.team.targets[i].position != b.team.targets[i].position)
      return false;
  for (size_t i = 0; i < a.team.obstacles.size(); ++i)
    if (a.team.obstacles[i].polygon != b.team.obstacles[i].polygon) return false;
  return true;
}

std::ostream& operator<<(std::ostream& os, const Problem& problem) {
  os << problem.team.size() << " robots, " << problem.offers.size() << " offers:";
  for (const TaskOffer& offer : problem.offers) os << "\n  " << offer;
  return os;
}

namespace {

bool InsideSquare(Vec2 p, const Obstacle& o, double margin) {
  const Vec2 lo = o.polygon[0], hi = o.polygon[2];
  return p.x > lo.x - margin && p.x < hi.x + margin && p.y > lo.y - margin &&
         p.y < hi.y + margin;
}

// A point uniform in [lo, hi]^2 outside every obstacle (by `margin`), by
// rejection; after 1000 tries the last draw is kept.
Vec2 FreePoint(double lo, double hi, const std::vector<Obstacle>& obstacles, double margin,
               Random* random) {
  Vec2 p;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    p = {random->UniformReal(lo, hi), random->UniformReal(lo, hi)};
    bool free = true;
    for (const Obstacle& o : obstacles) free = free && !InsideSquare(p, o, margin);
    if (free) break;
  }
  return p;
}

}  // namespace

Problem GenerateProblem(const GenerationOptions& options, Random* random) {
  std::string error;
  Expects(options.IsValid(&error), "GenerateProblem: invalid options");
  Problem problem;
  Team& team = problem.team;
  const double size = options.world_size;
  team.workspace = Workspace{{0.0, 0.0}, {size, size}};
  for (int k = 0; k < options.obstacles; ++k) {
    const double x = random->UniformReal(0.0, size - options.obstacle_size);
    const double y = random->UniformReal(0.0, size - options.obstacle_size);
    const double s = options.obstacle_size;
    Obstacle o;
    o.id = "b" + std::to_string(k + 1);
    o.polygon = {{x, y}, {x + s, y}, {x + s, y + s}, {x, y + s}};  // counter-clockwise
    team.obstacles.push_back(o);
  }
  const double clearance = 2.0 * options.robot_radius;
  for (int k = 0; k < options.vehicles; ++k) {
    Robot robot;
    robot.id = "v" + std::to_string(k + 1);
    robot.radius = options.robot_radius;
    robot.start = FreePoint(clearance, size - clearance, team.obstacles, clearance, random);
    team.robots.push_back(robot);
  }
  // The kinds in offer order.
  std::vector<OfferKind> kinds;
  int monitoring = options.monitoring_tasks, centroid = options.centroid_tasks;
  bool centroid_turn = options.centroid_first;
  while (monitoring + centroid > 0) {
    if ((centroid_turn && centroid > 0) || monitoring == 0) {
      kinds.push_back(OfferKind::kCentroid);
      --centroid;
    } else {
      kinds.push_back(OfferKind::kMonitoring);
      --monitoring;
    }
    centroid_turn = !centroid_turn;
  }
  const double margin = size / 4.0;
  for (size_t k = 0; k < kinds.size(); ++k) {
    const std::string number = std::to_string(k + 1);
    TaskOffer offer;
    offer.id = "o" + number;
    offer.kind = kinds[k];
    if (kinds[k] == OfferKind::kMonitoring) {
      offer.coalition_size = 1;
      offer.target = "t" + number;
      offer.range = options.monitoring_range;
      offer.line_of_sight = options.line_of_sight;
      Target target;
      target.id = offer.target;
      target.position = FreePoint(0.0, size, team.obstacles, 1.0, random);
      team.targets.push_back(target);
    } else {
      offer.coalition_size = random->Bernoulli(options.centroid3_probability) ? 3 : 2;
      offer.at_point = Vec2{random->UniformReal(margin, size - margin),
                            random->UniformReal(margin, size - margin)};
      offer.tolerance = options.centroid_tolerance;
    }
    problem.offers.push_back(offer);
  }
  return problem;
}

}  // namespace experiments
}  // namespace mtmr
