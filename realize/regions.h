// Internal to realize/: the geometric certificates' finders (docs/realize.md,
// "Geometric certificates"), steps of ProveInfeasible (realize/proofs.cc).
//  * empty_region: per robot, its feasible region from its own constraints
//    (range disks to fixed points, clearance, workspace, sight lines to
//    fixed points) by CGAL (ObstacleMap::FeasibleRegion); when it is empty,
//    the constraints it needs (dropped one by one while it stays empty).
//  * disk_packing: robots that must all be within range of one fixed point,
//    more than fit there pairwise separated.
//  * region_packing: the same robots, their feasible regions (CGAL) in one
//    convex polygon smaller than the range disk, more than fit there.
//  * sight_separation (realize/separation.cc): robots joined by sight lines
//    must share a side of every barrier inside the obstacles (a chain of
//    overlapping convex pieces, ObstacleMap::SeparatingBarrier); two of them
//    are kept on different sides (a sight line to a fixed point there, or
//    their own constraints).
// A finder's answer is a proof only after the independent verifier
// (realize/region_verifier.h) accepts it.  No Ceres here.
//
// Example:
//   Proof p = ProveEmptyRegions(model, map);
//   if (p.proven()) std::cout << p.certificate << ": " << p.reason << "\n";
#ifndef MTMR_REALIZE_REGIONS_H_
#define MTMR_REALIZE_REGIONS_H_

#include <optional>
#include <vector>

#include "geometry/geometry.h"
#include "realize/model.h"
#include "realize/proofs.h"
#include "realize/region_verifier.h"

namespace mtmr {
namespace realize_internal {

// The finder of robot `robot`'s empty region: the certificate (the fewest
// constraints the region needs to stay empty, greedily), or nullopt when
// its region is not empty, is unbounded, or a point meets all its
// constraints (a witness: its start, initial guess, range centres, sight
// points or a point of its range disks; with `witnesses` false, for tests,
// none is tried).  Not verified.
std::optional<RegionCertificate> FindEmptyRegion(const Model& model,
                                                 const geometry::ObstacleMap& map, int robot,
                                                 bool witnesses = true);

// The first robot (in model order) with a verified empty_region
// certificate, or an empty Proof.
Proof ProveEmptyRegions(const Model& model, const geometry::ObstacleMap& map);

// The finder of disk_packing: the first fixed point (in constraint order)
// with a group of robots that cannot all fit within range of it.  Not
// verified.
std::optional<PackingCertificate> FindPacking(const Model& model);

// A verified disk_packing certificate, or an empty Proof.
Proof ProvePacking(const Model& model);

// The finder of region_packing: per fixed point (in constraint order) with
// robots that must be within range of it and that disk_packing does not
// prove, when a grid of 16 x 16 clearance queries in the disk suggests that
// the free part is small: each robot's feasible region from its range to
// that point, its clearance and the workspace (ObstacleMap::FeasibleRegion),
// their union's convex hull grown by 2 % of the separation.  Not verified.
// With `screen` false (for tests of the verifier) neither the gate nor the
// bound is applied: the first group's hull, whatever the bound says.
std::optional<RegionPackingCertificate> FindRegionPacking(const Model& model,
                                                          const geometry::ObstacleMap& map,
                                                          bool screen = true);

// A verified region_packing certificate, or an empty Proof.
Proof ProveRegionPacking(const Model& model, const geometry::ObstacleMap& map);

// The finder of sight_separation: for robots joined by sight lines between
// robots, each pair of fixed points they must see or be within range of
// whose segment is blocked, a barrier between them (at most 6 barriers are
// looked for): candidates with each forcing as narrow as it can be (the
// range alone, when its disk keeps off the barrier) and with all of the
// robot's own constraints.  Not verified.
std::vector<SeparationCertificate> FindSightSeparation(const Model& model,
                                                       const geometry::ObstacleMap& map);

// The first candidate the verifier accepts, or an empty Proof.
Proof ProveSightSeparation(const Model& model, const geometry::ObstacleMap& map);

}  // namespace realize_internal
}  // namespace mtmr

#endif  // MTMR_REALIZE_REGIONS_H_
