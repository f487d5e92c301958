// The numeric stage: concrete robot positions that satisfy every task of a
// scenario in its physical environment (ranges, sight lines, obstacles,
// workspace), found by nonlinear least squares and re-checked exactly
// (docs/realize.md).
//
// Example:
//   mtmr::RealizeSummary summary;
//   mtmr::Realization r = mtmr::Realize(scenario, mtmr::RealizeOptions{}, &summary);
//   if (r) std::cout << r.positions.at("v1") << "\n"; else std::cout << r << "\n";
#ifndef MTMR_REALIZE_H_
#define MTMR_REALIZE_H_

#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "mtmr/assignment.h"
#include "mtmr/check.h"
#include "mtmr/error.h"
#include "mtmr/scenario.h"
#include "mtmr/vec2.h"

namespace mtmr {

// Every length below that is called "relative" is multiplied by the
// scenario's extent: the diagonal of the workspace when one is given, else the
// diagonal of the bounding box of every given position (robot starts, target
// positions, centroid points, obstacle vertices), and 1 when that is zero.
struct RealizeOptions {
  // Weight of the movement term |p - start|^2 of each robot, relative to the
  // squared constraint violations (metres^2).  Default 1e-3: small, so it only
  // chooses among feasible positions; the hard constraints are then enforced by
  // a second phase without it.  Must be >= 0.
  double movement_weight = 1e-3;
  // Inequalities hold in the re-check when violated by at most
  // feasibility_tolerance * extent.  Default 1e-9.  Must be >= 0.
  double feasibility_tolerance = 1e-9;
  // Raw constraints with a value hold when |linear value - value| (Euclidean)
  // is at most value_tolerance * extent.  Default 1e-9.  Must be >= 0.
  double value_tolerance = 1e-9;
  // The solver aims at every inequality with this much slack (relative), so
  // that the exact re-check passes despite rounding.  Default 1e-6.  Must be
  // >= 0 and much smaller than any range or radius of interest.
  double solve_margin = 1e-6;
  // Tolerance of a centroid task that gives none, relative.  Default 1e-3.
  // Must be > 0.
  double default_centroid_tolerance = 1e-3;
  // At most this many starts (the first from the robots' starts, the others
  // from sight seeds, other sides, then deterministic random points; see
  // docs/realize.md, "Several starts"); a warm start that is not accepted as
  // is counts as one more, tried first.  Default 0: no count, the starts go
  // on until one is realized, a proof is found or time_limit is reached.  Set
  // it for a result that cannot depend on the machine's speed.  Must be >= 0.
  int max_starts = 0;
  // Ceres iterations of the first phase (movement term on): it only chooses
  // where among the feasible positions to go, so it stops early.  Default 30.
  // Must be >= 1.
  int movement_iterations = 30;
  // Ceres iterations of the second phase (hard constraints only) and of each
  // later pair round.  Default 100.  Must be >= 1.
  int max_iterations = 100;
  // Pairwise separation: a pair of robots enters the problem only when their
  // centres are closer than the sum of their radii plus this cutoff (metres);
  // all pairs are re-checked after each solve and violated ones added.
  // Default -1: automatic, max(4 * largest radius, 0.02 * extent).
  double separation_cutoff = -1.0;
  // Rounds of "solve, add newly violated pairs, solve again" per start.
  // Default 4.  Must be >= 1.
  int max_pair_rounds = 4;
  // Augmented-Lagrangian rounds per solve (of the convex part and of the
  // whole problem) while constraints stay violated: each shifts every
  // violated hinge by its violation (the multiplier update) and solves again.
  // Default 8.  Must be >= 0.
  int max_al_rounds = 8;
  // Rounds of "choose the sides of the non-convex constraints near the
  // robots, solve the convex problem with them" per start (docs/realize.md,
  // "How it solves").  Default 3.  Must be >= 0 (0: no sides).
  int max_side_rounds = 3;
  // Problems with more robots than this use Ceres' sparse normal Cholesky
  // solver (Eigen's sparse Cholesky), smaller ones dense normal Cholesky.
  // Default 10 (docs/performance.md, "Dense or sparse": above about 10
  // robots the sparse solver is as fast or faster; at 50 robots 2.4 times).
  int dense_robot_limit = 10;
  // Ceres threads.  Default 1 (results do not depend on it).  Must be >= 1.
  int num_threads = 1;
  // The time budget in seconds: no further start begins after it (a start
  // under way is finished).  Only a search that is still failing is cut by
  // it; a realized answer found before it is the same on any machine.
  // Default 1.  Must be > 0.
  double time_limit = 1.0;
  // When a proof is found before the search (a cheap proof, or up to 64
  // robots a Farkas certificate at the initial guesses), still solve once so
  // that the report and the picture show the best attempt.  false: return the
  // proof at once, the constraints re-checked at the initial guesses (for
  // callers that only need the status, e.g. numeric synergy).  Default true.
  bool solve_when_proven = true;
  // Run mtmr::Check(scenario, {}) and report the cross-check.  Default true.
  bool symbolic_cross_check = true;
  // Warm start: initial guesses by robot id (robots not named begin at their
  // start), where the solve begins.  The movement term always measures from
  // each robot's start (where it is now), never from the guess.  With
  // hold_warm_start, a guess that passes the exact re-check is returned as it
  // is (no solver iteration), one that fails is first repaired near the guess,
  // and only if that fails do the cold starts follow
  // (RealizeSummary::warm_start says which).  Default empty.  Ids that name
  // no robot are ignored.
  std::map<std::string, Vec2> initial_positions;
  // How a warm start is used.  true: it holds (see initial_positions): a
  // planner re-solving after a small change keeps its previous answer where
  // it still holds and gets it repaired where not.  false: the guess is only
  // the first iterate of the first start, whose movement phase pulls it to
  // the positions nearest the starts, as a cold start does: for callers whose
  // starts move toward the last answer every call and whose answer should
  // follow the starts (sim/controller.cc plans from the orbit centres).
  // Default true.
  bool hold_warm_start = true;

  // True when every field is within its documented range; otherwise false
  // and *error (if not null) says which field.
  bool IsValid(std::string* error) const;
};

// Kept apart on purpose: only kProvenInfeasible says that no positions exist.
enum class RealizeStatus {
  kRealized,          // Every constraint holds in the exact re-check.
  kNotFound,          // The search found no positions; nothing is proven
                      // (they may exist).
  kProvenInfeasible,  // A certificate, re-verified independently of the
                      // solver, shows that no positions pass the re-check
                      // (Realization::certificate names it, reason states it).
  kInvalidInput,      // Realization::error says what is missing.
};
// "realized", "not_found", "proven_infeasible", "invalid_input".
const char* RealizeStatusName(RealizeStatus status);
std::ostream& operator<<(std::ostream& os, RealizeStatus status);

// How the numeric result relates to the symbolic verdict.
enum class CrossCheck {
  kNotChecked,              // Not run, invalid input, or the check hit a limit.
  kCompatibleRealized,      // Both agree: compatible and realized.
  kEnvironmentBlocks,       // Compatible, proven infeasible: the environment
                            // (ranges, obstacles, workspace) blocks it; the
                            // certificate says how.
  kCompatibleNotRealized,   // Compatible, not found: nothing is proven
                            // ("compatible, not realized (no proof)").
  kSlackSynergy,            // Incompatible yet realized: the tasks' slack
                            // (ranges, tolerances) allows a synergy the
                            // generic symbolic model cannot see.
  kIncompatibleNotRealized, // Both agree: incompatible and not realized.
};
// "not_checked", "compatible_realized", "environment_blocks",
// "compatible_not_realized", "slack_synergy", "incompatible_not_realized".
const char* CrossCheckName(CrossCheck cross_check);
std::ostream& operator<<(std::ostream& os, CrossCheck cross_check);

// One re-checked constraint.  Kinds: "range", "sight" (monitor); "centroid";
// "relay_range", "relay_sight" (one per end); "value" (raw constraint with a
// value); "clearance", "separation", "workspace" (one per robot, task "").
struct ConstraintReport {
  std::string task;  // Task id; "" for the constraints every robot has.
  std::string kind;
  bool satisfied = false;
  // Positive = slack, in metres.  range: range - distance; sight: distance of
  // the sight line from the nearest obstacle boundary, or minus the
  // obstacle-crossing depth when blocked; centroid: tolerance - |mean - at|;
  // value: -|value error|; clearance: obstacle distance - radius;
  // separation: distance to the nearest other robot - the sum of radii;
  // workspace: smallest distance to a side - radius.
  double margin = 0.0;
  std::string detail;  // "v1 to t1: distance 4.2 <= range 5"
};
bool operator==(const ConstraintReport& a, const ConstraintReport& b);
std::ostream& operator<<(std::ostream& os, const ConstraintReport& report);

struct Realization {
  RealizeStatus status = RealizeStatus::kNotFound;
  // Final positions by robot id, one per robot (the best attempt when not
  // realized, the initial guesses when the input is invalid).
  std::map<std::string, Vec2> positions;
  // In task order, then clearance, separation and workspace per robot.
  std::vector<ConstraintReport> constraints;
  // kProvenInfeasible: the proof; kNotFound: the violated constraints.
  std::string reason;
  // kProvenInfeasible only: the kind of certificate, one of
  // "workspace_too_small", "fixed_constraint_off", "target_inside_obstacle",
  // "disjoint_range_disks", "range_outside_workspace",
  // "range_inside_obstacle", "inconsistent_values", "convex_farkas",
  // "disk_packing", "region_packing", "empty_region", "sight_separation"
  // (docs/realize.md, "Geometric certificates").  "" otherwise.
  std::string certificate;
  // kProvenInfeasible with "empty_region", "disk_packing", "region_packing"
  // or "sight_separation" (the geometric certificates): the constraints
  // the certificate rests on, named as ViolatedConstraints names them
  // ("m1/range", "m1/sight", "v1/clearance", "v1/workspace",
  // "v1/separation").  Empty otherwise (the other certificates name theirs
  // in `reason`).
  std::vector<std::string> certificate_constraints;
  // The symbolic verdict (unset when not checked) and how it compares.
  std::optional<Verdict> symbolic;
  CrossCheck cross_check = CrossCheck::kNotChecked;
  std::string cross_check_detail;
  Error error;  // Set for kInvalidInput.

  bool realized() const { return status == RealizeStatus::kRealized; }
  explicit operator bool() const { return realized(); }
  // "m1/range, m1/sight" of the unsatisfied reports, in report order.
  std::vector<std::string> ViolatedConstraints() const;
};
bool operator==(const Realization& a, const Realization& b);
bool operator!=(const Realization& a, const Realization& b);
// Status, reason, cross-check, positions and every constraint, one a line.
std::ostream& operator<<(std::ostream& os, const Realization& realization);

// Statistics of one Realize call (not part of the deterministic result).
struct RealizeSummary {
  int starts_tried = 0;
  int iterations = 0;        // Ceres iterations over all phases and starts.
  int solves = 0;            // Ceres Solve calls.
  int residual_blocks = 0;   // Of the last problem.
  int separation_pairs = 0;  // Pairs in the last problem.
  double initial_cost = 0.0; // Of the first solve.
  double final_cost = 0.0;   // Of the last solve.
  double seconds = 0.0;      // Wall time of the whole call.
  std::string linear_solver;        // "DENSE_NORMAL_CHOLESKY" or "SPARSE_NORMAL_CHOLESKY".
  std::string termination_message;  // Ceres' message of the last solve.
  // What became of the warm start (RealizeOptions::initial_positions naming
  // at least one robot, or the previous Realization, with hold_warm_start):
  // "accepted as is" (the guess passed the re-check and is returned
  // unchanged, 0 iterations), "repaired" (the solve from the guess realized
  // the scenario), "abandoned" (it did not; the cold starts followed).
  // Default "": no warm start held.  (A cold call whose starts already pass
  // the re-check also returns them unchanged, with 0 iterations.)
  std::string warm_start;
  // What was tried: starts by origin ("warm repair", "starts" (the robots'
  // starts or the guess), "seeds" (sight seeds and the next sides of the
  // violated robots), "random" (deterministic random points and sides), in
  // that order) with their counts, e.g. "starts 1, seeds 3, random 12".
  std::string starts_by_origin;
  // Why the search stopped: "realized", "proven", "time_limit",
  // "max_starts" or "" (no search: invalid input, or the guess accepted).
  std::string stopped_by;

  // One line: status-independent statistics.
  std::string BriefReport() const;
};

// Finds positions of the scenario's robots satisfying every task constraint
// (see docs/realize.md).  `summary` may be null.  Deterministic: the same
// scenario and options give an equal Realization, unless time_limit cut a
// failing search (then the best attempt depends on how far it got; set
// max_starts for a machine-independent result).
Realization Realize(const Scenario& scenario, const RealizeOptions& options,
                    RealizeSummary* summary);

// Warm start for re-solving after small changes (the simulation, a
// planner): the previous positions are the initial guesses (entries of
// options.initial_positions win), with the same rule as initial_positions:
// returned as they are when they still pass the re-check, else repaired
// first.  The movement term measures from the robots' starts.
Realization Realize(const Scenario& scenario, const RealizeOptions& options,
                    const Realization& previous, RealizeSummary* summary);

// Realize as the numeric test of SolveAssignment (`mtmr assign --numeric`,
// mtmr.assign(numeric=True)): Realize(setting, options) as a NumericOutcome.
// A setting Realize calls invalid input (a target without a position, ...)
// counts as kNotFound, never as proof; check the problem first with
// RealizeCheckProblem.
NumericSettingTest RealizeSettingTest(const RealizeOptions& options);
// Whether every offer of `problem` can be given to Realize: each offer alone,
// with its first eligible coalition, is not invalid input.  Returns true, or
// false and *error (located at the offer when the reason is its own).
bool RealizeCheckProblem(const AssignmentProblem& problem, const RealizeOptions& options,
                         Error* error);

}  // namespace mtmr

#endif  // MTMR_REALIZE_H_
