// ObstacleMap::Impl, shared by obstacles.cc and visibility.cc.  Internal
// header: include only from geometry/*.cc.
#ifndef MTMR_GEOMETRY_OBSTACLE_MAP_IMPL_H_
#define MTMR_GEOMETRY_OBSTACLE_MAP_IMPL_H_

#include <vector>

#include "geometry/geometry.h"
#include "geometry/kernel.h"

namespace mtmr {
namespace geometry {

// One boundary edge p -> q of an obstacle; the obstacle material lies on its
// left (outer rings are stored counter-clockwise, holes clockwise).
struct BoundaryEdge {
  Vec2 p;
  Vec2 q;
  Vec2 d;               // q - p
  double inv_len2;      // 1 / |d|^2
  Vec2 outward_normal;  // unit, pointing away from the material (right of d)
  Point_2 cp;           // exact copies for predicates
  Point_2 cq;
  int ring;             // 0 = outer, k + 1 = hole k
};

struct Obstacle {
  // rings[0] is the outer boundary (CCW), rings[k + 1] is hole k (CW).
  std::vector<std::vector<Point_2>> rings;
  std::vector<std::vector<Vec2>> rings_d;  // the same rings in doubles
  std::vector<BoundaryEdge> edges;         // all rings, ring by ring
  double min_x, min_y, max_x, max_y;       // bounding box of the outer ring
  mutable bool pieces_ready = false;       // ConvexPieces, computed lazily
  mutable std::vector<std::vector<Vec2>> pieces;
};

struct ObstacleMap::Impl {
  std::vector<Obstacle> obstacles;
  double scale = 1.0;  // a length typical of the scene, for tolerances

  // True when p lies in the open interior of obstacle i (inside the outer ring
  // and outside the closure of every hole).  Exact.
  bool StrictlyInside(int i, const Point_2& p) const;
  // True when the closed segment a-b meets the open interior of obstacle i.
  bool Blocks(int i, const Point_2& a, const Point_2& b) const;
};

}  // namespace geometry
}  // namespace mtmr

#endif  // MTMR_GEOMETRY_OBSTACLE_MAP_IMPL_H_
