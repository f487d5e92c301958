// ObstacleMap::FeasibleRegion: one robot's feasible region as CGAL polygon
// sets (exact constructions), for the empty_region certificate of realize/
// (docs/realize.md, "Geometric certificates").  Every step over-approximates
// the set of points that meet the query; the certificate built on an empty
// answer is re-verified by realize/region_verifier.cc, which shares no code
// with this file.
#include <algorithm>
#include <cmath>
#include <list>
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
ExactPolygon Circumscribed(const Disk& disk) {
  const double slack = 1e-12 * (std::abs(disk.centre.x) + std::abs(disk.centre.y) + disk.radius);
  const double r = disk.radius / std::cos(kPi / kDiskSides) * (1.0 + 1e-9) + slack;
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

// The bounding box of the set (interval bounds of the exact coordinates).
bool SetBox(const PolygonSet& set, Vec2* lo, Vec2* hi) {
  std::list<ExactPolygonWithHoles> pieces;
  set.polygons_with_holes(std::back_inserter(pieces));
  bool any = false;
  for (const ExactPolygonWithHoles& p : pieces) {
    if (p.is_unbounded()) continue;
    const CGAL::Bbox_2 b = p.outer_boundary().bbox();
    if (!any) {
      *lo = {b.xmin(), b.ymin()};
      *hi = {b.xmax(), b.ymax()};
      any = true;
    } else {
      *lo = {std::min(lo->x, b.xmin()), std::min(lo->y, b.ymin())};
      *hi = {std::max(hi->x, b.xmax()), std::max(hi->y, b.ymax())};
    }
  }
  return any;
}

Ring ToRing(const ExactPolygon& p) {
  Ring ring;
  for (auto v = p.vertices_begin(); v != p.vertices_end(); ++v) {
    ring.push_back({CGAL::to_double(v->x()), CGAL::to_double(v->y())});
  }
  return ring;
}

}  // namespace

Region ObstacleMap::FeasibleRegion(const RegionQuery& query) const {
  Region region;
  std::vector<ExactPolygon> convex;
  if (query.has_box) {
    if (!(query.box_min.x <= query.box_max.x && query.box_min.y <= query.box_max.y)) {
      region.bounded = true;
      return region;  // An empty box.
    }
    convex.push_back(BoxPolygon(query.box_min, query.box_max));
  }
  for (const Disk& d : query.disks) {
    if (!(d.radius >= 0.0) || !std::isfinite(d.radius)) {
      region.bounded = true;
      return region;
    }
    convex.push_back(Circumscribed(d));
  }
  if (convex.empty()) return region;
  region.bounded = true;
  PolygonSet set(convex[0]);
  for (size_t k = 1; k < convex.size() && !set.is_empty(); ++k) set.intersection(convex[k]);

  Vec2 lo, hi;
  if (query.clearance > 0.0 && !set.is_empty() && SetBox(set, &lo, &hi)) {
    const ExactPolygon disk = Inscribed(query.clearance);
    const double c = query.clearance;
    for (const Obstacle& o : impl_->obstacles) {
      if (set.is_empty()) break;
      if (o.max_x + c < lo.x || o.min_x - c > hi.x || o.max_y + c < lo.y || o.min_y - c > hi.y) {
        continue;
      }
      const ExactPolygonWithHoles grown =
          CGAL::minkowski_sum_2(ObstaclePolygon(o), ExactPolygonWithHoles(disk));
      set.difference(grown);
    }
  }
  for (size_t k = 0; k < query.sees.size(); ++k) {
    if (set.is_empty() || !SetBox(set, &lo, &hi)) break;
    const Vec2 q = query.sees[k];
    lo = {std::min(lo.x, q.x), std::min(lo.y, q.y)};
    hi = {std::max(hi.x, q.x), std::max(hi.y, q.y)};
    const double pad = 0.01 * std::max({1.0, hi.x - lo.x, hi.y - lo.y});
    lo = lo - Vec2{pad, pad};
    hi = hi + Vec2{pad, pad};
    const std::vector<ExactPoint> seen = ExactVisibilityPolygon(
        impl_->obstacles,
        [&](Vec2 p) {
          if (p.x < lo.x || p.x > hi.x || p.y < lo.y || p.y > hi.y) return false;
          const Point_2 pp(p.x, p.y);
          for (int i = 0; i < size(); ++i) {
            if (impl_->StrictlyInside(i, pp)) return false;
          }
          return true;
        },
        q, lo, hi);
    ExactPolygon polygon(seen.begin(), seen.end());
    if (polygon.size() < 3 || !polygon.is_simple()) {
      region.unused_sees.push_back(static_cast<int>(k));
      continue;
    }
    if (polygon.is_clockwise_oriented()) polygon.reverse_orientation();
    set.intersection(polygon);
  }

  std::list<ExactPolygonWithHoles> pieces;
  set.polygons_with_holes(std::back_inserter(pieces));
  for (const ExactPolygonWithHoles& p : pieces) {
    if (p.is_unbounded()) continue;
    PolygonWithHoles out;
    out.outer = ToRing(p.outer_boundary());
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) out.holes.push_back(ToRing(*h));
    region.pieces.push_back(std::move(out));
  }
  return region;
}

}  // namespace geometry
}  // namespace mtmr
