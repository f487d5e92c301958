// Internal to realize/: the geometric certificates' finders (docs/realize.md,
// "Geometric certificates"), steps of ProveInfeasible (realize/proofs.cc).
//  * empty_region: per robot, its feasible region from its own constraints
//    (range disks to fixed points, clearance, workspace, sight lines to
//    fixed points) by CGAL (ObstacleMap::FeasibleRegion); when it is empty,
//    the constraints it needs (dropped one by one while it stays empty).
//  * disk_packing: robots that must all be within range of one fixed point,
//    more than fit there pairwise separated.
// A finder's answer is a proof only after the independent verifier
// (realize/region_verifier.h) accepts it.  No Ceres here.
//
// Example:
//   Proof p = ProveEmptyRegions(model, map);
//   if (p.proven()) std::cout << p.certificate << ": " << p.reason << "\n";
#ifndef MTMR_REALIZE_REGIONS_H_
#define MTMR_REALIZE_REGIONS_H_

#include <optional>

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

}  // namespace realize_internal
}  // namespace mtmr

#endif  // MTMR_REALIZE_REGIONS_H_
