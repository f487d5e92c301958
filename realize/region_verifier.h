// Internal to realize/: the independent re-verification of the geometric
// certificates (docs/realize.md, "Geometric certificates").  It reads only
// the model (the obstacles as rings of doubles, the constraints, radii and
// tolerances) and shares no code with the finder (realize/regions.cc and
// geometry/regions.cc, CGAL's Boolean set operations and visibility): no
// CGAL, no ObstacleMap, its own long-double geometry with explicit guards.
// A certificate it accepts shows that no positions pass the exact re-check
// (realize/recheck.cc).  No Ceres, no CGAL here.
//
// Example:
//   RegionCertificate c{/*robot=*/0, /*workspace=*/false, /*clearance=*/true, {0, 1}};
//   std::string why;
//   if (VerifyEmptyRegion(model, c, &why)) ...  // robot 0 has no place
#ifndef MTMR_REALIZE_REGION_VERIFIER_H_
#define MTMR_REALIZE_REGION_VERIFIER_H_

#include <string>
#include <vector>

#include "mtmr/vec2.h"
#include "realize/model.h"

namespace mtmr {
namespace realize_internal {

// "empty_region": robot `robot` cannot meet these constraints together.
//  workspace: its workspace report (inside by its radius, tolerance added);
//  clearance: its clearance report (signed distance >= radius - tolerance);
//  constraints: indices into Model::constraints, each a range, relay_range,
//  sight or relay_sight of this robot to a fixed point.
struct RegionCertificate {
  int robot = -1;
  bool workspace = false;
  bool clearance = false;
  std::vector<int> constraints;
};

// "disk_packing": the robots must all be within range of the one fixed
// point `centre` (the named range or relay_range constraints), and pairwise
// separated (their separation reports): more of them than fit.
struct PackingCertificate {
  Vec2 centre;
  std::vector<int> robots;
  std::vector<int> constraints;  // Indices into Model::constraints.
};

// True when the certificate is well formed and proves that no position of
// the robot passes the named constraints' re-check: a quadtree over the box
// the named workspace and ranges allow, every leaf cell shown to break one
// named constraint at each of its points (outside a range disk; outside the
// workspace; within less than the radius of an obstacle boundary, or inside
// an obstacle; every sight line from the cell crossing an obstacle edge
// properly, or passing through a disk inside an obstacle).  Gives up (false)
// after `max_cells` cells.  *cells (if not null) receives the cells visited;
// *why (if not null) a sentence on the outcome.
bool VerifyEmptyRegion(const Model& model, const RegionCertificate& certificate,
                       std::string* why, int* cells = nullptr, int max_cells = 400000);

// True when the certificate is well formed and no positions pass its
// constraints: n points pairwise at least d apart (d = the smallest sum of
// two radii minus the tolerance) in a disk of radius R (the largest range
// plus the tolerance) need d <= the largest smallest distance of n points
// in a disk of radius R: 2R, sqrt(3) R, sqrt(2) R, 2 sin(pi / 5) R, R, R
// for n = 2..7 (Fejes Toth; Bateman and Erdos for 7), and for any n the
// area bound n (d / 2)^2 <= (R + d / 2)^2.
bool VerifyPacking(const Model& model, const PackingCertificate& certificate,
                   std::string* why);

// The names of the constraints of a certificate, as Realization reports
// them ("m1/range", "v1/clearance"), in the certificate's order.
std::vector<std::string> CertificateConstraintNames(const Model& model,
                                                    const RegionCertificate& certificate);
std::vector<std::string> CertificateConstraintNames(const Model& model,
                                                    const PackingCertificate& certificate);

}  // namespace realize_internal
}  // namespace mtmr

#endif  // MTMR_REALIZE_REGION_VERIFIER_H_
