// Internal to realize/: infeasibility certificates.  A proof here must hold
// for the exact re-check's tolerances (realize/recheck.h): it shows that no
// positions pass the re-check, so `proven_infeasible` never rests on a failed
// search.  Every certificate is checked here from the model alone; nothing
// the solver computed is trusted (a Farkas certificate found by the convex
// solve, realize/convex.cc, is re-verified by VerifyFarkas).  No Ceres here.
#ifndef MTMR_REALIZE_PROOFS_H_
#define MTMR_REALIZE_PROOFS_H_

#include <string>
#include <utility>
#include <vector>

#include "geometry/geometry.h"
#include "realize/model.h"

namespace mtmr {
namespace realize_internal {

// A proof that no positions exist: the certificate's kind (the names of
// Realization::certificate) and a sentence stating it.  Empty when none.
struct Proof {
  Proof() = default;
  Proof(std::string kind, std::string sentence, std::vector<std::string> named = {})
      : certificate(std::move(kind)), reason(std::move(sentence)), constraints(std::move(named)) {}
  std::string certificate;
  std::string reason;
  // The constraints the proof rests on ("m1/range", "v1/clearance"), for
  // the certificates that list them (the geometric ones: empty_region,
  // disk_packing, region_packing, sight_separation).
  std::vector<std::string> constraints;
  bool proven() const { return !certificate.empty(); }
};

// The cheap proofs, each a named step: a robot wider than the workspace; a
// centroid or value over fixed points only that is off; a sight line to a
// fixed point inside an obstacle; two range disks of one robot that do not
// meet; a range disk outside the workspace or inside obstacles; linearly
// inconsistent values; then the geometric certificates of realize/regions.h
// (disk_packing, region_packing, empty_region, sight_separation), only when
// none of those applies.  The first
// that applies, or an empty Proof.
Proof ProveInfeasible(const Model& model, const geometry::ObstacleMap& map);

// The convex part of the problem (docs/realize.md, "The convex part"): every
// range, relay range, centroid and value constraint is a row
// |sum_i c_i p_i + d| <= radius, and the workspace is a box per robot.  The
// radii and boxes are those of the re-check (tolerances added), so a
// certificate for these rows proves that no positions pass the re-check.
struct ConvexRow {
  std::vector<std::pair<int, double>> terms;  // robot, coefficient
  Vec2 constant;
  double radius = 0.0;
  int constraint = -1;  // Index into Model::constraints.
};
std::vector<ConvexRow> ConvexRows(const Model& model);

// A Farkas certificate for the rows: multipliers lambda_k >= 0 and unit
// vectors u_k.  Summing lambda_k u_k . (sum_i c_ki p_i + d_k) <= lambda_k r_k
// over k gives sum_i g_i . p_i <= sum_k lambda_k (r_k - u_k . d_k), with
// g_i = sum_k lambda_k c_ki u_k.  Every robot with g_i != 0 is confined to a
// box (the workspace, and the box of each of its range disks to fixed
// points), so the left side is at least sum_i min over its box of g_i . p;
// when that exceeds the right side, no positions satisfy every row.
struct FarkasCertificate {
  struct Term {
    int row = -1;
    double lambda = 0.0;
    Vec2 u;
  };
  std::vector<Term> terms;
};

// Re-verifies `certificate` from the model alone; true and a sentence naming
// the rows in *reason when it proves infeasibility, false otherwise.
bool VerifyFarkas(const Model& model, const std::vector<ConvexRow>& rows,
                  const FarkasCertificate& certificate, std::string* reason);

}  // namespace realize_internal
}  // namespace mtmr

#endif  // MTMR_REALIZE_PROOFS_H_
