#include "realize/regions.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

namespace mtmr {
namespace realize_internal {
namespace {

std::string Join(const std::vector<std::string>& items) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
  return out;
}

bool IsRange(const TaskConstraint& c) {
  return c.kind == Kind::kRange || c.kind == Kind::kRelayRange;
}
bool IsSight(const TaskConstraint& c) {
  return c.kind == Kind::kSight || c.kind == Kind::kRelaySight;
}

// One robot's own constraints, as the finder sees them.
struct Items {
  bool workspace = false;
  bool clearance = false;
  std::vector<int> constraints;
};

Items RobotItems(const Model& model, const geometry::ObstacleMap& map, int robot) {
  Items items;
  items.workspace = model.workspace.has_value();
  items.clearance = !map.empty() && model.radius[robot] - model.feasibility_tolerance > 0.0;
  for (size_t k = 0; k < model.constraints.size(); ++k) {
    const TaskConstraint& c = model.constraints[k];
    if (c.robot == robot && !c.other.is_robot() && (IsRange(c) || IsSight(c))) {
      items.constraints.push_back(static_cast<int>(k));
    }
  }
  return items;
}

// Whether p passes the re-check of every item (the re-check's tests and
// tolerances, realize/recheck.cc).
bool Meets(const Model& model, const geometry::ObstacleMap& map, int robot, const Items& items,
           Vec2 p) {
  const double tol = model.feasibility_tolerance, r = model.radius[robot];
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
  for (int k : items.constraints) {
    const TaskConstraint& c = model.constraints[k];
    if (IsRange(c) && c.range - Norm(p - c.other.point) < -tol) return false;
  }
  if (items.workspace) {
    const Workspace& w = *model.workspace;
    const double side = std::min(std::min(p.x - w.min.x, w.max.x - p.x),
                                 std::min(p.y - w.min.y, w.max.y - p.y));
    if (side - r < -tol) return false;
  }
  if (items.clearance && map.SignedDistance(p, nullptr, nullptr) - r < -tol) return false;
  for (int k : items.constraints) {
    const TaskConstraint& c = model.constraints[k];
    if (IsSight(c) && map.SegmentBlocked(p, c.other.point, nullptr)) return false;
  }
  return true;
}

// Alternating projections onto the range disks and the workspace box:
// a point of their intersection when it is not empty (convex sets).
Vec2 Project(const Model& model, int robot, const Items& items, Vec2 p) {
  const double r = model.radius[robot];
  for (int round = 0; round < 30; ++round) {
    for (int k : items.constraints) {
      const TaskConstraint& c = model.constraints[k];
      if (!IsRange(c)) continue;
      const Vec2 d = p - c.other.point;
      const double n = Norm(d);
      if (n > c.range) p = c.other.point + (c.range / n) * d;
    }
    if (items.workspace) {
      const Workspace& w = *model.workspace;
      if (w.min.x + r <= w.max.x - r) p.x = std::clamp(p.x, w.min.x + r, w.max.x - r);
      if (w.min.y + r <= w.max.y - r) p.y = std::clamp(p.y, w.min.y + r, w.max.y - r);
    }
  }
  return p;
}

// A point that meets every item proves the region is not empty, at the cost
// of a few distance and sight queries, far less than the region: tried
// first are the robot's initial guess and start, the fixed points of its
// constraints, each of these projected into its range disks, and a polar
// grid in each range disk (4 rings of 16 directions), projected too.
bool HasWitness(const Model& model, const geometry::ObstacleMap& map, int robot,
                const Items& items) {
  std::vector<Vec2> starts = {model.initial[robot], model.start[robot]};
  for (int k : items.constraints) starts.push_back(model.constraints[k].other.point);
  for (const Vec2& s : starts) {
    if (Meets(model, map, robot, items, s)) return true;
  }
  for (const Vec2& s : starts) {
    if (Meets(model, map, robot, items, Project(model, robot, items, s))) return true;
  }
  int disks = 0;
  for (int k : items.constraints) disks += IsRange(model.constraints[k]);
  constexpr int kDirections = 16;
  for (int k : items.constraints) {
    const TaskConstraint& c = model.constraints[k];
    if (!IsRange(c)) continue;
    for (double f : {0.3, 0.6, 0.85, 0.97}) {
      for (int j = 0; j < kDirections; ++j) {
        const double a = 2.0 * 3.14159265358979323846 * (j + 0.5 * (f > 0.5)) / kDirections;
        Vec2 p = c.other.point + (f * c.range) * Vec2{std::cos(a), std::sin(a)};
        if (disks > 1 || items.workspace) p = Project(model, robot, items, p);
        if (Meets(model, map, robot, items, p)) return true;
      }
    }
  }
  return false;
}

// The region of the items (over-approximated, geometry/regions.cc).
geometry::Region RegionOf(const Model& model, const geometry::ObstacleMap& map, int robot,
                          const Items& items, std::vector<int>* disk_of,
                          std::vector<int>* sight_of, geometry::RegionNeeds* needs) {
  const double tol = model.feasibility_tolerance, r = model.radius[robot];
  geometry::RegionQuery query;
  if (items.workspace) {
    query.has_box = true;
    const Vec2 shrink{r - tol, r - tol};
    query.box_min = model.workspace->min + shrink;
    query.box_max = model.workspace->max - shrink;
  }
  if (items.clearance) query.clearance = r - tol;
  for (int k : items.constraints) {
    const TaskConstraint& c = model.constraints[k];
    if (IsRange(c)) {
      query.disks.push_back({c.other.point, c.range + tol});
      disk_of->push_back(k);
    } else {
      query.sees.push_back(c.other.point);
      sight_of->push_back(k);
    }
  }
  return map.FeasibleRegion(query, needs);
}

RegionCertificate ToCertificate(int robot, const Items& items) {
  RegionCertificate c;
  c.robot = robot;
  c.workspace = items.workspace;
  c.clearance = items.clearance;
  c.constraints = items.constraints;
  return c;
}

}  // namespace

std::optional<RegionCertificate> FindEmptyRegion(const Model& model,
                                                 const geometry::ObstacleMap& map, int robot,
                                                 bool witnesses) {
  Items items = RobotItems(model, map, robot);
  if (items.constraints.empty()) return std::nullopt;
  if (witnesses && HasWitness(model, map, robot, items)) return std::nullopt;
  std::vector<int> disk_of, sight_of;
  geometry::RegionNeeds needs;
  const geometry::Region region =
      RegionOf(model, map, robot, items, &disk_of, &sight_of, &needs);
  if (!region.empty()) return std::nullopt;
  // The fewest items: those the region needs (sight points the finder could
  // not use play no part).
  items.workspace = needs.box;
  items.clearance = needs.clearance;
  items.constraints.clear();
  for (int d : needs.disks) items.constraints.push_back(disk_of[d]);
  for (int s : needs.sees) items.constraints.push_back(sight_of[s]);
  std::sort(items.constraints.begin(), items.constraints.end());
  return ToCertificate(robot, items);
}

Proof ProveEmptyRegions(const Model& model, const geometry::ObstacleMap& map) {
  for (int i = 0; i < static_cast<int>(model.ids.size()); ++i) {
    const std::optional<RegionCertificate> found = FindEmptyRegion(model, map, i);
    if (!found) continue;
    std::vector<RegionCertificate> tries = {*found};
    // The finder's fewest constraints may be harder to verify than all of
    // them (a region kept empty only by a thin sliver): then all of them.
    tries.push_back(ToCertificate(i, RobotItems(model, map, i)));
    for (const RegionCertificate& certificate : tries) {
      std::string why;
      if (!VerifyEmptyRegion(model, certificate, &why)) continue;
      Proof proof;
      proof.certificate = "empty_region";
      proof.constraints = CertificateConstraintNames(model, certificate);
      proof.reason = "robot " + model.ids[i] + " has no position that meets " +
                     Join(proof.constraints) +
                     " together: its feasible region is empty (CGAL), and " + why;
      return proof;
    }
  }
  return {};
}

namespace {

// Per fixed point (first appearance order): each robot's tightest range to
// it (robot, constraint), in order of that range.
std::vector<std::pair<Vec2, std::vector<std::pair<int, int>>>> RangeGroups(const Model& model) {
  std::vector<Vec2> points;
  std::map<std::pair<double, double>, std::map<int, int>> tightest;  // point -> robot -> k
  for (size_t k = 0; k < model.constraints.size(); ++k) {
    const TaskConstraint& c = model.constraints[k];
    if (!IsRange(c) || c.other.is_robot()) continue;
    const std::pair<double, double> key{c.other.point.x, c.other.point.y};
    if (!tightest.count(key)) points.push_back(c.other.point);
    auto& of = tightest[key];
    auto it = of.find(c.robot);
    if (it == of.end() || c.range < model.constraints[it->second].range) {
      of[c.robot] = static_cast<int>(k);
    }
  }
  std::vector<std::pair<Vec2, std::vector<std::pair<int, int>>>> groups;
  for (const Vec2& point : points) {
    const auto& of = tightest[{point.x, point.y}];
    std::vector<std::pair<int, int>> members(of.begin(), of.end());  // robot, k
    std::stable_sort(members.begin(), members.end(), [&](const auto& a, const auto& b) {
      return model.constraints[a.second].range < model.constraints[b.second].range;
    });
    groups.push_back({point, std::move(members)});
  }
  return groups;
}

// Area and perimeter of a convex ring.
std::pair<double, double> AreaPerimeter(const geometry::Ring& ring) {
  double area = 0.0, perimeter = 0.0;
  for (size_t i = 0; i < ring.size(); ++i) {
    const Vec2 a = ring[i], b = ring[(i + 1) % ring.size()];
    area += 0.5 * (a.x * b.y - a.y * b.x);
    perimeter += Norm(b - a);
  }
  return {area, perimeter};
}

// The Steiner room of n disks of radius d / 2 centred in a convex set of
// this area and perimeter, against their total area.
bool TooMany(int n, double d, double area, double perimeter) {
  constexpr double kPi = 3.14159265358979323846;
  return n * kPi * d * d / 4.0 > area + perimeter * d / 2.0 + kPi * d * d / 4.0;
}

}  // namespace

std::optional<PackingCertificate> FindPacking(const Model& model) {
  const double tol = model.feasibility_tolerance;
  for (const auto& [point, members] : RangeGroups(model)) {
    if (members.size() < 2) continue;
    double d = std::numeric_limits<double>::infinity();
    for (size_t n = 2; n <= members.size(); ++n) {
      const int added = members[n - 1].first;
      for (size_t j = 0; j + 1 < n; ++j) {
        d = std::min(d, model.radius[added] + model.radius[members[j].first] - tol);
      }
      const double big_r = model.constraints[members[n - 1].second].range + tol;
      if (!(d > 0.0)) break;
      // How many points pairwise d apart fit in a disk of radius big_r.
      const double half = 0.5 * d;
      double fit = std::floor((big_r + half) * (big_r + half) / (half * half));
      const double spread[] = {2.0, std::sqrt(3.0), std::sqrt(2.0), 2.0 * std::sin(3.14159265358979323846 / 5.0),
                               1.0, 1.0};
      for (int m = 2; m <= 7; ++m) {
        if (d > spread[m - 2] * big_r * (1.0 + 1e-6)) {
          fit = std::min(fit, static_cast<double>(m - 1));
          break;
        }
      }
      if (static_cast<double>(n) > fit) {
        PackingCertificate certificate;
        certificate.centre = point;
        for (size_t j = 0; j < n; ++j) {
          certificate.robots.push_back(members[j].first);
          certificate.constraints.push_back(members[j].second);
        }
        return certificate;
      }
    }
  }
  return std::nullopt;
}

std::optional<RegionPackingCertificate> FindRegionPacking(const Model& model,
                                                          const geometry::ObstacleMap& map,
                                                          bool screen) {
  const double tol = model.feasibility_tolerance;
  for (const auto& [point, members] : RangeGroups(model)) {
    const int n = static_cast<int>(members.size());
    if (n < 2) continue;
    double d = std::numeric_limits<double>::infinity(), small = d;
    for (int a = 0; a < n; ++a) {
      small = std::min(small, model.radius[members[a].first]);
      for (int b = a + 1; b < n; ++b) {
        d = std::min(d, model.radius[members[a].first] + model.radius[members[b].first] - tol);
      }
    }
    if (!(d > 0.0)) continue;
    const double big_r = model.constraints[members.back().second].range + tol;
    // The gate: the free samples of a 16 x 16 grid over the disk, each
    // standing for its grid cell; when their hull leaves room for twice
    // the robots, skip (an estimate only: the verifier decides).
    constexpr int kGrid = 16;
    const double h = 2.0 * big_r / kGrid;
    std::vector<Vec2> free;
    for (int i = 0; i < kGrid; ++i) {
      for (int j = 0; j < kGrid; ++j) {
        const Vec2 p = point + Vec2{-big_r + (i + 0.5) * h, -big_r + (j + 0.5) * h};
        if (Norm(p - point) > big_r) continue;
        if (model.workspace) {
          const Workspace& w = *model.workspace;
          const double side = std::min(std::min(p.x - w.min.x, w.max.x - p.x),
                                       std::min(p.y - w.min.y, w.max.y - p.y));
          if (side < small - tol) continue;
        }
        if (!map.empty() && map.SignedDistance(p, nullptr, nullptr) < small - tol) continue;
        for (const Vec2 corner : {Vec2{-h, -h}, Vec2{h, -h}, Vec2{h, h}, Vec2{-h, h}}) {
          free.push_back(p + 0.5 * corner);
        }
      }
    }
    const geometry::Ring estimate = geometry::ConvexHull(free);
    if (screen && estimate.size() >= 3) {
      const auto [area, perimeter] = AreaPerimeter(estimate);
      if (!TooMany(2 * n, d, area, perimeter)) continue;
    }
    // The regions (over-approximations, geometry/regions.cc), hulled.
    RegionPackingCertificate certificate;
    std::vector<Vec2> vertices;
    const double grow = 0.02 * d;
    bool bounded = true;
    for (const auto& [robot, k] : members) {
      Items items;
      items.workspace = model.workspace.has_value();
      items.clearance = !map.empty() && model.radius[robot] - tol > 0.0;
      items.constraints = {k};
      std::vector<int> disk_of, sight_of;
      const geometry::Region region =
          RegionOf(model, map, robot, items, &disk_of, &sight_of, nullptr);
      if (!region.bounded) {
        bounded = false;
        break;
      }
      for (const geometry::PolygonWithHoles& piece : region.pieces) {
        for (const Vec2& v : piece.outer) {
          for (int a = 0; a < 8; ++a) {
            const double angle = 2.0 * 3.14159265358979323846 * a / 8.0;
            vertices.push_back(v + grow * Vec2{std::cos(angle), std::sin(angle)});
          }
        }
      }
      certificate.robots.push_back(ToCertificate(robot, items));
    }
    if (!bounded) continue;
    certificate.region = geometry::ConvexHull(vertices);
    if (certificate.region.size() < 3) continue;
    const auto [area, perimeter] = AreaPerimeter(certificate.region);
    if (!screen || TooMany(n, d, area, perimeter)) return certificate;
  }
  return std::nullopt;
}

Proof ProveRegionPacking(const Model& model, const geometry::ObstacleMap& map) {
  const std::optional<RegionPackingCertificate> found = FindRegionPacking(model, map);
  std::string why;
  if (!found || !VerifyRegionPacking(model, *found, &why)) return {};
  Proof proof;
  proof.certificate = "region_packing";
  proof.constraints = CertificateConstraintNames(model, *found);
  std::vector<std::string> robots, own;
  for (const RegionCertificate& r : found->robots) {
    robots.push_back(model.ids[r.robot]);
    for (const std::string& name : CertificateConstraintNames(model, r)) own.push_back(name);
  }
  proof.reason = std::to_string(robots.size()) + " robots (" + Join(robots) +
                 ") must be pairwise separated, but their own constraints (" + Join(own) +
                 ") keep them in one convex polygon of " +
                 std::to_string(found->region.size()) +
                 " vertices (the hull of their regions, CGAL; each robot's containment "
                 "verified), and " + why;
  return proof;
}

Proof ProvePacking(const Model& model) {
  const std::optional<PackingCertificate> found = FindPacking(model);
  std::string why;
  if (!found || !VerifyPacking(model, *found, &why)) return {};
  Proof proof;
  proof.certificate = "disk_packing";
  proof.constraints = CertificateConstraintNames(model, *found);
  proof.reason = "the robots of " + Join(proof.constraints) + " cannot all hold: " + why;
  return proof;
}

}  // namespace realize_internal
}  // namespace mtmr
