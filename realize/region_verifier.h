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

// "sight_separation": a barrier, a curve inside the obstacles' open
// interiors, puts two robots on different sides, and sight lines join them.
//  barrier: the polyline `points`, segment k (points[k] to points[k + 1], for
//    a closed one also the last point to the first) inside obstacle
//    obstacles[k]; an open one begins and ends outside the workspace (grown
//    by the tolerance), and only its part inside needs to be in obstacles.
//  Side 0 is the side of `reference` (a point of the workspace for an open
//  barrier): a point's side is the parity of the crossings of its segment to
//  the reference with the barrier.
//  first, second: each robot's side, forced by a sight (or relay sight)
//    constraint to a fixed point on that side (`sight`), or else (sight ==
//    -1) by its own constraints `region` (as for empty_region), which allow
//    no point off that side.
//  chain: sight or relay-sight constraints between robots, leading from
//    first.robot to second.robot (empty when they are the same robot).
struct SeparationCertificate {
  struct Forcing {
    int robot = -1;
    int side = 0;
    int sight = -1;            // Index into Model::constraints, or -1.
    RegionCertificate region;  // When sight == -1 (region.robot == robot).
  };
  std::vector<Vec2> points;
  std::vector<int> obstacles;
  bool closed = false;
  Vec2 reference;
  Forcing first, second;
  std::vector<int> chain;  // Indices into Model::constraints.
};

// "region_packing": the robots' own constraints (`robots`, as for
// empty_region) keep each of them in the convex polygon `region`
// (counter-clockwise), and they must be pairwise separated: more than fit.
struct RegionPackingCertificate {
  std::vector<Vec2> region;
  std::vector<RegionCertificate> robots;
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

// True when the certificate is well formed and no positions pass its
// constraints: every segment of the barrier (clipped to the workspace grown
// by the tolerance and a guard, for an open one) keeps more than a guard from
// its obstacle's boundary with its middle inside it (so it lies in the open
// interior), an open one's ends are outside; the sides of the two forcings
// differ, a sight forcing's fixed point has that side (decided: no
// orientation of its crossing test within the guard), a region forcing's
// quadtree (as VerifyEmptyRegion) excludes every cell that is not shown to
// lie on that side (a cell farther than its half-diagonal from the barrier,
// inside the grown workspace, its centre's side decided) or inside an
// obstacle (where every sight line is blocked); the chain leads from the
// first robot to the second.  For an open barrier every robot involved is
// kept in the workspace (its workspace report, named).  Every segment
// between two points of different sides (inside the grown workspace, for an
// open barrier) meets the barrier, so its sight is blocked: the robots of a
// sight line share a side, which the forcings contradict.
bool VerifySightSeparation(const Model& model, const SeparationCertificate& certificate,
                           std::string* why, int max_cells = 200000);

// True when the certificate is well formed and no positions pass its
// constraints: the region is strictly convex; each robot's quadtree (as
// VerifyEmptyRegion) excludes every cell not inside the region; and n disks
// of radius d / 2 around points of the region pairwise at least d apart (d =
// the smallest sum of two radii minus the tolerance) are disjoint and lie in
// the region grown by d / 2, of area A + P d / 2 + pi d^2 / 4 (Steiner; A and
// P the region's area and perimeter): n pi d^2 / 4 exceeds it.
bool VerifyRegionPacking(const Model& model, const RegionPackingCertificate& certificate,
                         std::string* why, int max_cells = 200000);

// The names of the constraints of a certificate, as Realization reports
// them ("m1/range", "v1/clearance"), in the certificate's order.
std::vector<std::string> CertificateConstraintNames(const Model& model,
                                                    const RegionCertificate& certificate);
std::vector<std::string> CertificateConstraintNames(const Model& model,
                                                    const PackingCertificate& certificate);
// The first forcing's, the chain's, the second forcing's, and (open barrier)
// each robot's workspace, each name once.
std::vector<std::string> CertificateConstraintNames(const Model& model,
                                                    const SeparationCertificate& certificate);
// Each robot's own constraints, then each robot's separation.
std::vector<std::string> CertificateConstraintNames(const Model& model,
                                                    const RegionPackingCertificate& certificate);

}  // namespace realize_internal
}  // namespace mtmr

#endif  // MTMR_REALIZE_REGION_VERIFIER_H_
