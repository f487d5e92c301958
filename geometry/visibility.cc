// ObstacleMap::VisibilityRegion (CGAL 2-D visibility on an arrangement of the
// bounding box and the obstacle edges) and ObstacleMap::SeedsSeeing.
#include <algorithm>
#include <cmath>
#include <vector>

#include <CGAL/Arr_naive_point_location.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Triangular_expansion_visibility_2.h>

#include "geometry/exact_visibility.h"
#include "geometry/geometry.h"
#include "geometry/kernel.h"
#include "geometry/obstacle_map_impl.h"

namespace mtmr {
namespace geometry {
namespace {

using Traits = CGAL::Arr_segment_traits_2<ExactKernel>;
using Arrangement = CGAL::Arrangement_2<Traits>;
using ExactSegment = ExactKernel::Segment_2;
using Visibility =
    CGAL::Triangular_expansion_visibility_2<Arrangement, CGAL::Tag_true>;
using PointLocation = CGAL::Arr_naive_point_location<Arrangement>;
using LocationResult = CGAL::Arr_point_location_result<Arrangement>;

constexpr double kPi = 3.14159265358979323846;

// True when p is in free space: inside the closed box and in no obstacle's
// open interior.  (A template because ObstacleMap::Impl is private; it is
// instantiated from ObstacleMap members only.)
template <typename ImplT>
bool IsFree(const ImplT& impl, Vec2 p, Vec2 lo, Vec2 hi) {
  if (p.x < lo.x || p.x > hi.x || p.y < lo.y || p.y > hi.y) return false;
  const Point_2 pp(p.x, p.y);
  for (int i = 0; i < static_cast<int>(impl.obstacles.size()); ++i) {
    if (impl.StrictlyInside(i, pp)) return false;
  }
  return true;
}

Vec2 ToVec(const ExactPoint& p) {
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y())};
}

}  // namespace

std::vector<ExactPoint> ExactVisibilityPolygon(const std::vector<Obstacle>& obstacles,
                                               const std::function<bool(Vec2)>& is_free,
                                               Vec2 q, Vec2 bounds_min, Vec2 bounds_max) {
  std::vector<ExactPoint> region;
  if (!(bounds_min.x < bounds_max.x && bounds_min.y < bounds_max.y)) {
    return region;
  }
  if (!is_free(q)) return region;

  // Environment: bounding box plus every obstacle edge near the box.
  std::vector<ExactSegment> segments;
  const ExactPoint c0(bounds_min.x, bounds_min.y), c1(bounds_max.x, bounds_min.y),
      c2(bounds_max.x, bounds_max.y), c3(bounds_min.x, bounds_max.y);
  segments.emplace_back(c0, c1);
  segments.emplace_back(c1, c2);
  segments.emplace_back(c2, c3);
  segments.emplace_back(c3, c0);
  for (const Obstacle& o : obstacles) {
    if (o.max_x < bounds_min.x || o.min_x > bounds_max.x ||
        o.max_y < bounds_min.y || o.min_y > bounds_max.y) {
      continue;
    }
    for (const BoundaryEdge& e : o.edges) {
      segments.emplace_back(ExactPoint(e.p.x, e.p.y), ExactPoint(e.q.x, e.q.y));
    }
  }
  Arrangement env;
  CGAL::insert(env, segments.begin(), segments.end());

  const ExactPoint eq(q.x, q.y);
  PointLocation locator(env);
  const LocationResult::Type location = locator.locate(eq);
  Visibility visibility(env);
  Arrangement out;
  const double eps = 1e-7 * std::max({1.0, bounds_max.x - bounds_min.x,
                                      bounds_max.y - bounds_min.y});

  if (const auto* face =
          LocationResult::assign<Arrangement::Face_const_handle>(&location)) {
    if ((*face)->is_unbounded()) return region;
    visibility.compute_visibility(eq, *face, out);
  } else if (const auto* edge =
                 LocationResult::assign<Arrangement::Halfedge_const_handle>(
                     &location)) {
    // q on an edge: use the side whose face is free space.
    Arrangement::Halfedge_const_handle chosen;
    bool found = false;
    for (Arrangement::Halfedge_const_handle he : {*edge, (*edge)->twin()}) {
      if (he->face()->is_unbounded()) continue;
      const Vec2 s = ToVec(he->source()->point());
      const Vec2 t = ToVec(he->target()->point());
      const Vec2 dir = t - s;
      const double len = Norm(dir);
      if (!(len > 0)) continue;
      const Vec2 left{-dir.y / len, dir.x / len};  // face lies to the left
      if (is_free(q + eps * left)) {
        chosen = he;
        found = true;
        break;
      }
    }
    if (!found) return region;
    visibility.compute_visibility(eq, chosen, out);
  } else if (const auto* vertex =
                 LocationResult::assign<Arrangement::Vertex_const_handle>(
                     &location)) {
    // q on a vertex: pick an incoming halfedge whose face (the wedge between
    // it and its successor) is free space.
    Arrangement::Halfedge_const_handle chosen;
    bool found = false;
    auto circ = (*vertex)->incident_halfedges();
    const auto start = circ;
    do {
      Arrangement::Halfedge_const_handle he = circ;
      if (!he->face()->is_unbounded()) {
        const Vec2 in_dir = ToVec(he->source()->point()) - q;
        const Vec2 out_dir = ToVec(he->next()->target()->point()) - q;
        const double a_out = std::atan2(out_dir.y, out_dir.x);
        double sweep = std::atan2(in_dir.y, in_dir.x) - a_out;
        while (sweep <= 0) sweep += 2 * kPi;
        const double mid = a_out + 0.5 * sweep;
        const Vec2 probe = q + eps * Vec2{std::cos(mid), std::sin(mid)};
        if (is_free(probe)) {
          chosen = he;
          found = true;
          break;
        }
      }
    } while (++circ != start);
    if (!found) return region;
    visibility.compute_visibility(eq, chosen, out);
  } else {
    return region;
  }

  for (auto f = out.faces_begin(); f != out.faces_end(); ++f) {
    if (f->is_unbounded() || !f->has_outer_ccb()) continue;
    auto ccb = f->outer_ccb();
    const auto first = ccb;
    do {
      const ExactPoint& p = ccb->source()->point();
      if (region.empty() || region.back() != p) region.push_back(p);
    } while (++ccb != first);
    break;
  }
  if (region.size() > 1 && region.front() == region.back()) region.pop_back();
  return region;
}

Ring ObstacleMap::VisibilityRegion(Vec2 q, Vec2 bounds_min, Vec2 bounds_max) const {
  const std::vector<ExactPoint> exact = ExactVisibilityPolygon(
      impl_->obstacles, [&](Vec2 p) { return IsFree(*impl_, p, bounds_min, bounds_max); }, q,
      bounds_min, bounds_max);
  Ring region;
  for (const ExactPoint& p : exact) {
    const Vec2 v = ToVec(p);
    if (region.empty() || region.back() != v) region.push_back(v);
  }
  if (region.size() > 1 && region.front() == region.back()) region.pop_back();
  return region;
}

// Candidates, all deterministic functions of the inputs:
//   * `near` itself and points on the ray q -> near;
//   * a polar grid around q (6 rings x 24 directions, odd rings rotated by
//     half a step);
//   * points just off every obstacle corner within reach (offset along the
//     corner's outward bisector by 1.25 * clearance + 1% of range), which are
//     the corners of the visibility region that hug obstacles.
// Kept: inside the bounds, within `range` of q, SignedDistance >= clearance
// and segment to q not blocked.  Sorted by distance to `near`, then x, then y.
std::vector<Vec2> ObstacleMap::SeedsSeeing(Vec2 q, double range,
                                           double clearance, Vec2 near,
                                           int count, Vec2 bounds_min,
                                           Vec2 bounds_max) const {
  std::vector<Vec2> seeds;
  if (count <= 0 || !(range > 0) || !std::isfinite(range)) return seeds;
  std::vector<Vec2> candidates;
  candidates.reserve(256);
  candidates.push_back(near);
  const Vec2 to_near = near - q;
  const double near_dist = Norm(to_near);
  if (near_dist > 0) {
    const Vec2 dir = (1.0 / near_dist) * to_near;
    for (double f : {0.95, 0.75, 0.5, 0.25}) {
      candidates.push_back(q + (f * std::min(range, near_dist)) * dir);
    }
  }
  constexpr int kRings = 6;
  constexpr int kDirections = 24;
  for (int k = 1; k <= kRings; ++k) {
    const double r = range * (k == kRings ? 0.98 : static_cast<double>(k) / kRings);
    const double phase = (k % 2 == 1) ? 0.5 : 0.0;
    for (int j = 0; j < kDirections; ++j) {
      const double angle = 2 * kPi * (j + phase) / kDirections;
      candidates.push_back(q + r * Vec2{std::cos(angle), std::sin(angle)});
    }
  }
  const double offset = 1.25 * std::max(clearance, 0.0) + 0.01 * range;
  for (const Obstacle& o : impl_->obstacles) {
    const std::vector<Vec2>& ring = o.rings_d[0];
    const int n = static_cast<int>(ring.size());
    for (int k = 0; k < n; ++k) {
      const Vec2 v = ring[k];
      if (Norm(v - q) > range + offset) continue;
      const Vec2 n_in = o.edges[(k + n - 1) % n].outward_normal;
      const Vec2 n_out = o.edges[k].outward_normal;
      Vec2 bis = n_in + n_out;
      const double len = Norm(bis);
      if (!(len > 1e-12)) continue;
      bis = (1.0 / len) * bis;
      candidates.push_back(v + offset * bis);
    }
  }

  for (const Vec2& p : candidates) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    if (p.x < bounds_min.x || p.x > bounds_max.x || p.y < bounds_min.y ||
        p.y > bounds_max.y) {
      continue;
    }
    if (Norm(p - q) > range) continue;
    if (!empty() && SignedDistance(p, nullptr, nullptr) < clearance) continue;
    if (SegmentBlocked(p, q, nullptr)) continue;
    seeds.push_back(p);
  }
  std::sort(seeds.begin(), seeds.end(), [&](const Vec2& x, const Vec2& y) {
    const double dx = Norm(x - near), dy = Norm(y - near);
    if (dx != dy) return dx < dy;
    if (x.x != y.x) return x.x < y.x;
    return x.y < y.y;
  });
  seeds.erase(std::unique(seeds.begin(), seeds.end()), seeds.end());
  if (static_cast<int>(seeds.size()) > count) seeds.resize(count);
  return seeds;
}

}  // namespace geometry
}  // namespace mtmr
