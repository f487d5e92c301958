// The finder of the sight_separation certificate (realize/regions.h,
// docs/realize.md, "Geometric certificates"): robots joined by sight lines
// must share a side of every barrier inside the obstacles, and two of them
// are kept on different sides.  Its certificates are proofs only once
// realize/region_verifier.cc accepts them.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "realize/regions.h"

namespace mtmr {
namespace realize_internal {
namespace {

bool IsRange(const TaskConstraint& c) {
  return c.kind == Kind::kRange || c.kind == Kind::kRelayRange;
}
bool IsSight(const TaskConstraint& c) {
  return c.kind == Kind::kSight || c.kind == Kind::kRelaySight;
}

std::string Join(const std::vector<std::string>& items) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
  return out;
}

// What puts a robot on the side of a fixed point: a sight line to it, or a
// range to it (a claim the verifier must show from the robot's constraints).
struct Forcer {
  int robot = -1;
  int constraint = -1;
  bool sight = false;
  Vec2 point;
};

// At most this many barriers are looked for in one call: each is a graph of
// the obstacles' convex pieces (a few ms with CGAL's exact intersections).
constexpr int kMaxBarriers = 6;

RegionCertificate AllOwn(const Model& model, int robot) {
  RegionCertificate c;
  c.robot = robot;
  c.workspace = model.workspace.has_value();
  c.clearance = !model.polygons.empty() && model.radius[robot] - model.feasibility_tolerance > 0.0;
  for (size_t k = 0; k < model.constraints.size(); ++k) {
    const TaskConstraint& t = model.constraints[k];
    if (t.robot == robot && !t.other.is_robot() && (IsRange(t) || IsSight(t))) {
      c.constraints.push_back(static_cast<int>(k));
    }
  }
  return c;
}

SeparationCertificate::Forcing ForcingOf(const Model& model, const Forcer& a, int side,
                                         bool all_own) {
  SeparationCertificate::Forcing f;
  f.robot = a.robot;
  f.side = side;
  if (a.sight) {
    f.sight = a.constraint;
  } else if (all_own) {
    f.region = AllOwn(model, a.robot);
  } else {
    f.region.robot = a.robot;
    f.region.workspace = model.workspace.has_value();
    f.region.constraints = {a.constraint};
  }
  return f;
}

double PolylineDistance(Vec2 p, const std::vector<Vec2>& points, bool closed) {
  double best = std::numeric_limits<double>::infinity();
  const size_t n = points.size(), segments = closed ? n : n - 1;
  for (size_t k = 0; k < segments; ++k) {
    const Vec2 a = points[k], b = points[(k + 1) % n], ab = b - a;
    const double len2 = Dot(ab, ab);
    const double t = len2 > 0.0 ? std::clamp(Dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, Norm(p - (a + t * ab)));
  }
  return best;
}

}  // namespace

std::vector<SeparationCertificate> FindSightSeparation(const Model& model,
                                                       const geometry::ObstacleMap& map) {
  std::vector<SeparationCertificate> out;
  if (map.empty()) return out;
  const int n = static_cast<int>(model.ids.size());
  // Sight lines between robots: (constraint, other robot) at each end.
  std::vector<std::vector<std::pair<int, int>>> links(n);
  for (size_t k = 0; k < model.constraints.size(); ++k) {
    const TaskConstraint& c = model.constraints[k];
    if (c.robot < 0 || !IsSight(c) || !c.other.is_robot() || c.other.robot == c.robot) continue;
    links[c.robot].push_back({static_cast<int>(k), c.other.robot});
    links[c.other.robot].push_back({static_cast<int>(k), c.robot});
  }
  std::vector<int> component(n, -1);
  int components = 0;
  for (int i = 0; i < n; ++i) {
    if (component[i] >= 0 || links[i].empty()) continue;
    std::vector<int> stack = {i};
    component[i] = components;
    while (!stack.empty()) {
      const int u = stack.back();
      stack.pop_back();
      for (const auto& [k, v] : links[u]) {
        if (component[v] < 0) {
          component[v] = components;
          stack.push_back(v);
        }
      }
    }
    ++components;
  }
  if (components == 0) return out;
  const double tol = model.feasibility_tolerance;
  Vec2 lo, hi;
  if (model.workspace) {
    lo = model.workspace->min - Vec2{tol, tol};
    hi = model.workspace->max + Vec2{tol, tol};
  }
  auto in_box = [&](Vec2 p) {
    return !model.workspace || (p.x >= lo.x && p.y >= lo.y && p.x <= hi.x && p.y <= hi.y);
  };
  std::vector<std::vector<Forcer>> anchors(components);
  for (size_t k = 0; k < model.constraints.size(); ++k) {
    const TaskConstraint& c = model.constraints[k];
    if (c.robot < 0 || c.other.is_robot() || component[c.robot] < 0 || !(IsSight(c) || IsRange(c)))
      continue;
    if (!in_box(c.other.point)) continue;
    anchors[component[c.robot]].push_back({c.robot, static_cast<int>(k), IsSight(c), c.other.point});
  }
  // Sight forcings first: they need no quadtree.
  for (std::vector<Forcer>& group : anchors) {
    std::stable_sort(group.begin(), group.end(),
                     [](const Forcer& a, const Forcer& b) { return a.sight && !b.sight; });
  }
  // The sight lines from robot `from` to robot `to` (breadth first).
  auto chain = [&](int from, int to) {
    std::vector<int> via(n, -2), parent(n, -1);
    via[from] = -1;
    std::vector<int> queue = {from};
    for (size_t head = 0; head < queue.size() && via[to] == -2; ++head) {
      const int u = queue[head];
      for (const auto& [k, v] : links[u]) {
        if (via[v] != -2) continue;
        via[v] = k;
        parent[v] = u;
        queue.push_back(v);
      }
    }
    std::vector<int> path;
    for (int v = to; v != from; v = parent[v]) path.push_back(via[v]);
    std::reverse(path.begin(), path.end());
    return path;
  };
  int barriers = 0;
  for (const std::vector<Forcer>& group : anchors) {
    for (size_t a = 0; a < group.size(); ++a) {
      for (size_t b = a + 1; b < group.size(); ++b) {
        const Forcer& x = group[a];
        const Forcer& y = group[b];
        if (x.point == y.point || !map.SegmentBlocked(x.point, y.point, nullptr)) continue;
        if (barriers >= kMaxBarriers) return out;
        ++barriers;
        const std::optional<geometry::Barrier> barrier =
            model.workspace ? map.SeparatingBarrier(x.point, y.point, &lo, &hi)
                            : map.SeparatingBarrier(x.point, y.point, nullptr, nullptr);
        if (!barrier) continue;
        SeparationCertificate c;
        c.points = barrier->points;
        c.obstacles = barrier->obstacles;
        c.closed = barrier->closed;
        c.reference = x.point;
        c.chain = chain(x.robot, y.robot);
        // A range claim holds at once when its disk stays off the barrier;
        // else it may still hold through the robot's other constraints.
        auto clear_of_barrier = [&](const Forcer& anchor) {
          return anchor.sight ||
                 PolylineDistance(anchor.point, c.points, c.closed) >
                     model.constraints[anchor.constraint].range + tol;
        };
        if (clear_of_barrier(x) && clear_of_barrier(y)) {
          c.first = ForcingOf(model, x, 0, false);
          c.second = ForcingOf(model, y, 1, false);
          out.push_back(c);
        }
        if (!x.sight || !y.sight) {
          c.first = ForcingOf(model, x, 0, true);
          c.second = ForcingOf(model, y, 1, true);
          out.push_back(c);
        }
      }
    }
  }
  return out;
}

Proof ProveSightSeparation(const Model& model, const geometry::ObstacleMap& map) {
  for (const SeparationCertificate& c : FindSightSeparation(model, map)) {
    std::string why;
    if (!VerifySightSeparation(model, c, &why)) continue;
    Proof proof;
    proof.certificate = "sight_separation";
    proof.constraints = CertificateConstraintNames(model, c);
    std::vector<std::string> obstacles;
    for (int o : c.obstacles) {
      if (std::find(obstacles.begin(), obstacles.end(), model.obstacle_ids[o]) ==
          obstacles.end()) {
        obstacles.push_back(model.obstacle_ids[o]);
      }
    }
    const std::string a = model.ids[c.first.robot], b = model.ids[c.second.robot];
    // The robots along the chain, and its tasks once each.
    std::string path = a;
    std::vector<std::string> tasks;
    int at = c.first.robot;
    for (int k : c.chain) {
      const TaskConstraint& t = model.constraints[k];
      at = t.robot == at ? t.other.robot : t.robot;
      path += " - " + model.ids[at];
      const std::string name = t.task_id + "/" + KindName(t.kind);
      if (std::find(tasks.begin(), tasks.end(), name) == tasks.end()) tasks.push_back(name);
    }
    auto forcing = [&](const SeparationCertificate::Forcing& f, const char* which) {
      if (f.sight >= 0) {
        const TaskConstraint& t = model.constraints[f.sight];
        return t.task_id + "/" + KindName(t.kind) + " keeps " + model.ids[f.robot] +
               " on the side of " + t.other.id + " (" + which + ")";
      }
      return Join(CertificateConstraintNames(model, f.region)) + " keep " + model.ids[f.robot] +
             " on " + which;
    };
    proof.reason =
        (c.chain.empty() ? "robot " + a
                         : a + " and " + b + " are joined by the sight lines " + path + " (" +
                               Join(tasks) + "), so they are on one side") +
        " of the " + (c.closed ? "closed " : "workspace-spanning ") +
        "barrier through obstacle" + (obstacles.size() == 1 ? " " : "s ") + Join(obstacles) +
        " that no sight line crosses, but " + forcing(c.first, "one side") + " and " +
        forcing(c.second, "the other") + " (" + why + ")";
    return proof;
  }
  return {};
}

}  // namespace realize_internal
}  // namespace mtmr
