#include "realize/model.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <numeric>

namespace mtmr {
namespace realize_internal {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double Distance(Vec2 a, Vec2 b) { return Norm(a - b); }

Vec2 PositionOf(const Anchor& anchor, const std::vector<Vec2>& positions) {
  return anchor.is_robot() ? positions[anchor.robot] : anchor.point;
}

void SetError(const Location& location, const std::string& message,
              Error* error) {
  error->location = location;
  error->message = message;
}

// Distance from p to segment a-b.
double PointSegmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = Dot(ab, ab);
  double t = len2 > 0.0 ? Dot(p - a, ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return Distance(p, a + t * ab);
}

double Cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

bool SegmentsIntersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double d1 = Cross(b - a, c - a);
  const double d2 = Cross(b - a, d - a);
  const double d3 = Cross(d - c, a - c);
  const double d4 = Cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0) || d1 == 0 || d2 == 0) &&
         ((d3 > 0) != (d4 > 0) || d3 == 0 || d4 == 0) &&
         !(d1 == 0 && d2 == 0 && d3 == 0 && d4 == 0 &&
           // Collinear: overlap only when the projections meet.
           (std::max(a.x, b.x) < std::min(c.x, d.x) ||
            std::max(c.x, d.x) < std::min(a.x, b.x) ||
            std::max(a.y, b.y) < std::min(c.y, d.y) ||
            std::max(c.y, d.y) < std::min(a.y, b.y)));
}

double SegmentSegmentDistance(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  if (SegmentsIntersect(a, b, c, d)) return 0.0;
  return std::min(std::min(PointSegmentDistance(a, c, d),
                           PointSegmentDistance(b, c, d)),
                  std::min(PointSegmentDistance(c, a, b),
                           PointSegmentDistance(d, a, b)));
}

// Distance of segment a-b from every obstacle boundary (informational margin
// of an unblocked sight line).
double SegmentClearance(const Model& model, Vec2 a, Vec2 b) {
  double best = kInf;
  auto ring_distance = [&](const geometry::Ring& ring) {
    for (size_t i = 0; i < ring.size(); ++i) {
      const Vec2 c = ring[i];
      const Vec2 d = ring[(i + 1) % ring.size()];
      best = std::min(best, SegmentSegmentDistance(a, b, c, d));
    }
  };
  for (const geometry::PolygonWithHoles& polygon : model.polygons) {
    ring_distance(polygon.outer);
    for (const geometry::Ring& hole : polygon.holes) ring_distance(hole);
  }
  return best;
}

Vec2 LinearValue(const TaskConstraint& c, const std::vector<Vec2>& positions) {
  Vec2 value = c.constant;
  for (const auto& [robot, coefficient] : c.terms) {
    value = value + coefficient * positions[robot];
  }
  return value;
}

std::string JoinIds(const std::vector<std::string>& ids) {
  std::string out;
  for (size_t i = 0; i < ids.size(); ++i) {
    if (i > 0) out += ", ";
    out += ids[i];
  }
  return out;
}

// Nearest other robot (by surface distance) of every robot: sweep over x.
void NearestNeighbours(const std::vector<Vec2>& positions,
                       const std::vector<double>& radius,
                       std::vector<int>* nearest,
                       std::vector<double>* margin) {
  const int n = static_cast<int>(positions.size());
  nearest->assign(n, -1);
  margin->assign(n, kInf);
  if (n < 2) return;
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    if (positions[a].x != positions[b].x) return positions[a].x < positions[b].x;
    return a < b;
  });
  const double max_radius = *std::max_element(radius.begin(), radius.end());
  auto consider = [&](int i, int j) {
    const double m = Distance(positions[i], positions[j]) - radius[i] - radius[j];
    if (m < (*margin)[i] || (m == (*margin)[i] && j < (*nearest)[i])) {
      (*margin)[i] = m;
      (*nearest)[i] = j;
    }
  };
  for (int k = 0; k < n; ++k) {
    const int i = order[k];
    for (int l = k + 1; l < n; ++l) {
      const int j = order[l];
      if (positions[j].x - positions[i].x - radius[i] - max_radius >
          (*margin)[i]) {
        break;
      }
      consider(i, j);
    }
    for (int l = k - 1; l >= 0; --l) {
      const int j = order[l];
      if (positions[i].x - positions[j].x - radius[i] - max_radius >
          (*margin)[i]) {
        break;
      }
      consider(i, j);
    }
  }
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
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.6g", value);
  return buffer;
}

std::string FormatPoint(Vec2 p) {
  return "[" + FormatNumber(p.x) + ", " + FormatNumber(p.y) + "]";
}

bool BuildModel(const Scenario& scenario, const RealizeOptions& options,
                Model* model, Error* error) {
  assert(model != nullptr && error != nullptr);
  Model& m = *model;
  m = Model();
  for (const Robot& robot : scenario.robots) {
    m.ids.push_back(robot.id);
    m.radius.push_back(robot.radius);
    m.max_radius = std::max(m.max_radius, robot.radius);
  }
  m.workspace = scenario.workspace;
  for (const Obstacle& obstacle : scenario.obstacles) {
    m.polygons.push_back({obstacle.polygon, obstacle.holes});
    m.obstacle_ids.push_back(obstacle.id);
  }

  // Extent and the known positions.
  std::vector<Vec2> known;  // Robot starts, target positions, centroid points.
  for (const Robot& robot : scenario.robots) {
    if (robot.start) known.push_back(*robot.start);
  }
  for (const Target& target : scenario.targets) {
    if (target.position) known.push_back(*target.position);
  }
  for (const Task& task : scenario.tasks) {
    if (task.at_point) known.push_back(*task.at_point);
  }
  std::vector<Vec2> everything = known;
  for (const Obstacle& obstacle : scenario.obstacles) {
    everything.insert(everything.end(), obstacle.polygon.begin(),
                      obstacle.polygon.end());
  }
  Vec2 lo{kInf, kInf}, hi{-kInf, -kInf};
  if (m.workspace) {
    lo = m.workspace->min;
    hi = m.workspace->max;
  } else {
    for (Vec2 p : everything) {
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
  }
  m.extent = everything.empty() && !m.workspace ? 0.0 : Distance(lo, hi);
  if (!(m.extent > 0.0) || !std::isfinite(m.extent)) m.extent = 1.0;
  m.feasibility_tolerance = options.feasibility_tolerance * m.extent;
  m.value_tolerance = options.value_tolerance * m.extent;
  m.solve_margin = options.solve_margin * m.extent;

  // Default start of a robot without one: the workspace centre, else the
  // centroid of the known positions, else the origin; the k-th such robot is
  // placed on a golden-angle spiral around that point so no two coincide.
  Vec2 centre;
  if (m.workspace) {
    centre = 0.5 * (m.workspace->min + m.workspace->max);
  } else if (!known.empty()) {
    for (Vec2 p : known) centre = centre + p;
    centre = (1.0 / known.size()) * centre;
  }
  const double spacing = m.max_radius > 0.0 ? 2.5 * m.max_radius : 1e-3 * m.extent;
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
    m.start.push_back(start);
    auto it = options.initial_positions.find(robot.id);
    m.initial.push_back(it != options.initial_positions.end() ? it->second
                                                               : start);
  }

  // Resolves an entity id.
  auto resolve = [&](const std::string& id, const Task& task,
                     Anchor* anchor) -> bool {
    anchor->id = id;
    const int robot = scenario.FindRobot(id);
    if (robot >= 0) {
      anchor->robot = robot;
      return true;
    }
    const int target = scenario.FindTarget(id);
    if (target < 0) {
      SetError(task.location,
               "task " + task.id + ": unknown entity '" + id + "'", error);
      return false;
    }
    if (!scenario.targets[target].position) {
      SetError(task.location,
               "task " + task.id + ": target " + id +
                   " has no position; realize needs one",
               error);
      return false;
    }
    anchor->robot = -1;
    anchor->point = *scenario.targets[target].position;
    return true;
  };

  double max_range = 0.0;
  for (int t = 0; t < static_cast<int>(scenario.tasks.size()); ++t) {
    const Task& task = scenario.tasks[t];
    TaskConstraint base;
    base.task = t;
    base.task_id = task.id;
    switch (task.type) {
      case TaskType::kMonitor: {
        if (task.robots.size() != 1 || task.target.empty()) {
          SetError(task.location,
                   "task " + task.id + ": a monitor needs one robot and a target",
                   error);
          return false;
        }
        if (!task.range) {
          SetError(task.location,
                   "task " + task.id +
                       ": monitor has no range; realize needs 'range'",
                   error);
          return false;
        }
        TaskConstraint c = base;
        c.robot = scenario.FindRobot(task.robots[0]);
        if (c.robot < 0) {
          SetError(task.location,
                   "task " + task.id + ": '" + task.robots[0] +
                       "' is not a robot",
                   error);
          return false;
        }
        if (!resolve(task.target, task, &c.other)) return false;
        if (c.other.robot == c.robot) {
          SetError(task.location,
                   "task " + task.id + ": a robot cannot monitor itself", error);
          return false;
        }
        c.range = *task.range;
        max_range = std::max(max_range, c.range);
        c.kind = Kind::kRange;
        m.constraints.push_back(c);
        if (task.line_of_sight) {
          c.kind = Kind::kSight;
          m.constraints.push_back(c);
        }
        break;
      }
      case TaskType::kRelay: {
        if (task.robots.size() != 1 || task.between.size() != 2) {
          SetError(task.location,
                   "task " + task.id +
                       ": a relay needs one robot and two ends ('between')",
                   error);
          return false;
        }
        if (!task.range) {
          SetError(task.location,
                   "task " + task.id + ": relay has no range; realize needs 'range'",
                   error);
          return false;
        }
        const int relay = scenario.FindRobot(task.robots[0]);
        if (relay < 0) {
          SetError(task.location,
                   "task " + task.id + ": '" + task.robots[0] +
                       "' is not a robot",
                   error);
          return false;
        }
        max_range = std::max(max_range, *task.range);
        for (const std::string& end : task.between) {
          TaskConstraint c = base;
          c.robot = relay;
          if (!resolve(end, task, &c.other)) return false;
          if (c.other.robot == relay) {
            SetError(task.location,
                     "task " + task.id + ": the relay cannot be one of its ends",
                     error);
            return false;
          }
          c.range = *task.range;
          c.kind = Kind::kRelayRange;
          m.constraints.push_back(c);
        }
        if (task.line_of_sight) {
          for (const std::string& end : task.between) {
            TaskConstraint c = base;
            c.robot = relay;
            resolve(end, task, &c.other);
            c.range = *task.range;
            c.kind = Kind::kRelaySight;
            m.constraints.push_back(c);
          }
        }
        break;
      }
      case TaskType::kCentroid: {
        if (task.robots.empty()) {
          SetError(task.location,
                   "task " + task.id + ": a centroid needs a coalition", error);
          return false;
        }
        TaskConstraint c = base;
        c.kind = Kind::kCentroid;
        std::map<int, double> terms;
        const double share = 1.0 / task.robots.size();
        for (const std::string& id : task.robots) {
          Anchor a;
          if (!resolve(id, task, &a)) return false;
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
          if (!resolve(task.at_entity, task, &a)) return false;
          if (a.is_robot()) {
            terms[a.robot] -= 1.0;
          } else {
            c.constant = c.constant - a.point;
          }
          at_name = task.at_entity;
        } else {
          SetError(task.location,
                   "task " + task.id + ": centroid has no 'at'; realize needs one",
                   error);
          return false;
        }
        for (const auto& [robot, coefficient] : terms) {
          if (coefficient != 0.0) c.terms.push_back({robot, coefficient});
        }
        c.tolerance = task.tolerance ? *task.tolerance
                                     : options.default_centroid_tolerance * m.extent;
        c.what = "centroid of " + JoinIds(task.robots) + " at " + at_name;
        m.constraints.push_back(c);
        break;
      }
      case TaskType::kRaw: {
        for (const Constraint& constraint : task.constraints) {
          if (!constraint.value) continue;  // Symbolic only.
          const Location& where = constraint.location.file.empty() &&
                                          constraint.location.line == 0
                                      ? task.location
                                      : constraint.location;
          const int type = scenario.domain.FindType(constraint.instance.type);
          if (type < 0 ||
              scenario.domain.types[type].arity() !=
                  static_cast<int>(constraint.instance.referents.size())) {
            SetError(where,
                     "task " + task.id + ": " + constraint.instance.ToString() +
                         " has no linear semantics in domain '" +
                         scenario.domain.name + "'",
                     error);
            return false;
          }
          TaskConstraint c = base;
          c.kind = Kind::kValue;
          std::map<int, double> terms;
          const InfoType& info = scenario.domain.types[type];
          for (size_t k = 0; k < constraint.instance.referents.size(); ++k) {
            Anchor a;
            if (!resolve(constraint.instance.referents[k], task, &a)) {
              error->location = where;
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
          c.tolerance = m.value_tolerance;
          c.what = constraint.instance.ToString() + " = " +
                   FormatPoint(*constraint.value);
          m.constraints.push_back(c);
        }
        break;
      }
    }
  }

  // A box around everything (for sight seeds).
  if (m.workspace) {
    m.bounds_min = m.workspace->min;
    m.bounds_max = m.workspace->max;
  } else {
    Vec2 blo = lo, bhi = hi;
    for (Vec2 p : m.initial) {
      blo = {std::min(blo.x, p.x), std::min(blo.y, p.y)};
      bhi = {std::max(bhi.x, p.x), std::max(bhi.y, p.y)};
    }
    const double pad = max_range + 2.0 * m.max_radius + 0.1 * m.extent;
    m.bounds_min = blo - Vec2{pad, pad};
    m.bounds_max = bhi + Vec2{pad, pad};
  }
  return true;
}

std::string ProveInfeasible(const Model& model,
                            const geometry::ObstacleMap& map) {
  const double tol = model.feasibility_tolerance;
  const int n = static_cast<int>(model.ids.size());
  auto what_of = [](const TaskConstraint& c) {
    return "task " + c.task_id;
  };

  // A robot wider than the workspace.
  if (model.workspace) {
    const Vec2 size = model.workspace->max - model.workspace->min;
    for (int i = 0; i < n; ++i) {
      if (2.0 * model.radius[i] > std::min(size.x, size.y) + 2.0 * tol) {
        return "robot " + model.ids[i] + " (radius " +
               FormatNumber(model.radius[i]) + ") does not fit in the " +
               FormatNumber(size.x) + " x " + FormatNumber(size.y) +
               " workspace";
      }
    }
  }

  for (const TaskConstraint& c : model.constraints) {
    // A centroid or value whose every member is fixed.
    if ((c.kind == Kind::kCentroid || c.kind == Kind::kValue) &&
        c.terms.empty()) {
      const double error = Norm(c.constant);
      const double allowed = c.tolerance + (c.kind == Kind::kCentroid ? tol : 0.0);
      if (error > allowed) {
        return what_of(c) + ": " + c.what + " involves no robot and is off by " +
               FormatNumber(error) + " (tolerance " + FormatNumber(c.tolerance) +
               ")";
      }
    }
    // A sight line to a fixed point inside an obstacle.
    if ((c.kind == Kind::kSight || c.kind == Kind::kRelaySight) &&
        !c.other.is_robot() && !map.empty()) {
      int obstacle = -1;
      const double sd = map.SignedDistance(c.other.point, nullptr, &obstacle);
      if (sd < -tol) {
        return what_of(c) + ": " + c.other.id + " lies inside obstacle " +
               (obstacle >= 0 ? model.obstacle_ids[obstacle] : std::string("?")) +
               ", so no sight line reaches it";
      }
    }
  }

  // Range disks around fixed points, per robot.
  struct Disk {
    Vec2 centre;
    double range;
    const TaskConstraint* constraint;
  };
  std::vector<std::vector<Disk>> disks(n);
  for (const TaskConstraint& c : model.constraints) {
    if ((c.kind == Kind::kRange || c.kind == Kind::kRelayRange) &&
        !c.other.is_robot()) {
      disks[c.robot].push_back({c.other.point, c.range, &c});
    }
  }
  for (int i = 0; i < n; ++i) {
    const std::vector<Disk>& d = disks[i];
    for (size_t a = 0; a < d.size(); ++a) {
      for (size_t b = a + 1; b < d.size(); ++b) {
        const double gap = Distance(d[a].centre, d[b].centre);
        if (gap > d[a].range + d[b].range + 2.0 * tol) {
          return "robot " + model.ids[i] + " must be within " +
                 FormatNumber(d[a].range) + " of " + d[a].constraint->other.id +
                 " (" + what_of(*d[a].constraint) + ") and within " +
                 FormatNumber(d[b].range) + " of " + d[b].constraint->other.id +
                 " (" + what_of(*d[b].constraint) + "), but these are " +
                 FormatNumber(gap) + " apart, more than " +
                 FormatNumber(d[a].range + d[b].range);
        }
      }
      if (model.workspace) {
        const Vec2 lo = model.workspace->min + Vec2{model.radius[i], model.radius[i]};
        const Vec2 hi = model.workspace->max - Vec2{model.radius[i], model.radius[i]};
        const Vec2 nearest{std::clamp(d[a].centre.x, lo.x, hi.x),
                           std::clamp(d[a].centre.y, lo.y, hi.y)};
        const double gap = Distance(nearest, d[a].centre);
        if (gap > d[a].range + tol) {
          return "robot " + model.ids[i] + " must be within " +
                 FormatNumber(d[a].range) + " of " + d[a].constraint->other.id +
                 " (" + what_of(*d[a].constraint) +
                 "), but every such place is outside the workspace (by " +
                 FormatNumber(gap - d[a].range) + ")";
        }
      }
      if (!map.empty()) {
        // SignedDistance is 1-Lipschitz: within range of the centre it is at
        // most sd(centre) + range.
        int obstacle = -1;
        const double sd = map.SignedDistance(d[a].centre, nullptr, &obstacle);
        if (sd + d[a].range < model.radius[i] - tol) {
          return "robot " + model.ids[i] + " must be within " +
                 FormatNumber(d[a].range) + " of " + d[a].constraint->other.id +
                 " (" + what_of(*d[a].constraint) +
                 "), but every such place is closer than its radius " +
                 FormatNumber(model.radius[i]) + " to obstacle " +
                 (obstacle >= 0 ? model.obstacle_ids[obstacle] : std::string("?"));
        }
      }
    }
  }

  // Value constraints: a linear system per connected group of robots.  If its
  // least-squares error E (Frobenius, over r rows) has E / sqrt(r) above the
  // value tolerance, some row misses its value by more than the tolerance for
  // every choice of positions.
  std::vector<const TaskConstraint*> values;
  for (const TaskConstraint& c : model.constraints) {
    if (c.kind == Kind::kValue && !c.terms.empty()) values.push_back(&c);
  }
  if (!values.empty()) {
    std::vector<int> parent(n);
    std::iota(parent.begin(), parent.end(), 0);
    std::function<int(int)> find = [&](int x) {
      return parent[x] == x ? x : parent[x] = find(parent[x]);
    };
    for (const TaskConstraint* c : values) {
      for (const auto& term : c->terms) {
        const int a = find(c->terms[0].first), b = find(term.first);
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
      }
    }
    std::map<int, std::vector<const TaskConstraint*>> groups;
    for (const TaskConstraint* c : values) {
      groups[find(c->terms[0].first)].push_back(c);
    }
    for (const auto& [root, rows] : groups) {
      std::map<int, int> column;
      for (const TaskConstraint* c : rows) {
        for (const auto& term : c->terms) column.emplace(term.first, 0);
      }
      int next = 0;
      for (auto& entry : column) entry.second = next++;
      const int r = static_cast<int>(rows.size());
      if (static_cast<double>(r) * next > 1e6) continue;  // Too big to be cheap.
      Eigen::MatrixXd a = Eigen::MatrixXd::Zero(r, next);
      Eigen::MatrixXd b(r, 2);
      for (int k = 0; k < r; ++k) {
        for (const auto& term : rows[k]->terms) {
          a(k, column[term.first]) = term.second;
        }
        b(k, 0) = -rows[k]->constant.x;
        b(k, 1) = -rows[k]->constant.y;
      }
      const Eigen::MatrixXd x = a.colPivHouseholderQr().solve(b);
      const Eigen::MatrixXd residual = a * x - b;
      const double rms = residual.norm() / std::sqrt(static_cast<double>(r));
      if (rms > model.value_tolerance) {
        std::vector<std::string> names;
        for (int k = 0; k < r; ++k) {
          if (residual.row(k).norm() > model.value_tolerance) {
            names.push_back(rows[k]->task_id + " (" + rows[k]->what + ")");
          }
        }
        return "the values " + JoinIds(names) +
               " cannot all hold: the best positions miss them by " +
               FormatNumber(rms) + " (root mean square)";
      }
    }
  }
  return "";
}

std::vector<CheckedConstraint> Recheck(const Model& model,
                                       const geometry::ObstacleMap& map,
                                       const std::vector<Vec2>& positions) {
  const double tol = model.feasibility_tolerance;
  std::vector<CheckedConstraint> out;
  out.reserve(model.constraints.size() + 3 * model.ids.size());
  for (const TaskConstraint& c : model.constraints) {
    CheckedConstraint checked;
    ConstraintReport& r = checked.report;
    r.task = c.task_id;
    r.kind = KindName(c.kind);
    switch (c.kind) {
      case Kind::kRange:
      case Kind::kRelayRange: {
        const double d = Distance(positions[c.robot], PositionOf(c.other, positions));
        r.margin = c.range - d;
        r.satisfied = r.margin >= -tol;
        r.detail = model.ids[c.robot] + " to " + c.other.id + ": distance " +
                   FormatNumber(d) + (r.satisfied ? " within" : " beyond") +
                   " range " + FormatNumber(c.range);
        checked.robots.push_back(c.robot);
        if (c.other.is_robot()) checked.robots.push_back(c.other.robot);
        break;
      }
      case Kind::kSight:
      case Kind::kRelaySight: {
        const Vec2 a = positions[c.robot];
        const Vec2 b = PositionOf(c.other, positions);
        int obstacle = -1;
        const bool blocked = !map.empty() && map.SegmentBlocked(a, b, &obstacle);
        if (blocked) {
          r.satisfied = false;
          r.margin = -std::max(0.0, map.SightViolation(a, b, nullptr, nullptr));
          r.detail = "sight line " + model.ids[c.robot] + " - " + c.other.id +
                     " blocked by obstacle " +
                     (obstacle >= 0 ? model.obstacle_ids[obstacle] : std::string("?"));
        } else {
          r.satisfied = true;
          const double clearance = SegmentClearance(model, a, b);
          r.margin = std::isfinite(clearance) ? clearance : model.extent;
          r.detail = model.ids[c.robot] + " sees " + c.other.id +
                     (std::isfinite(clearance)
                          ? " (clearance " + FormatNumber(clearance) + ")"
                          : " (no obstacles)");
        }
        checked.robots.push_back(c.robot);
        if (c.other.is_robot()) checked.robots.push_back(c.other.robot);
        break;
      }
      case Kind::kCentroid:
      case Kind::kValue: {
        const double e = Norm(LinearValue(c, positions));
        if (c.kind == Kind::kCentroid) {
          r.margin = c.tolerance - e;
          r.satisfied = r.margin >= -tol;
          r.detail = c.what + ": off by " + FormatNumber(e) + ", tolerance " +
                     FormatNumber(c.tolerance);
        } else {
          r.margin = -e;
          r.satisfied = e <= c.tolerance;
          r.detail = c.what + ": error " + FormatNumber(e);
        }
        for (const auto& term : c.terms) checked.robots.push_back(term.first);
        break;
      }
    }
    checked.violation = r.satisfied ? 0.0 : std::max(0.0, -r.margin);
    if (!r.satisfied && checked.violation == 0.0) checked.violation = tol;
    out.push_back(std::move(checked));
  }

  const int n = static_cast<int>(model.ids.size());
  if (!map.empty()) {
    for (int i = 0; i < n; ++i) {
      CheckedConstraint checked;
      ConstraintReport& r = checked.report;
      r.kind = "clearance";
      int obstacle = -1;
      const double sd = map.SignedDistance(positions[i], nullptr, &obstacle);
      r.margin = sd - model.radius[i];
      r.satisfied = r.margin >= -tol;
      r.detail = model.ids[i] + ": " + FormatNumber(sd) + " from obstacle " +
                 (obstacle >= 0 ? model.obstacle_ids[obstacle] : std::string("?")) +
                 ", radius " + FormatNumber(model.radius[i]);
      checked.robots.push_back(i);
      checked.violation = r.satisfied ? 0.0 : -r.margin;
      out.push_back(std::move(checked));
    }
  }
  if (n >= 2) {
    std::vector<int> nearest;
    std::vector<double> margin;
    NearestNeighbours(positions, model.radius, &nearest, &margin);
    for (int i = 0; i < n; ++i) {
      CheckedConstraint checked;
      ConstraintReport& r = checked.report;
      r.kind = "separation";
      r.margin = margin[i];
      r.satisfied = r.margin >= -tol;
      const int j = nearest[i];
      r.detail = model.ids[i] + ": nearest robot " + model.ids[j] +
                 ", gap " + FormatNumber(margin[i]);
      checked.robots = {i, j};
      checked.violation = r.satisfied ? 0.0 : -r.margin;
      out.push_back(std::move(checked));
    }
  }
  if (model.workspace) {
    const Workspace& w = *model.workspace;
    for (int i = 0; i < n; ++i) {
      CheckedConstraint checked;
      ConstraintReport& r = checked.report;
      r.kind = "workspace";
      const Vec2 p = positions[i];
      const double side = std::min(std::min(p.x - w.min.x, w.max.x - p.x),
                                   std::min(p.y - w.min.y, w.max.y - p.y));
      r.margin = side - model.radius[i];
      r.satisfied = r.margin >= -tol;
      r.detail = model.ids[i] + ": " + FormatNumber(side) +
                 " from the workspace boundary, radius " +
                 FormatNumber(model.radius[i]);
      checked.robots.push_back(i);
      checked.violation = r.satisfied ? 0.0 : -r.margin;
      out.push_back(std::move(checked));
    }
  }
  return out;
}

std::vector<std::pair<int, int>> NearPairs(const std::vector<Vec2>& positions,
                                           const std::vector<double>& radius,
                                           double cutoff) {
  const int n = static_cast<int>(positions.size());
  std::vector<std::pair<int, int>> pairs;
  if (n < 2) return pairs;
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    if (positions[a].x != positions[b].x) return positions[a].x < positions[b].x;
    return a < b;
  });
  const double max_radius = *std::max_element(radius.begin(), radius.end());
  for (int k = 0; k < n; ++k) {
    const int i = order[k];
    for (int l = k + 1; l < n; ++l) {
      const int j = order[l];
      if (positions[j].x - positions[i].x >= radius[i] + max_radius + cutoff) break;
      const double need = radius[i] + radius[j];
      if (need <= 0.0) continue;  // Point robots never collide.
      if (Distance(positions[i], positions[j]) < need + cutoff) {
        pairs.push_back({std::min(i, j), std::max(i, j)});
      }
    }
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace realize_internal
}  // namespace mtmr
