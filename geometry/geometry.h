// Obstacle and occlusion geometry for the numeric stage.  Every CGAL type stays
// inside geometry/*.cc (see kernel.h); this header speaks only mtmr::Vec2.
//
// Example:
//   mtmr::geometry::ObstacleMap map({{{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {}}});
//   bool blocked = map.SegmentBlocked({-1, 2}, {5, 2});       // true
//   double d = map.SignedDistance({6, 2}, &grad);              // 2, grad = (1, 0)
#ifndef MTMR_GEOMETRY_GEOMETRY_H_
#define MTMR_GEOMETRY_GEOMETRY_H_

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mtmr/vec2.h"

namespace mtmr {
namespace geometry {

using Ring = std::vector<Vec2>;

// A simple polygon, optionally with holes.  Orientation of the input rings is
// free; implementations normalise it.
struct PolygonWithHoles {
  Ring outer;
  std::vector<Ring> holes;
};

// Why a polygon is not usable.  ring == -1 names the outer boundary, k >= 0
// names holes[k]; vertex is the first offending vertex index or -1.
struct PolygonProblem {
  int ring = -1;
  int vertex = -1;
  std::string message;  // e.g. "polygon is not simple (edges 1 and 3 cross)"
};

// Returns true when `polygon` is valid: every ring has at least 3 vertices, all
// coordinates are finite, every ring is simple and has non-zero area, every hole
// lies strictly inside the outer ring and holes do not overlap one another.
// Otherwise returns false and fills *problem (never null).
bool ValidatePolygon(const PolygonWithHoles& polygon, PolygonProblem* problem);

// The convex hull of `points` (CGAL's convex_hull_2), counter-clockwise,
// without collinear vertices; empty for no points.
Ring ConvexHull(const std::vector<Vec2>& points);

// A closed disk.
struct Disk {
  Vec2 centre;
  double radius = 0.0;
};

// The constraints of one robot's position for ObstacleMap::FeasibleRegion:
// the point must lie in the closed box (when has_box) and in every closed
// disk, at least `clearance` from every obstacle (when > 0), and see every
// point of `sees` (no obstacle interior on the segment).
struct RegionQuery {
  bool has_box = false;
  Vec2 box_min, box_max;
  std::vector<Disk> disks;
  double clearance = 0.0;
  std::vector<Vec2> sees;
};

// The answer of ObstacleMap::FeasibleRegion: an over-approximation of the
// points that meet a RegionQuery, as polygons with holes.
struct Region {
  // False when neither a box nor a disk bounds the query: nothing computed.
  bool bounded = false;
  // Closed polygons (doubles, rounded from the exact answer) whose union
  // contains every point that meets the query.
  std::vector<PolygonWithHoles> pieces;
  // Sight points of the query left out (their visibility polygon could not
  // be computed: the point is not in free space): indices into `sees`.
  std::vector<int> unused_sees;
  bool empty() const { return bounded && pieces.empty(); }
};

// Which parts of a RegionQuery an empty region needs (ObstacleMap::
// FeasibleRegion, when asked and the region is empty): each part dropped in
// turn (the box, the disks, the sight points, the clearance) while the
// region of the parts left stays empty and bounded.
// A curve inside the obstacles' open interiors (ObstacleMap::SeparatingBarrier,
// for realize/'s sight_separation certificate): the polyline `points`, its
// segment k (from points[k] to points[k + 1], and for a closed curve from the
// last point back to the first) inside obstacle obstacles[k].  An open one
// begins and ends outside the box it was asked for; only its part inside the
// box is meant to lie in the obstacles.
struct Barrier {
  std::vector<Vec2> points;
  std::vector<int> obstacles;
  bool closed = false;
};

struct RegionNeeds {
  bool box = false;
  std::vector<int> disks;  // Indices into RegionQuery::disks.
  bool clearance = false;
  std::vector<int> sees;   // Indices into RegionQuery::sees.
};

// A fixed set of obstacles, queried many times per solve.  Build once per
// solve; queries are const and thread-compatible.  Holes are free space.
class ObstacleMap {
 public:
  // The polygons must have passed ValidatePolygon (asserted in debug builds).
  explicit ObstacleMap(const std::vector<PolygonWithHoles>& obstacles);
  ~ObstacleMap();
  ObstacleMap(ObstacleMap&&) noexcept;
  ObstacleMap& operator=(ObstacleMap&&) noexcept;

  int size() const;
  bool empty() const { return size() == 0; }

  // Signed distance from p to the union of obstacle interiors: positive
  // outside every obstacle (distance to the nearest obstacle boundary), negative
  // inside one (minus the distance to that obstacle's boundary).  With no
  // obstacles returns +infinity.  If gradient != nullptr it receives
  // d(distance)/dp (unit length where defined).  If obstacle != nullptr it
  // receives the index of the nearest obstacle (-1 when none).
  double SignedDistance(Vec2 p, Vec2* gradient, int* obstacle) const;

  // True when the closed segment a-b meets the interior of an obstacle (touching
  // a boundary or running along an edge is not blocking).  Uses exact
  // predicates.  *obstacle receives the first blocking obstacle index.
  bool SegmentBlocked(Vec2 a, Vec2 b, int* obstacle) const;

  // A continuous, non-negative measure of how much segment a-b is blocked:
  // 0 exactly when !SegmentBlocked(a, b); otherwise, summed over blocking
  // obstacles, the smallest sideways distance by which the line through a-b
  // would have to move so that the obstacle no longer crosses it (the depth of
  // the obstacle's vertices past the segment on its shallower side).
  // Gradients w.r.t. both endpoints, when non-null, are analytic.
  double SightViolation(Vec2 a, Vec2 b, Vec2* grad_a, Vec2* grad_b) const;

  // The region of points that see q (CGAL 2-D visibility, within `bounds`,
  // a box given as min/max corners, which must contain q).  Returned as a
  // simple polygon, counter-clockwise.  Empty if q is inside an obstacle.
  Ring VisibilityRegion(Vec2 q, Vec2 bounds_min, Vec2 bounds_max) const;

  // Up to `count` points that see q, lie within `range` of q and at least
  // `clearance` outside every obstacle, chosen deterministically (no RNG state
  // outside the call: the same inputs give the same points), closest to
  // `near` first.  Used as multi-start seeds by realize/.
  std::vector<Vec2> SeedsSeeing(Vec2 q, double range, double clearance,
                                Vec2 near, int count, Vec2 bounds_min,
                                Vec2 bounds_max) const;

  // The region of `query` (CGAL Boolean set operations on polygons with
  // exact constructions): the box and each disk (a circumscribed 32-gon,
  // which contains it), minus each obstacle grown by the clearance (its
  // Minkowski sum with an inscribed 16-gon, which the disk contains), and
  // intersected with the visibility polygon of each sight point (as
  // VisibilityRegion).  Every step over-approximates, so an empty answer
  // means no point meets the query (up to the regularisation of the Boolean
  // operations and of the visibility polygon, which drop parts of zero area:
  // a caller that proves with it must re-verify, realize/region_verifier.h).
  // Each part is computed once; when `needs` is not null and the region is
  // empty, *needs receives the parts it needs (RegionNeeds), found from those
  // polygons by Boolean operations alone.
  // Example: FeasibleRegion({true, {0, 0}, {10, 10}, {{{5, 5}, 1}}, 0.5, {}})
  // is the 32-gon around (5, 5) minus the obstacles grown by 0.5.
  // A degenerate input CGAL refuses gives Region() (not bounded: no claim).
  Region FeasibleRegion(const RegionQuery& query, RegionNeeds* needs = nullptr) const;

  // A barrier that the segment x-y crosses an odd number of times, so that
  // every segment from x's side to y's side meets an obstacle's interior:
  // a closed curve, or (when box_min/box_max are not null) an open one whose
  // ends lie outside that box.  Found on a graph of the convex pieces of the
  // obstacles without holes (ConvexPieces): two pieces are joined when their
  // interiors overlap (CGAL Boolean intersection, exact) or they share a
  // diagonal of one obstacle, a piece and the outside of the box when a
  // vertex of the piece is outside it; the curve runs through the pieces'
  // vertex centroids and the joints, and a cycle of the graph whose curve
  // crosses x-y an odd number of times is a barrier.  nullopt when there is
  // none (obstacles with holes are not used).  Not verified: a caller that
  // proves with it must re-verify (realize/region_verifier.h).
  // Example: a wall from below the box to above it, x west and y east of it:
  //   SeparatingBarrier(x, y, &lo, &hi)->points: below, wall centre, above.
  std::optional<Barrier> SeparatingBarrier(Vec2 x, Vec2 y, const Vec2* box_min,
                                           const Vec2* box_max) const;

  // Convex pieces whose union is obstacle `obstacle` (CGAL's approximate
  // convex partition, Hertel-Mehlhorn), each counter-clockwise; the obstacle
  // itself when it is convex.  Empty for an obstacle with holes (no
  // partition is computed for those).  Computed on first use, cached; not
  // thread-safe on first use.  Being at distance >= r from every piece is
  // being at distance >= r from the obstacle.
  const std::vector<Ring>& ConvexPieces(int obstacle) const;

 private:
  Region ComputeRegion(const RegionQuery& query, RegionNeeds* needs) const;

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace geometry
}  // namespace mtmr

#endif  // MTMR_GEOMETRY_GEOMETRY_H_
