#include "realize/recheck.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <initializer_list>
#include <numeric>
#include <string>
#include <string_view>

namespace mtmr {
namespace realize_internal {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double Distance(Vec2 a, Vec2 b) { return Norm(a - b); }

// `parts` joined in one allocation (the sentences are built for every
// constraint of every answer; chained operator+ made a temporary per part).
std::string Cat(std::initializer_list<std::string_view> parts) {
  size_t size = 0;
  for (std::string_view part : parts) size += part.size();
  std::string out;
  out.reserve(size);
  for (std::string_view part : parts) out.append(part);
  return out;
}

Vec2 PositionOf(const Anchor& anchor, const std::vector<Vec2>& positions) {
  return anchor.is_robot() ? positions[anchor.robot] : anchor.point;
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

std::vector<CheckedConstraint> Recheck(const Model& model,
                                       const geometry::ObstacleMap& map,
                                       const std::vector<Vec2>& positions,
                                       bool details) {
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
        if (details) {
          r.detail = Cat({model.ids[c.robot], " to ", c.other.id, ": distance ", FormatNumber(d),
                          r.satisfied ? " within" : " beyond", " range ",
                          FormatNumber(c.range)});
        }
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
          if (details) {
            r.detail = Cat({"sight line ", model.ids[c.robot], " - ", c.other.id,
                            " blocked by obstacle ",
                            obstacle >= 0 ? std::string_view(model.obstacle_ids[obstacle])
                                          : std::string_view("?")});
          }
        } else if (!details) {
          r.satisfied = true;  // Its margin (0 here) only informs: see recheck.h.
        } else {
          r.satisfied = true;
          const double clearance = SegmentClearance(model, a, b);
          r.margin = std::isfinite(clearance) ? clearance : model.extent;
          if (details) {
            r.detail = std::isfinite(clearance)
                           ? Cat({model.ids[c.robot], " sees ", c.other.id, " (clearance ",
                                  FormatNumber(clearance), ")"})
                           : Cat({model.ids[c.robot], " sees ", c.other.id, " (no obstacles)"});
          }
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
          if (details) {
            r.detail = Cat({c.what, ": off by ", FormatNumber(e), ", tolerance ",
                            FormatNumber(c.tolerance)});
          }
        } else {
          r.margin = -e;
          r.satisfied = e <= c.tolerance;
          if (details) {
            r.detail = Cat({c.what, ": error ", FormatNumber(e)});
          }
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
      if (details) {
        r.detail = Cat({model.ids[i], ": ", FormatNumber(sd), " from obstacle ",
                        obstacle >= 0 ? std::string_view(model.obstacle_ids[obstacle])
                                      : std::string_view("?"),
                        ", radius ", FormatNumber(model.radius[i])});
      }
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
      if (details) {
        r.detail = Cat({model.ids[i], ": nearest robot ", model.ids[j], ", gap ",
                        FormatNumber(margin[i])});
      }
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
      if (details) {
        r.detail = Cat({model.ids[i], ": ", FormatNumber(side),
                        " from the workspace boundary, radius ",
                        FormatNumber(model.radius[i])});
      }
      checked.robots.push_back(i);
      checked.violation = r.satisfied ? 0.0 : -r.margin;
      out.push_back(std::move(checked));
    }
  }
  return out;
}

}  // namespace realize_internal
}  // namespace mtmr
