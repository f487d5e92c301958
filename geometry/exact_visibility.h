// The exact visibility polygon shared by ObstacleMap::VisibilityRegion
// (visibility.cc) and ObstacleMap::FeasibleRegion (regions.cc).  Internal
// header: include only from geometry/*.cc.
#ifndef MTMR_GEOMETRY_EXACT_VISIBILITY_H_
#define MTMR_GEOMETRY_EXACT_VISIBILITY_H_

#include <functional>
#include <vector>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include "geometry/obstacle_map_impl.h"
#include "mtmr/vec2.h"

namespace mtmr {
namespace geometry {

// Obstacle edges may cross each other and the bounding box, so the
// arrangement needs exact constructions (see kernel.h).
using ExactKernel = CGAL::Exact_predicates_exact_constructions_kernel;
using ExactPoint = ExactKernel::Point_2;

// The regularised visibility polygon of q (CGAL's triangular expansion on an
// arrangement of the box bounds_min..bounds_max and every obstacle edge near
// it), its vertices exact and counter-clockwise.  `is_free(p)` says whether p
// is in free space (inside the box, in no obstacle's open interior).  Empty
// when q is not free or no face of free space holds it.
std::vector<ExactPoint> ExactVisibilityPolygon(const std::vector<Obstacle>& obstacles,
                                               const std::function<bool(Vec2)>& is_free,
                                               Vec2 q, Vec2 bounds_min, Vec2 bounds_max);

}  // namespace geometry
}  // namespace mtmr

#endif  // MTMR_GEOMETRY_EXACT_VISIBILITY_H_
