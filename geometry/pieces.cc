// ObstacleMap::ConvexPieces: convex partitions of the obstacles (CGAL 2D
// Polygon Partitioning), used by realize/ to choose a side of each obstacle.
#include <CGAL/Partition_traits_2.h>
#include <CGAL/partition_2.h>

#include <iterator>
#include <list>
#include <vector>

#include "geometry/geometry.h"
#include "geometry/kernel.h"
#include "geometry/obstacle_map_impl.h"

namespace mtmr {
namespace geometry {

const std::vector<Ring>& ObstacleMap::ConvexPieces(int obstacle) const {
  const Obstacle& o = impl_->obstacles[obstacle];
  if (o.pieces_ready) return o.pieces;
  o.pieces_ready = true;
  if (o.rings.size() != 1) return o.pieces;  // Holes: no partition.
  const std::vector<Point_2>& ring = o.rings[0];  // Counter-clockwise.
  if (CGAL::is_convex_2(ring.begin(), ring.end(), Kernel())) {
    o.pieces.push_back(o.rings_d[0]);
    return o.pieces;
  }
  using Traits = CGAL::Partition_traits_2<Kernel>;
  std::list<Traits::Polygon_2> parts;
  CGAL::approx_convex_partition_2(ring.begin(), ring.end(), std::back_inserter(parts),
                                  Traits());
  for (const Traits::Polygon_2& part : parts) {
    Ring piece;
    for (auto v = part.vertices_begin(); v != part.vertices_end(); ++v) {
      piece.push_back({v->x(), v->y()});
    }
    o.pieces.push_back(std::move(piece));
  }
  return o.pieces;
}

}  // namespace geometry
}  // namespace mtmr
