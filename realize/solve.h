// Internal to realize/: the Ceres side.  One least-squares problem over all
// robots, either the convex part only (ranges, relay ranges, centroids,
// values; workspace as bounds) or the whole problem (plus sight lines,
// clearance and separation), driven to feasibility by an augmented-Lagrangian
// outer loop (costs.h, Shifted).  Whatever it returns is judged by the exact
// re-check (realize/recheck.h), never by its own cost.
#ifndef MTMR_REALIZE_SOLVE_H_
#define MTMR_REALIZE_SOLVE_H_

#include <ceres/ceres.h>

#include <functional>
#include <memory>
#include <set>
#include <utility>
#include <vector>

#include "geometry/geometry.h"
#include "mtmr/realize.h"
#include "realize/costs.h"
#include "realize/model.h"
#include "realize/proofs.h"

namespace mtmr {
namespace realize_internal {

enum class Part { kConvex, kAll };

class Solver {
 public:
  // `model`, `map` and `options` must outlive the solver.
  Solver(const Model& model, const geometry::ObstacleMap& map,
         const RealizeOptions& options, Part part);

  void SetPositions(const std::vector<Vec2>& positions);
  // Where the movement term measures from: the robots' starts (the default)
  // or, while a warm start is repaired, the guess (a proximal term that keeps
  // the repair near it).  One entry per robot.
  void SetAnchors(const std::vector<Vec2>& anchors);
  std::vector<Vec2> Positions() const;
  // Holds every robot with free[i] false where it is (Ceres constant
  // parameter blocks: the solves then skip every residual of held robots
  // only); an empty vector frees them all.  One entry per robot otherwise.
  void HoldRobots(const std::vector<bool>& free);

  // Adds separation residuals for pairs near the current positions (kAll
  // only); returns how many were new.
  int AddNearPairs(double cutoff);

  // One Ceres solve: phase 1 (movement term on, few iterations) when
  // sqrt_weight > 0, else phase 2 (constraints only, tight tolerances).
  // `max_iterations` > 0 caps the iterations of this solve below the option's.
  void Solve(double sqrt_weight, bool first_phase, RealizeSummary* summary,
             int max_iterations = 0);

  // Adds a chosen side (realize/sides.h) as a hinge; ClearSides removes
  // every side added so far.
  void AddSide(const std::vector<std::pair<int, Vec2>>& terms, double bound);
  void ClearSides();

  // The augmented-Lagrangian multiplier update of every constraint residual
  // at the current positions, and its reset.
  void UpdateShifts();
  void ResetShifts();
  // The sum of Shifted::Excess over every constraint residual (sides
  // included) at the current positions: 0 when all hold with their margins.
  double Excess() const;
  // Shifted::Excess of each side, in the order added.
  std::vector<double> SideExcess() const;

 private:
  static ceres::Problem::Options ProblemOptions();
  void AddConstraints(Part part);
  ceres::ResidualBlockId Add(std::unique_ptr<ceres::CostFunction> cost,
                             const std::vector<int>& robots, Shifted* shifted);

  struct Block {
    Shifted* shifted;
    std::vector<const double*> parameters;
  };

  const Model& model_;
  const geometry::ObstacleMap& map_;
  const RealizeOptions& options_;
  std::vector<double> x_;
  std::vector<Vec2> anchors_;  // Of the movement costs (SetAnchors).
  double sqrt_weight_ = 0.0;
  std::vector<std::unique_ptr<ceres::CostFunction>> costs_;
  std::vector<Block> blocks_;
  std::set<std::pair<int, int>> pairs_;
  std::vector<ceres::ResidualBlockId> side_blocks_;
  size_t first_side_block_ = 0;  // Index into blocks_ of the first side.
  ceres::Problem problem_;  // Declared last: destroyed before costs_.
};

// Pairs (i < j, ascending) of robots whose centres are closer than
// radius_i + radius_j + cutoff.  Sort-and-sweep; deterministic.
std::vector<std::pair<int, int>> NearPairs(const std::vector<Vec2>& positions,
                                           const std::vector<double>& radius,
                                           double cutoff);

// Minimises the squared hinge violations of `rows` over the re-check's
// workspace box from `start` and reads a Farkas certificate off the
// minimiser (multipliers = the violations, directions = the rows' unit
// residuals: at a minimiser their combination is the negative normal of the
// box, so VerifyFarkas accepts it whenever the minimum is clearly above 0).
// It runs in short chunks of iterations and stops as soon as `accept` (the
// caller's independent verifier) accepts the certificate of the current
// iterate; it returns the last certificate, which the caller must not
// trust without that verification.
// The certificate read off `positions` (multipliers = the rows'
// violations, directions = their unit residuals); see SearchFarkas.
FarkasCertificate CertificateAt(const std::vector<ConvexRow>& rows,
                                const std::vector<Vec2>& positions);

// Up to this many robots SearchFarkas minimises by dense projected Newton
// steps (exact Hessian, active bounds held); above, by Ceres.
constexpr int kDenseFarkasRobots = 64;

// Up to this many robots Search::SolveConvex falls back on
// MinimizeConvexViolation when Ceres' convex solve leaves rows violated.
constexpr int kDenseConvexRobots = 128;

// Positions near `start` meeting every row with `margin` to spare where the
// rows allow it (each row's radius shrunk by min(margin, radius / 2)), inside
// the workspace by each robot's radius: the dense projected Newton
// minimiser of SearchFarkas on the shrunk rows.  For small teams (dense
// matrices, 2 n x 2 n); the caller judges the result (ConvexHolds).
std::vector<Vec2> MinimizeConvexViolation(const Model& model, const std::vector<ConvexRow>& rows,
                                          double margin, const std::vector<Vec2>& start);

FarkasCertificate SearchFarkas(const Model& model, const std::vector<ConvexRow>& rows,
                               const std::vector<Vec2>& start,
                               const std::function<bool(const FarkasCertificate&)>& accept);

}  // namespace realize_internal
}  // namespace mtmr

#endif  // MTMR_REALIZE_SOLVE_H_
