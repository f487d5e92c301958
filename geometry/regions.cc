// ObstacleMap::FeasibleRegion: one robot's feasible region as CGAL polygon
// sets (exact constructions), for the empty_region certificate of realize/
// (docs/realize.md, "Geometric certificates").  Every step over-approximates
// the set of points that meet the query; the certificate built on an empty
// answer is re-verified by realize/region_verifier.cc, which shares no code
// with this file.
#include <algorithm>
#include <cmath>
#include <limits>
#include <list>
#include <optional>
#include <vector>

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/minkowski_sum_2.h>

#include "geometry/exact_visibility.h"
#include "geometry/geometry.h"
#include "geometry/obstacle_map_impl.h"

namespace mtmr {
namespace geometry {
namespace {

using ExactPolygon = CGAL::Polygon_2<ExactKernel>;
using ExactPolygonWithHoles = CGAL::Polygon_with_holes_2<ExactKernel>;
using PolygonSet = CGAL::Polygon_set_2<ExactKernel>;

constexpr double kPi = 3.14159265358979323846;
// Sides of the polygons that stand for disks.
constexpr int kDiskSides = 32;
constexpr int kClearanceSides = 16;

ExactPolygon BoxPolygon(Vec2 lo, Vec2 hi) {
  ExactPolygon p;
  p.push_back(ExactPoint(lo.x, lo.y));
  p.push_back(ExactPoint(hi.x, lo.y));
  p.push_back(ExactPoint(hi.x, hi.y));
  p.push_back(ExactPoint(lo.x, hi.y));
  return p;
}

// A regular polygon around the disk: its edges are at distance
// radius' cos(pi / n) >= radius from the centre, with radius' enlarged by
// 1e-9 relative (and 1e-12 of the coordinates) so that the vertices, rounded
// to doubles, still leave the disk inside.
// (A disk of radius 0 becomes one of 1e-9 of its coordinates: its vertices
// must stay distinct doubles.)
ExactPolygon Circumscribed(const Disk& disk) {
  const double size = 1.0 + std::abs(disk.centre.x) + std::abs(disk.centre.y);
  const double slack = 1e-12 * (size + disk.radius);
  const double r = std::max(disk.radius / std::cos(kPi / kDiskSides) * (1.0 + 1e-9) + slack,
                            1e-9 * size);
  ExactPolygon p;
  for (int k = 0; k < kDiskSides; ++k) {
    const double a = 2.0 * kPi * k / kDiskSides;
    p.push_back(ExactPoint(disk.centre.x + r * std::cos(a), disk.centre.y + r * std::sin(a)));
  }
  return p;
}

// A regular polygon inside the open disk of radius r around the origin
// (vertices at 1 - 1e-9 of r: rounding cannot push them out).
ExactPolygon Inscribed(double r) {
  ExactPolygon p;
  const double rr = r * (1.0 - 1e-9);
  for (int k = 0; k < kClearanceSides; ++k) {
    const double a = 2.0 * kPi * k / kClearanceSides;
    p.push_back(ExactPoint(rr * std::cos(a), rr * std::sin(a)));
  }
  return p;
}

ExactPolygonWithHoles ObstaclePolygon(const Obstacle& o) {
  auto ring = [](const std::vector<Vec2>& points) {
    ExactPolygon p;
    for (const Vec2& v : points) p.push_back(ExactPoint(v.x, v.y));
    return p;
  };
  std::vector<ExactPolygon> holes;
  for (size_t r = 1; r < o.rings_d.size(); ++r) holes.push_back(ring(o.rings_d[r]));
  return ExactPolygonWithHoles(ring(o.rings_d[0]), holes.begin(), holes.end());
}

// The polygon with its vertices rounded to the nearest doubles: the exact
// constructions behind them (visibility rays, Minkowski sums) are dropped,
// so later operations start from plain numbers and stay fast.  Rounding
// moves a vertex by about 1e-16 of its coordinates: the finder's answer
// may change only for regions thinner than that, and the verifier
// (realize/region_verifier.h) decides every proof.
ExactPolygon Rounded(const ExactPolygon& p) {
  ExactPolygon out;
  for (auto v = p.vertices_begin(); v != p.vertices_end(); ++v) {
    const ExactPoint q(CGAL::to_double(v->x()), CGAL::to_double(v->y()));
    if (out.is_empty() || (out.container().back() != q && out.container().front() != q)) {
      out.push_back(q);
    }
  }
  return out;
}

Ring ToRing(const ExactPolygon& p) {
  Ring ring;
  for (auto v = p.vertices_begin(); v != p.vertices_end(); ++v) {
    ring.push_back({CGAL::to_double(v->x()), CGAL::to_double(v->y())});
  }
  return ring;
}

// The query's parts as exact polygons, and the region of any subset of them.
struct Parts {
  std::vector<ExactPolygon> bounds;  // The box (when given), then the disks.
  bool has_box = false;
  PolygonSet blocked;                // The obstacles grown by the clearance.
  bool has_clearance = false;
  std::vector<ExactPolygon> seen;    // Visibility polygons of the usable sights.
  std::vector<int> seen_index;       // Their indices into RegionQuery::sees.

  // The region of the parts whose flag is set (bounds, then clearance, then
  // seen, in one vector); empty optional when no bound is used.
  std::optional<PolygonSet> Evaluate(const std::vector<bool>& use) const {
    std::optional<PolygonSet> set;
    size_t k = 0;
    for (; k < bounds.size(); ++k) {
      if (!use[k]) continue;
      if (!set) {
        set.emplace(bounds[k]);
      } else if (!set->is_empty()) {
        set->intersection(bounds[k]);
      }
    }
    if (!set) return set;
    if (has_clearance && use[k] && !set->is_empty()) set->difference(blocked);
    ++k;
    for (size_t s = 0; s < seen.size(); ++s, ++k) {
      if (use[k] && !set->is_empty()) set->intersection(seen[s]);
    }
    return set;
  }
};

}  // namespace

Region ObstacleMap::FeasibleRegion(const RegionQuery& query, RegionNeeds* needs) const {
  // A CGAL precondition that fails on a degenerate input (it throws) leaves
  // the region not computed: no claim either way.
  try {
    return ComputeRegion(query, needs);
  } catch (...) {
    return Region();
  }
}

Region ObstacleMap::ComputeRegion(const RegionQuery& query, RegionNeeds* needs) const {
  Region region;
  Parts parts;
  if (query.has_box) {
    if (!(query.box_min.x <= query.box_max.x && query.box_min.y <= query.box_max.y)) {
      region.bounded = true;  // An empty box.
      if (needs != nullptr) *needs = RegionNeeds{true, {}, false, {}};
      return region;
    }
    // A box of zero width (the robot just fits) is widened a little: still
    // around every allowed point, and a valid polygon.
    Vec2 box_lo = query.box_min, box_hi = query.box_max;
    const double pad = 1e-9 * (1.0 + std::abs(box_lo.x) + std::abs(box_lo.y) +
                               std::abs(box_hi.x) + std::abs(box_hi.y));
    if (box_hi.x - box_lo.x < pad) box_lo.x -= pad, box_hi.x += pad;
    if (box_hi.y - box_lo.y < pad) box_lo.y -= pad, box_hi.y += pad;
    parts.bounds.push_back(BoxPolygon(box_lo, box_hi));
    parts.has_box = true;
  }
  // The box around every bound: whatever subset of the parts keeps a bound
  // has its region inside it, so the clearance and sight parts are computed
  // once, there.
  Vec2 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Vec2 hi = -1.0 * lo;
  if (query.has_box) {
    lo = query.box_min;
    hi = query.box_max;
  }
  for (size_t k = 0; k < query.disks.size(); ++k) {
    const Disk& d = query.disks[k];
    if (!(d.radius >= 0.0) || !std::isfinite(d.radius)) {
      region.bounded = true;
      if (needs != nullptr) *needs = RegionNeeds{false, {static_cast<int>(k)}, false, {}};
      return region;
    }
    parts.bounds.push_back(Circumscribed(d));
    const CGAL::Bbox_2 b = parts.bounds.back().bbox();
    lo = {std::min(lo.x, b.xmin()), std::min(lo.y, b.ymin())};
    hi = {std::max(hi.x, b.xmax()), std::max(hi.y, b.ymax())};
  }
  if (parts.bounds.empty()) return region;
  region.bounded = true;

  // A clearance too small for a polygon of distinct vertices is left out
  // (fewer points removed: still around every allowed point).
  if (query.clearance > 1e-9 * (1.0 + std::max({std::abs(lo.x), std::abs(lo.y), std::abs(hi.x),
                                                 std::abs(hi.y)}))) {
    parts.has_clearance = true;
    const ExactPolygon disk = Inscribed(query.clearance);
    const double c = query.clearance;
    for (const Obstacle& o : impl_->obstacles) {
      if (o.max_x + c < lo.x || o.min_x - c > hi.x || o.max_y + c < lo.y || o.min_y - c > hi.y) {
        continue;
      }
      const ExactPolygonWithHoles sum =
          CGAL::minkowski_sum_2(ObstaclePolygon(o), ExactPolygonWithHoles(disk));
      auto valid = [](const ExactPolygon& p) { return p.size() >= 3 && p.is_simple(); };
      const ExactPolygon outer = Rounded(sum.outer_boundary());
      std::vector<ExactPolygon> holes;
      bool ok = valid(outer);
      for (auto h = sum.holes_begin(); ok && h != sum.holes_end(); ++h) {
        holes.push_back(Rounded(*h));
        ok = valid(holes.back());
      }
      if (ok) {
        parts.blocked.join(ExactPolygonWithHoles(outer, holes.begin(), holes.end()));
      } else {
        parts.blocked.join(sum);  // Rounding spoilt it: the exact one.
      }
    }
  }
  for (size_t k = 0; k < query.sees.size(); ++k) {
    const Vec2 q = query.sees[k];
    Vec2 vlo{std::min(lo.x, q.x), std::min(lo.y, q.y)};
    Vec2 vhi{std::max(hi.x, q.x), std::max(hi.y, q.y)};
    const double pad = 0.01 * std::max({1.0, vhi.x - vlo.x, vhi.y - vlo.y});
    vlo = vlo - Vec2{pad, pad};
    vhi = vhi + Vec2{pad, pad};
    const std::vector<ExactPoint> seen = ExactVisibilityPolygon(
        impl_->obstacles,
        [&](Vec2 p) {
          if (p.x < vlo.x || p.x > vhi.x || p.y < vlo.y || p.y > vhi.y) return false;
          const Point_2 pp(p.x, p.y);
          for (int i = 0; i < size(); ++i) {
            if (impl_->StrictlyInside(i, pp)) return false;
          }
          return true;
        },
        q, vlo, vhi);
    ExactPolygon polygon = Rounded(ExactPolygon(seen.begin(), seen.end()));
    if (polygon.size() < 3 || !polygon.is_simple()) {
      region.unused_sees.push_back(static_cast<int>(k));
      continue;
    }
    if (polygon.is_clockwise_oriented()) polygon.reverse_orientation();
    parts.seen.push_back(std::move(polygon));
    parts.seen_index.push_back(static_cast<int>(k));
  }

  std::vector<bool> use(parts.bounds.size() + 1 + parts.seen.size(), true);
  const PolygonSet set = *parts.Evaluate(use);
  std::list<ExactPolygonWithHoles> pieces;
  set.polygons_with_holes(std::back_inserter(pieces));
  for (const ExactPolygonWithHoles& p : pieces) {
    if (p.is_unbounded()) continue;
    PolygonWithHoles out;
    out.outer = ToRing(p.outer_boundary());
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) out.holes.push_back(ToRing(*h));
    region.pieces.push_back(std::move(out));
  }
  if (needs == nullptr || !region.pieces.empty()) return region;

  // The deletion filter: bounds (box, disks), sights, then the clearance.
  const size_t clearance = parts.bounds.size();
  std::vector<size_t> order;
  for (size_t k = 0; k < parts.bounds.size(); ++k) order.push_back(k);
  for (size_t s = 0; s < parts.seen.size(); ++s) order.push_back(clearance + 1 + s);
  if (parts.has_clearance) order.push_back(clearance);
  for (size_t k : order) {
    use[k] = false;
    const std::optional<PolygonSet> fewer = parts.Evaluate(use);
    if (!fewer || !fewer->is_empty()) use[k] = true;
  }
  *needs = RegionNeeds();
  const size_t first_disk = parts.has_box ? 1 : 0;
  needs->box = parts.has_box && use[0];
  for (size_t k = first_disk; k < parts.bounds.size(); ++k) {
    if (use[k]) needs->disks.push_back(static_cast<int>(k - first_disk));
  }
  needs->clearance = parts.has_clearance && use[clearance];
  for (size_t s = 0; s < parts.seen.size(); ++s) {
    if (use[clearance + 1 + s]) needs->sees.push_back(parts.seen_index[s]);
  }
  return region;
}

}  // namespace geometry
}  // namespace mtmr
