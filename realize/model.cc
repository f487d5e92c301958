#include "realize/model.h"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <string>
#include <unordered_map>

namespace mtmr {
namespace realize_internal {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double Distance(Vec2 a, Vec2 b) { return Norm(a - b); }

void SetError(const Location& location, const std::string& message,
              Error* error) {
  error->location = location;
  error->message = message;
}


std::string JoinIds(const std::vector<std::string>& ids) {
  std::string out;
  for (size_t i = 0; i < ids.size(); ++i) {
    if (i > 0) out += ", ";
    out += ids[i];
  }
  return out;
}

}  // namespace

const char* KindName(Kind kind) {
  switch (kind) {
    case Kind::kRange: return "range";
    case Kind::kSight: return "sight";
    case Kind::kCentroid: return "centroid";
    case Kind::kRelayRange: return "relay_range";
    case Kind::kRelaySight: return "relay_sight";
    case Kind::kValue: return "value";
  }
  return "?";
}

std::string FormatNumber(double value) {
  if (value == 0.0) value = 0.0;  // No "-0".
  // std::to_chars with a precision prints exactly what printf's "%.6g" does
  // (the C++17 standard defines it so), several times faster than snprintf:
  // the re-check's sentences format a few numbers per constraint.
  char buffer[64];
  const std::to_chars_result r =
      std::to_chars(buffer, buffer + sizeof(buffer), value, std::chars_format::general, 6);
  return std::string(buffer, r.ptr);
}

std::string FormatPoint(Vec2 p) {
  return "[" + FormatNumber(p.x) + ", " + FormatNumber(p.y) + "]";
}

namespace {

// Step: robots (ids, radii), the workspace and the obstacles.
void CopyEntities(const Scenario& scenario, Model* m) {
  for (const Robot& robot : scenario.robots) {
    m->ids.push_back(robot.id);
    m->radius.push_back(robot.radius);
    m->max_radius = std::max(m->max_radius, robot.radius);
  }
  m->workspace = scenario.workspace;
  for (const Obstacle& obstacle : scenario.obstacles) {
    m->polygons.push_back({obstacle.polygon, obstacle.holes});
    m->obstacle_ids.push_back(obstacle.id);
  }
}

// Robot starts, target positions and centroid points.
std::vector<Vec2> KnownPositions(const Scenario& scenario) {
  std::vector<Vec2> known;
  for (const Robot& robot : scenario.robots) {
    if (robot.start) known.push_back(*robot.start);
  }
  for (const Target& target : scenario.targets) {
    if (target.position) known.push_back(*target.position);
  }
  for (const Task& task : scenario.tasks) {
    if (task.at_point) known.push_back(*task.at_point);
  }
  return known;
}

// Step: the extent (the workspace diagonal, else that of the box around
// every known position and obstacle vertex, 1 when 0) and the absolute
// tolerances.  *lo, *hi: that box.
void SetExtent(const Scenario& scenario, const RealizeOptions& options,
               const std::vector<Vec2>& known, Model* m, Vec2* lo, Vec2* hi) {
  std::vector<Vec2> everything = known;
  for (const Obstacle& obstacle : scenario.obstacles) {
    everything.insert(everything.end(), obstacle.polygon.begin(), obstacle.polygon.end());
  }
  *lo = {kInf, kInf};
  *hi = {-kInf, -kInf};
  if (m->workspace) {
    *lo = m->workspace->min;
    *hi = m->workspace->max;
  } else {
    for (Vec2 p : everything) {
      *lo = {std::min(lo->x, p.x), std::min(lo->y, p.y)};
      *hi = {std::max(hi->x, p.x), std::max(hi->y, p.y)};
    }
  }
  m->extent = everything.empty() && !m->workspace ? 0.0 : Distance(*lo, *hi);
  if (!(m->extent > 0.0) || !std::isfinite(m->extent)) m->extent = 1.0;
  m->feasibility_tolerance = options.feasibility_tolerance * m->extent;
  m->value_tolerance = options.value_tolerance * m->extent;
  m->solve_margin = options.solve_margin * m->extent;
}

// Step: the start of every robot and its first guess.  A robot without a
// start begins at the workspace centre, else the centroid of the known
// positions, else the origin; the k-th such robot is placed on a
// golden-angle spiral around that point so no two coincide.
void PlaceStarts(const Scenario& scenario, const RealizeOptions& options,
                 const std::vector<Vec2>& known, Model* m) {
  Vec2 centre;
  if (m->workspace) {
    centre = 0.5 * (m->workspace->min + m->workspace->max);
  } else if (!known.empty()) {
    for (Vec2 p : known) centre = centre + p;
    centre = (1.0 / known.size()) * centre;
  }
  const double spacing = m->max_radius > 0.0 ? 2.5 * m->max_radius : 1e-3 * m->extent;
  int unstarted = 0;
  for (const Robot& robot : scenario.robots) {
    Vec2 start = centre;
    if (robot.start) {
      start = *robot.start;
    } else {
      const double k = unstarted++;
      const double angle = 2.399963229728653 * k;
      const double r = spacing * std::sqrt(k);
      start = centre + Vec2{r * std::cos(angle), r * std::sin(angle)};
    }
    m->start.push_back(start);
    auto it = options.initial_positions.find(robot.id);
    m->warm = m->warm || it != options.initial_positions.end();
    m->initial.push_back(it != options.initial_positions.end() ? it->second : start);
  }
}

// Turns tasks into TaskConstraints, one task kind per method.
class TaskResolver {
 public:
  TaskResolver(const Scenario& scenario, const RealizeOptions& options, Model* model,
               Error* error)
      : scenario_(scenario), options_(options), m_(*model), error_(error) {
    // Id -> index, the first of equal ids as Scenario::FindRobot gives it
    // (a linear search per lookup was a good part of the model's cost).
    for (size_t i = 0; i < scenario.robots.size(); ++i) {
      robot_index_.emplace(scenario.robots[i].id, static_cast<int>(i));
    }
    for (size_t i = 0; i < scenario.targets.size(); ++i) {
      target_index_.emplace(scenario.targets[i].id, static_cast<int>(i));
    }
  }

  bool Add(int index) {
    const Task& task = scenario_.tasks[index];
    TaskConstraint base;
    base.task = index;
    base.task_id = task.id;
    switch (task.type) {
      case TaskType::kMonitor: return AddMonitor(task, base);
      case TaskType::kRelay: return AddRelay(task, base);
      case TaskType::kCentroid: return AddCentroid(task, base);
      case TaskType::kRaw: return AddValues(task, base);
    }
    return true;
  }
  double max_range() const { return max_range_; }

 private:
  static int IndexOf(const std::unordered_map<std::string, int>& index, const std::string& id) {
    const auto it = index.find(id);
    return it == index.end() ? -1 : it->second;
  }

  bool Fail(const Location& location, const std::string& message) {
    SetError(location, message, error_);
    return false;
  }
  bool Fail(const Task& task, const std::string& message) {
    return Fail(task.location, "task " + task.id + ": " + message);
  }

  // An entity id: a robot, or a target with a position.
  bool Resolve(const std::string& id, const Task& task, Anchor* anchor) {
    anchor->id = id;
    const int robot = IndexOf(robot_index_, id);
    if (robot >= 0) {
      anchor->robot = robot;
      return true;
    }
    const int target = IndexOf(target_index_, id);
    if (target < 0) return Fail(task, "unknown entity '" + id + "'");
    if (!scenario_.targets[target].position) {
      return Fail(task, "target " + id + " has no position; realize needs one");
    }
    anchor->robot = -1;
    anchor->point = *scenario_.targets[target].position;
    return true;
  }

  bool FindRobot(const Task& task, int* robot) {
    *robot = IndexOf(robot_index_, task.robots[0]);
    if (*robot < 0) return Fail(task, "'" + task.robots[0] + "' is not a robot");
    return true;
  }

  bool AddMonitor(const Task& task, TaskConstraint c) {
    if (task.robots.size() != 1 || task.target.empty()) {
      return Fail(task, "a monitor needs one robot and a target");
    }
    if (!task.range) return Fail(task, "monitor has no range; realize needs 'range'");
    if (!FindRobot(task, &c.robot) || !Resolve(task.target, task, &c.other)) return false;
    if (c.other.robot == c.robot) return Fail(task, "a robot cannot monitor itself");
    c.range = *task.range;
    max_range_ = std::max(max_range_, c.range);
    c.kind = Kind::kRange;
    m_.constraints.push_back(c);
    if (task.line_of_sight) {
      c.kind = Kind::kSight;
      m_.constraints.push_back(c);
    }
    return true;
  }

  bool AddRelay(const Task& task, const TaskConstraint& base) {
    if (task.robots.size() != 1 || task.between.size() != 2) {
      return Fail(task, "a relay needs one robot and two ends ('between')");
    }
    if (!task.range) return Fail(task, "relay has no range; realize needs 'range'");
    int relay = -1;
    if (!FindRobot(task, &relay)) return false;
    max_range_ = std::max(max_range_, *task.range);
    std::vector<TaskConstraint> ends;
    for (const std::string& end : task.between) {
      TaskConstraint c = base;
      c.robot = relay;
      if (!Resolve(end, task, &c.other)) return false;
      if (c.other.robot == relay) return Fail(task, "the relay cannot be one of its ends");
      c.range = *task.range;
      c.kind = Kind::kRelayRange;
      ends.push_back(c);
    }
    for (const TaskConstraint& c : ends) m_.constraints.push_back(c);
    if (task.line_of_sight) {
      for (TaskConstraint c : ends) {
        c.kind = Kind::kRelaySight;
        m_.constraints.push_back(c);
      }
    }
    return true;
  }

  bool AddCentroid(const Task& task, TaskConstraint c) {
    if (task.robots.empty()) return Fail(task, "a centroid needs a coalition");
    c.kind = Kind::kCentroid;
    std::map<int, double> terms;
    const double share = 1.0 / task.robots.size();
    for (const std::string& id : task.robots) {
      Anchor a;
      if (!Resolve(id, task, &a)) return false;
      if (a.is_robot()) {
        terms[a.robot] += share;
      } else {
        c.constant = c.constant + share * a.point;
      }
    }
    std::string at_name;
    if (task.at_point) {
      c.constant = c.constant - *task.at_point;
      at_name = FormatPoint(*task.at_point);
    } else if (!task.at_entity.empty()) {
      Anchor a;
      if (!Resolve(task.at_entity, task, &a)) return false;
      if (a.is_robot()) {
        terms[a.robot] -= 1.0;
      } else {
        c.constant = c.constant - a.point;
      }
      at_name = task.at_entity;
    } else {
      return Fail(task, "centroid has no 'at'; realize needs one");
    }
    for (const auto& [robot, coefficient] : terms) {
      if (coefficient != 0.0) c.terms.push_back({robot, coefficient});
    }
    c.tolerance =
        task.tolerance ? *task.tolerance : options_.default_centroid_tolerance * m_.extent;
    c.what = "centroid of " + JoinIds(task.robots) + " at " + at_name;
    m_.constraints.push_back(c);
    return true;
  }

  // Raw constraints with a value (those without are symbolic only).
  bool AddValues(const Task& task, const TaskConstraint& base) {
    for (const Constraint& constraint : task.constraints) {
      if (!constraint.value) continue;
      const Location& where =
          constraint.location.file.empty() && constraint.location.line == 0
              ? task.location
              : constraint.location;
      const int type = scenario_.domain.FindType(constraint.instance.type);
      if (type < 0 || scenario_.domain.types[type].arity() !=
                          static_cast<int>(constraint.instance.referents.size())) {
        return Fail(where, "task " + task.id + ": " + constraint.instance.ToString() +
                               " has no linear semantics in domain '" +
                               scenario_.domain.name + "'");
      }
      TaskConstraint c = base;
      c.kind = Kind::kValue;
      std::map<int, double> terms;
      const InfoType& info = scenario_.domain.types[type];
      for (size_t k = 0; k < constraint.instance.referents.size(); ++k) {
        Anchor a;
        if (!Resolve(constraint.instance.referents[k], task, &a)) {
          error_->location = where;
          return false;
        }
        const double coefficient = info.coefficients[k].ToDouble();
        if (a.is_robot()) {
          terms[a.robot] += coefficient;
        } else {
          c.constant = c.constant + coefficient * a.point;
        }
      }
      c.constant = c.constant - *constraint.value;
      for (const auto& [robot, coefficient] : terms) {
        if (coefficient != 0.0) c.terms.push_back({robot, coefficient});
      }
      c.tolerance = m_.value_tolerance;
      c.what = constraint.instance.ToString() + " = " + FormatPoint(*constraint.value);
      m_.constraints.push_back(c);
    }
    return true;
  }

  const Scenario& scenario_;
  const RealizeOptions& options_;
  Model& m_;
  Error* error_;
  double max_range_ = 0.0;
  std::unordered_map<std::string, int> robot_index_;   // Robot id -> index.
  std::unordered_map<std::string, int> target_index_;  // Target id -> index.
};

// Step: a box around everything (for sight seeds).
void SetSeedBounds(Vec2 lo, Vec2 hi, double max_range, Model* m) {
  if (m->workspace) {
    m->bounds_min = m->workspace->min;
    m->bounds_max = m->workspace->max;
    return;
  }
  for (Vec2 p : m->initial) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  const double pad = max_range + 2.0 * m->max_radius + 0.1 * m->extent;
  m->bounds_min = lo - Vec2{pad, pad};
  m->bounds_max = hi + Vec2{pad, pad};
}

}  // namespace

bool BuildModel(const Scenario& scenario, const RealizeOptions& options, Model* model,
                Error* error) {
  assert(model != nullptr && error != nullptr);
  *model = Model();
  CopyEntities(scenario, model);
  const std::vector<Vec2> known = KnownPositions(scenario);
  Vec2 lo, hi;
  SetExtent(scenario, options, known, model, &lo, &hi);
  PlaceStarts(scenario, options, known, model);
  TaskResolver resolver(scenario, options, model, error);
  for (int t = 0; t < static_cast<int>(scenario.tasks.size()); ++t) {
    if (!resolver.Add(t)) return false;
  }
  SetSeedBounds(lo, hi, resolver.max_range(), model);
  return true;
}

}  // namespace realize_internal
}  // namespace mtmr
