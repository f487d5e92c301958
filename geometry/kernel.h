// The CGAL kernel of the project.  Internal header: include it only from
// geometry/*.cc so that no other module depends on CGAL.
//
// Kernel (filtered exact predicates, double constructions) is used for every
// yes/no answer (orientation, bounded_side, do_intersect).  ExactKernel is used
// only where CGAL must *construct* new points exactly: building the 2-D
// arrangement for visibility queries, whose input segments (obstacle edges and
// the bounding box) may cross each other.  ExactKernel is typedef'd in
// geometry/exact_visibility.h, the one header of the exact arrangement code
// (visibility.cc and regions.cc), so that the other CGAL units do not compile
// the exact kernel.
#ifndef MTMR_GEOMETRY_KERNEL_H_
#define MTMR_GEOMETRY_KERNEL_H_

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>

namespace mtmr {
namespace geometry {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_2 = Kernel::Point_2;
using Segment_2 = Kernel::Segment_2;
using Polygon_2 = CGAL::Polygon_2<Kernel>;
using Polygon_with_holes_2 = CGAL::Polygon_with_holes_2<Kernel>;

}  // namespace geometry
}  // namespace mtmr

#endif  // MTMR_GEOMETRY_KERNEL_H_
