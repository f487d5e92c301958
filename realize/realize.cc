#include "mtmr/realize.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cstdint>
#include <limits>
#include <cmath>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <utility>

#include "geometry/geometry.h"
#include "realize/model.h"
#include "realize/proofs.h"
#include "realize/random.h"
#include "realize/recheck.h"
#include "realize/sides.h"
#include "realize/solve.h"

namespace mtmr {

using realize_internal::CheckedConstraint;
using realize_internal::FormatNumber;
using realize_internal::FormatPoint;
using realize_internal::Kind;
using realize_internal::Model;
using realize_internal::Part;
using realize_internal::Proof;
using realize_internal::Solver;
using realize_internal::TaskConstraint;

namespace {

struct Attempt {
  std::vector<Vec2> positions;
  std::vector<CheckedConstraint> checks;
  int violated = 0;
  double violation = 0.0;
};

Attempt Score(std::vector<Vec2> positions, std::vector<CheckedConstraint> checks) {
  Attempt a;
  a.positions = std::move(positions);
  a.checks = std::move(checks);
  for (const CheckedConstraint& c : a.checks) {
    if (!c.report.satisfied) {
      ++a.violated;
      a.violation += c.violation;
    }
  }
  return a;
}

bool Better(const Attempt& a, const Attempt& b) {
  if (a.violated != b.violated) return a.violated < b.violated;
  return a.violation < b.violation;
}

std::string Join(const std::vector<std::string>& items) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += ", ";
    out += items[i];
  }
  return out;
}

// "task/kind", or "robot/kind" for the constraints every robot has (their
// detail starts with the robot id).
std::string ConstraintName(const ConstraintReport& r) {
  if (!r.task.empty()) return r.task + "/" + r.kind;
  return r.detail.substr(0, r.detail.find(':')) + "/" + r.kind;
}

// Starts 1 to kSeedStarts come from sight seeds and the next sides
// (Search::NextGuess), the later ones are random (Search::RandomGuess).
constexpr int kSeedStarts = 3;

// The search (docs/realize.md, "How it solves"), step by step.
class Search {
 public:
  Search(const Model& model, const geometry::ObstacleMap& map, const RealizeOptions& options,
         RealizeSummary* stats)
      : model_(model),
        map_(map),
        options_(options),
        stats_(*stats),
        rows_(realize_internal::ConvexRows(model)),
        convex_(model, map, options, Part::kConvex),
        cutoff_(options.separation_cutoff >= 0.0
                    ? options.separation_cutoff
                    : std::max(4.0 * model.max_radius, 0.02 * model.extent)) {}

  // Step 1: the convex part from `guess`: the movement phase (first start
  // only: later starts come from seeds, which it would pull back to the
  // starts), then the hinges alone; if convex rows are left violated, up to
  // kDenseConvexRobots robots projected Newton steps on the squared
  // violations, else (or if those fail) augmented-Lagrangian rounds until
  // every convex row holds.  With `proof`, the hinges run
  // in short chunks and the Farkas certificate of each iterate is tried
  // (cheap): a clearly infeasible convex part is proven after a few
  // iterations, and *proof set.
  std::vector<Vec2> SolveConvex(const std::vector<Vec2>& guess, bool movement, Proof* proof) {
    convex_.ResetShifts();
    convex_.SetPositions(guess);
    if (movement && options_.movement_weight > 0.0) {
      convex_.Solve(std::sqrt(options_.movement_weight), true, &stats_);
    }
    if (proof == nullptr) {
      convex_.Solve(0.0, false, &stats_);
    } else {
      for (int cap : {4, 12, 0}) {
        convex_.Solve(0.0, false, &stats_, cap);
        const std::vector<Vec2> p = convex_.Positions();
        if (ConvexHolds(p)) break;
        Proof found;
        if (realize_internal::VerifyFarkas(model_, rows_, realize_internal::CertificateAt(rows_, p),
                                           &found.reason)) {
          found.certificate = "convex_farkas";
          *proof = std::move(found);
          return p;
        }
      }
    }
    std::vector<Vec2> p = convex_.Positions();
    if (!ConvexHolds(p) && static_cast<int>(p.size()) <= realize_internal::kDenseConvexRobots) {
      // Gauss-Newton on the hinges can crawl (hundreds of iterations from
      // starts far off, at 50 robots and more, and as many more in the
      // augmented-Lagrangian rounds); projected Newton steps on the squared
      // violations do not.
      std::vector<Vec2> q =
          realize_internal::MinimizeConvexViolation(model_, rows_, model_.solve_margin, p);
      if (ConvexHolds(q)) {
        convex_.SetPositions(q);
        return q;
      }
    }
    DriveConvex();
    return convex_.Positions();
  }

  // Augmented-Lagrangian rounds of the convex solver until all of it holds,
  // or a round gains less than a tenth of the excess (the restricted problem
  // is then most likely infeasible: other sides are needed, not more rounds).
  void DriveConvex() {
    double excess = convex_.Excess();
    for (int round = 0; round < options_.max_al_rounds && excess > 0.0; ++round) {
      convex_.UpdateShifts();
      convex_.Solve(0.0, false, &stats_);
      const double next = convex_.Excess();
      if (next > 0.9 * excess) break;
      excess = next;
    }
  }

  // Step 1b: the non-convex constraints near `p` restricted to a chosen side
  // each (realize/sides.h), the convex problem with them solved, and the
  // sides chosen again where the robots moved; up to max_side_rounds,
  // stopping when the re-check passes, or before a round whose sides leave
  // the convex part violated where it held.  A side of a sight line between
  // two robots that cannot be met is released (its line is left to the whole
  // problem; the other way past, the line through both robots, is not
  // linear).
  std::vector<Vec2> SolveSides(std::vector<Vec2> p) {
    for (int round = 0; round < options_.max_side_rounds; ++round) {
      std::vector<realize_internal::Side> sides =
          realize_internal::ChooseSides(model_, map_, p, cutoff_, rank_, true);
      if (sides.empty()) break;
      for (int pass = 0; pass < 2; ++pass) {
        convex_.ClearSides();
        for (const realize_internal::Side& side : sides) convex_.AddSide(side.terms, side.bound);
        convex_.ResetShifts();
        convex_.SetPositions(p);
        convex_.Solve(0.0, false, &stats_);
        DriveConvex();
        if (pass > 0 || convex_.Excess() == 0.0) break;
        const std::vector<double> excess = convex_.SideExcess();
        std::vector<realize_internal::Side> kept;
        for (size_t k = 0; k < sides.size(); ++k) {
          if (!(sides[k].between_robots && excess[k] > 0.0)) kept.push_back(sides[k]);
        }
        if (kept.size() == sides.size()) break;
        sides = std::move(kept);
      }
      std::vector<Vec2> q = convex_.Positions();
      // Sides that the convex part cannot meet with (its rows left violated)
      // are a wrong choice: the whole problem does better from before them.
      if (!ConvexHolds(q) && ConvexHolds(p)) break;
      p = std::move(q);
      if (Judge(p).violated == 0) break;
    }
    convex_.ClearSides();
    return p;
  }

  // True when every convex row holds at `p` within the re-check's tolerance.
  bool ConvexHolds(const std::vector<Vec2>& p) const {
    for (const realize_internal::ConvexRow& row : rows_) {
      Vec2 value = row.constant;
      for (const auto& [robot, c] : row.terms) value = value + c * p[robot];
      if (Norm(value) > row.radius) return false;
    }
    return true;
  }

  // Step 2, when the convex part failed: a Farkas certificate, re-verified.
  Proof ProveConvexInfeasible(const std::vector<Vec2>& from) const {
    auto verify = [this](const realize_internal::FarkasCertificate& c) {
      return realize_internal::VerifyFarkas(model_, rows_, c, nullptr);
    };
    const realize_internal::FarkasCertificate certificate =
        realize_internal::SearchFarkas(model_, rows_, from, verify);
    Proof proof;  // Verified again here: the search's word is not taken.
    if (realize_internal::VerifyFarkas(model_, rows_, certificate, &proof.reason)) {
      proof.certificate = "convex_farkas";
    }
    return proof;
  }

  // Step 3: the whole problem from the convex solution: pair rounds, then
  // augmented-Lagrangian rounds while the re-check fails.
  Attempt SolveAll(const std::vector<Vec2>& start) {
    if (!full_) full_.emplace(model_, map_, options_, Part::kAll);  // On first use.
    Solver& full = *full_;
    full.ResetShifts();
    full.SetPositions(start);
    for (int round = 0; round < options_.max_pair_rounds; ++round) {
      const int added = full.AddNearPairs(cutoff_);
      if (round > 0 && added == 0) break;
      full.Solve(0.0, false, &stats_);
    }
    Attempt attempt = Judge(full.Positions());
    for (int round = 0; round < options_.max_al_rounds && attempt.violated > 0; ++round) {
      full.UpdateShifts();
      full.Solve(0.0, false, &stats_);
      full.AddNearPairs(cutoff_);
      Attempt next = Judge(full.Positions());
      if (Better(next, attempt)) attempt = std::move(next);
    }
    full.AddNearPairs(cutoff_);  // Leave the pair set complete for reuse.
    return attempt;
  }

  // The repair of a warm start that fails the re-check (docs/realize.md,
  // "Warm starts"): steps 1, 1b and 3 of a start from `guess`, each judged:
  // the convex part, then the sides, then the whole problem.  The first that
  // passes the re-check is returned; else the best.  The convex part's first
  // phase measures from the guess, not from the starts: a proximal term that
  // keeps the repair near the guess (the movement phase would pull it back
  // to the starts) and lets Gauss-Newton see every row the change makes
  // binding at once (from a guess on the rows' margins the hinges alone
  // crawl: hundreds of iterations at 50 robots).
  //
  // Before all that, a local repair: step 1 with every robot held at the
  // guess except those of the constraints `at_guess` (the re-check of the
  // guess) finds violated and those sharing a constraint with them, when
  // they are at most half the team.  Ceres then skips every residual of
  // held robots only, so a small change costs a small solve.  It is judged
  // like the rest: when it fails the re-check, the repair of the whole team
  // follows from the guess as before (its attempt is kept only if better).
  Attempt Repair(const std::vector<Vec2>& guess, const std::vector<CheckedConstraint>& at_guess) {
    ++stats_.starts_tried;
    convex_.SetAnchors(guess);
    Attempt best;
    bool have_best = false;
    const std::vector<bool> local = LocalRobots(at_guess);
    const auto moving = std::count(local.begin(), local.end(), true);
    if (moving > 0 && 2 * moving <= static_cast<long>(local.size())) {
      convex_.HoldRobots(local);
      const std::vector<Vec2> p = SolveConvex(guess, /*movement=*/true, nullptr);
      convex_.HoldRobots({});
      best = Judge(p);
      have_best = true;
      if (best.violated == 0) {
        convex_.SetAnchors(model_.start);
        return best;
      }
    }
    const std::vector<Vec2> convex = SolveConvex(guess, /*movement=*/true, nullptr);
    convex_.SetAnchors(model_.start);
    Attempt next = Judge(convex);
    if (!have_best || Better(next, best)) best = std::move(next);
    if (best.violated == 0) return best;
    std::vector<Vec2> sides = SolveSides(convex);
    next = Judge(sides);
    if (Better(next, best)) best = std::move(next);
    if (best.violated == 0) return best;
    next = SolveAll(sides);
    if (Better(next, best)) best = std::move(next);
    return best;
  }

  // Per robot, whether it takes part in a constraint that `checks` finds
  // violated, or shares a constraint of the model with such a robot.
  std::vector<bool> LocalRobots(const std::vector<CheckedConstraint>& checks) const {
    const size_t n = model_.ids.size();
    std::vector<bool> core(n, false);
    for (const CheckedConstraint& c : checks) {
      if (c.report.satisfied) continue;
      for (int robot : c.robots) {
        if (robot >= 0 && static_cast<size_t>(robot) < n) core[robot] = true;
      }
    }
    std::vector<bool> local = core;
    std::vector<int> robots;
    for (const TaskConstraint& c : model_.constraints) {
      robots.clear();
      if (c.robot >= 0) robots.push_back(c.robot);
      if (c.other.is_robot()) robots.push_back(c.other.robot);
      for (const auto& term : c.terms) robots.push_back(term.first);
      if (std::none_of(robots.begin(), robots.end(), [&](int r) { return core[r]; })) continue;
      for (int r : robots) local[r] = true;
    }
    return local;
  }

  // The starts (steps 1 to 4), until one passes the re-check, a proof is
  // found, max_starts starts were tried or time_limit is reached; the best
  // attempt.  A held warm start (Model::warm with hold_warm_start) is
  // repaired first; when that fails the cold starts follow, from the robots'
  // starts.  `elapsed` gives the seconds since Realize began.
  template <typename Clock>
  Attempt Run(const Clock& elapsed, Proof* proof, const std::vector<CheckedConstraint>& at_guess) {
    std::vector<Vec2> guess = model_.initial;
    Attempt best;
    bool have_best = false;
    const int n = static_cast<int>(model_.ids.size());
    const bool hold = model_.warm && options_.hold_warm_start;
    const int max_starts = proof->proven() ? (options_.solve_when_proven ? 1 : 0)
                           : options_.max_starts > 0 ? options_.max_starts
                                                     : std::numeric_limits<int>::max();
    if (hold) {
      stats_.warm_start = "abandoned";  // Unless repaired below.
      if (!proof->proven() && n > 0) {
        best = Repair(guess, at_guess);
        Tried("warm repair");
        if (best.violated == 0) {
          stats_.warm_start = "repaired";
          stats_.stopped_by = "realized";
          return best;
        }
        have_best = true;
        if (elapsed() > options_.time_limit) {
          stats_.stopped_by = "time_limit";
          return best;
        }
      }
    }
    if (max_starts == 0) return have_best ? best : Judge(guess);  // At the guesses.
    if (hold) guess = model_.start;  // Cold from here on.
    if (n > 0 && n <= realize_internal::kDenseFarkasRobots && !proof->proven()) {
      // A Farkas certificate straight from the guess (cheap at this size):
      // a clearly infeasible convex part needs no Ceres solve at all.
      *proof = ProveConvexInfeasible(guess);
      if (proof->proven() && !options_.solve_when_proven) {
        stats_.stopped_by = "proven";
        return Judge(guess);
      }
    }
    const char* origin = "starts";
    for (int start = 0; start < max_starts; ++start) {
      ++stats_.starts_tried;
      Tried(origin);
      std::vector<Vec2> convex = guess;
      if (n > 0) {
        const bool prove = start == 0 && !proof->proven();
        convex = SolveConvex(guess, start == 0, prove ? proof : nullptr);
        if (prove && !proof->proven() && !ConvexHolds(convex)) {
          *proof = ProveConvexInfeasible(convex);
        }
        if (prove && proof->proven() && !options_.solve_when_proven) {
          stats_.stopped_by = "proven";
          return Judge(convex);
        }
      }
      Attempt attempt = n > 0 ? SolveAll(SolveSides(convex)) : Judge(convex);
      if (!have_best || Better(attempt, best)) {
        best = std::move(attempt);
        have_best = true;
      }
      if (best.violated == 0) {
        stats_.stopped_by = "realized";
        break;
      }
      if (proof->proven()) {
        stats_.stopped_by = "proven";
        break;
      }
      if (start + 1 >= max_starts) {
        stats_.stopped_by = "max_starts";
        break;
      }
      if (elapsed() > options_.time_limit) {
        stats_.stopped_by = "time_limit";
        break;
      }
      if (start < kSeedStarts && NextGuess(best, start, &guess)) {
        origin = "seeds";
      } else {
        RandomGuess(best, start, &guess);
        origin = "random";
      }
    }
    return best;
  }

  // Counts one start of `origin` in RealizeSummary::starts_by_origin.
  void Tried(const char* origin) {
    static constexpr const char* kOrigins[] = {"warm repair", "starts", "seeds", "random"};
    std::string report;
    for (int k = 0; k < 4; ++k) {
      if (std::string(origin) == kOrigins[k]) ++tried_[k];
      if (tried_[k] == 0) continue;
      if (!report.empty()) report += ", ";
      report += std::string(kOrigins[k]) + " " + std::to_string(tried_[k]);
    }
    stats_.starts_by_origin = report;
  }

  Attempt Judge(std::vector<Vec2> positions) const {
    std::vector<CheckedConstraint> checks =
        realize_internal::Recheck(model_, map_, positions, /*details=*/false);
    return Score(std::move(positions), std::move(checks));
  }

  // Step 4: the next start: `best` with every robot of a violated constraint
  // that watches a fixed point moved to its next seed, and every robot of a
  // violated constraint taking its next side of the obstacles and pairs
  // near it (rank start + 1).  False when nothing changed.
  bool NextGuess(const Attempt& best, int start, std::vector<Vec2>* guess) {
    if (!seeds_ready_) ComputeSeeds();
    *guess = best.positions;
    const int n = static_cast<int>(model_.ids.size());
    std::vector<bool> reseed(n, false);
    for (const CheckedConstraint& c : best.checks) {
      if (c.report.satisfied) continue;
      for (int robot : c.robots) {
        if (robot >= 0) reseed[robot] = true;
      }
    }
    bool moved = false;
    rank_.assign(n, 0);
    for (int i = 0; i < n; ++i) {
      if (!reseed[i]) continue;
      rank_[i] = start + 1;
      moved = true;  // Its sides change.
      if (start < static_cast<int>(seeds_[i].size())) (*guess)[i] = seeds_[i][start];
    }
    return moved;
  }

  // Step 4, once the seeds are used up (or changed nothing): a random start,
  // deterministic in `start` (realize/random.h).  From `best`, the robots of
  // the violated constraints move, on every second start also every robot
  // sharing a constraint with them, on every fourth all robots: a robot with
  // ranges to fixed points to a random point within one of them (the best of
  // a few draws against its other ranges), any other by a random offset of up
  // to three times the spread; each moved robot takes a random rank of sides.
  void RandomGuess(const Attempt& best, int start, std::vector<Vec2>* guess) {
    const int n = static_cast<int>(model_.ids.size());
    if (anchors_.empty()) ComputeAnchors();
    realize_internal::Random rng(0x6D746D72ull + 0x9E3779B97F4A7C15ull *
                                                     static_cast<std::uint64_t>(start));
    const int k = start - kSeedStarts;
    std::vector<bool> move(n, k % 4 == 3);
    for (const CheckedConstraint& c : best.checks) {
      if (c.report.satisfied) continue;
      for (int robot : c.robots) {
        if (robot >= 0) move[robot] = true;
      }
    }
    if (k % 2 == 1) {
      const std::vector<bool> violated = move;
      for (const std::vector<int>& robots : constraint_robots_) {
        bool touches = false;
        for (int robot : robots) touches = touches || violated[robot];
        if (!touches) continue;
        for (int robot : robots) move[robot] = true;
      }
    }
    *guess = best.positions;
    rank_.assign(n, 0);
    const double spread = std::max(4.0 * model_.max_radius, 0.05 * model_.extent);
    for (int i = 0; i < n; ++i) {
      if (!move[i]) continue;
      rank_[i] = rng.Int(0, 7);
      const std::vector<std::pair<Vec2, double>>& disks = anchors_[i];
      if (disks.empty()) {
        (*guess)[i] = best.positions[i] + rng.InDisk({0.0, 0.0}, spread * rng.Uniform(1.0, 3.0));
        continue;
      }
      double least = std::numeric_limits<double>::infinity();
      for (int draw = 0; draw < 8 && least > 0.0; ++draw) {
        const auto& [centre, range] = disks[rng.Int(0, static_cast<int>(disks.size()) - 1)];
        const Vec2 p = rng.InDisk(centre, range);
        double excess = 0.0;
        for (const auto& [other, r] : disks) excess += std::max(0.0, Norm(p - other) - r);
        if (excess < least) {
          least = excess;
          (*guess)[i] = p;
        }
      }
    }
  }

 private:
  // Per robot, the disks (fixed point, range) of its ranges to fixed points,
  // and per constraint the robots it involves (RandomGuess).
  void ComputeAnchors() {
    anchors_.assign(model_.ids.size(), {});
    for (const TaskConstraint& c : model_.constraints) {
      std::vector<int> robots;
      if (c.robot >= 0) robots.push_back(c.robot);
      if (c.other.is_robot()) robots.push_back(c.other.robot);
      for (const auto& [robot, coefficient] : c.terms) robots.push_back(robot);
      if (robots.size() > 1) constraint_robots_.push_back(robots);
      if ((c.kind == Kind::kRange || c.kind == Kind::kRelayRange) && !c.other.is_robot() &&
          c.robot >= 0) {
        anchors_[c.robot].push_back({c.other.point, c.range});
      }
    }
  }

  // Per robot, points that see the fixed point of its first sight constraint:
  // ObstacleMap::SeedsSeeing, plus the point nearest the start of the
  // obstacle-free disk of radius sd(q) - clearance around q (it sees q and
  // leaves room for the robot; it finds small rooms the sampled seeds miss).
  void ComputeSeeds() {
    seeds_ready_ = true;
    const int n = static_cast<int>(model_.ids.size());
    seeds_.assign(n, {});
    for (int i = 0; i < n; ++i) {
      for (const TaskConstraint& c : model_.constraints) {
        if (c.robot != i || c.other.is_robot() ||
            (c.kind != Kind::kSight && c.kind != Kind::kRelaySight)) {
          continue;
        }
        const double clearance = model_.radius[i] + model_.solve_margin;
        seeds_[i] = map_.SeedsSeeing(c.other.point, c.range, clearance, model_.start[i],
                                     kSeedStarts, model_.bounds_min,
                                     model_.bounds_max);
        const double sd = map_.SignedDistance(c.other.point, nullptr, nullptr);
        const double reach = std::min(c.range, sd - clearance);
        if (reach >= 0.0 && static_cast<int>(seeds_[i].size()) < kSeedStarts) {
          const Vec2 away = model_.start[i] - c.other.point;
          const double norm = Norm(away);
          seeds_[i].push_back(norm > reach ? c.other.point + (reach / norm) * away
                                           : model_.start[i]);
        }
        break;
      }
    }
  }

  const Model& model_;
  const geometry::ObstacleMap& map_;
  const RealizeOptions& options_;
  RealizeSummary& stats_;
  std::vector<realize_internal::ConvexRow> rows_;
  Solver convex_;
  std::optional<Solver> full_;  // The whole problem, built when first needed.
  double cutoff_;
  bool seeds_ready_ = false;
  std::vector<std::vector<Vec2>> seeds_;
  std::vector<int> rank_;  // Side ranks per robot (empty: all 0).
  std::vector<std::vector<std::pair<Vec2, double>>> anchors_;  // ComputeAnchors.
  std::vector<std::vector<int>> constraint_robots_;            // ComputeAnchors.
  int tried_[4] = {0, 0, 0, 0};  // Starts by origin (Tried).
};

// The Realization of invalid input: the error and the known positions.
Realization InvalidInput(const Scenario& scenario, const RealizeOptions& options,
                         const Error& error) {
  Realization result;
  result.status = RealizeStatus::kInvalidInput;
  result.error = error;
  for (const Robot& robot : scenario.robots) {
    auto it = options.initial_positions.find(robot.id);
    if (it != options.initial_positions.end()) {
      result.positions[robot.id] = it->second;
    } else if (robot.start) {
      result.positions[robot.id] = *robot.start;
    }
  }
  return result;
}

// Status, reason and certificate from the best attempt and the proof; its
// reports re-checked once more, now with their sentences.
void Classify(const Model& model, const geometry::ObstacleMap& map, Attempt best,
              const Proof& proof, const RealizeSummary& stats, Realization* result) {
  for (size_t i = 0; i < model.ids.size(); ++i) {
    result->positions[model.ids[i]] = best.positions[i];
  }
  best.checks = realize_internal::Recheck(model, map, best.positions);
  for (CheckedConstraint& c : best.checks) result->constraints.push_back(std::move(c.report));
  const std::vector<std::string> violated = result->ViolatedConstraints();
  if (violated.empty()) {
    // A proof with realized positions would be a false proof: a bug.
    assert(!proof.proven() && "an infeasibility proof for a realized scenario");
    result->status = RealizeStatus::kRealized;
  } else if (proof.proven()) {
    result->status = RealizeStatus::kProvenInfeasible;
    result->certificate = proof.certificate;
    result->certificate_constraints = proof.constraints;
    result->reason = proof.reason;
  } else {
    result->status = RealizeStatus::kNotFound;
    const int starts = stats.starts_tried;
    result->reason = "no positions found after " + std::to_string(starts) +
                     (starts == 1 ? " start" : " starts");
    if (!stats.starts_by_origin.empty()) {
      result->reason += " (" + stats.starts_by_origin;
      if (!stats.stopped_by.empty()) result->reason += "; stopped by " + stats.stopped_by;
      result->reason += ")";
    }
    result->reason += " (nothing proven); still violated: " + Join(violated);
  }
}

// The symbolic verdict and how the numeric result compares with it.
void CrossCheckSymbolic(const Scenario& scenario, Realization* result) {
  const CheckResult check = Check(scenario, CheckOptions{});
  if (check.verdict == Verdict::kLimitReached) {
    result->cross_check_detail = "the symbolic check reached a limit";
    return;
  }
  result->symbolic = check.verdict;
  const bool compatible = check.compatible();
  const std::string tasks = Join(check.conflicting_tasks);
  if (compatible && result->realized()) {
    result->cross_check = CrossCheck::kCompatibleRealized;
    result->cross_check_detail = "symbolically compatible and realized";
  } else if (compatible && result->status == RealizeStatus::kProvenInfeasible) {
    result->cross_check = CrossCheck::kEnvironmentBlocks;
    result->cross_check_detail =
        "symbolically compatible but proven infeasible: the environment blocks it (" +
        result->certificate + ": " + result->reason + ")";
  } else if (compatible) {
    result->cross_check = CrossCheck::kCompatibleNotRealized;
    result->cross_check_detail =
        "compatible, not realized (no proof); still violated: " +
        Join(result->ViolatedConstraints());
  } else if (result->realized()) {
    result->cross_check = CrossCheck::kSlackSynergy;
    result->cross_check_detail =
        "symbolically incompatible (tasks " + tasks +
        ") yet realized: the tasks' slack (ranges, tolerances) allows a "
        "synergy the generic symbolic model cannot see";
  } else {
    result->cross_check = CrossCheck::kIncompatibleNotRealized;
    result->cross_check_detail =
        "symbolically incompatible (tasks " + tasks + ") and not realized";
  }
}

}  // namespace

bool RealizeOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& message) {
    if (error != nullptr) *error = message;
    return false;
  };
  auto finite_nonnegative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!finite_nonnegative(movement_weight)) return fail("movement_weight must be >= 0");
  if (!finite_nonnegative(feasibility_tolerance)) {
    return fail("feasibility_tolerance must be >= 0");
  }
  if (!finite_nonnegative(value_tolerance)) return fail("value_tolerance must be >= 0");
  if (!finite_nonnegative(solve_margin)) return fail("solve_margin must be >= 0");
  if (!(std::isfinite(default_centroid_tolerance) && default_centroid_tolerance > 0.0)) {
    return fail("default_centroid_tolerance must be > 0");
  }
  if (max_starts < 0) return fail("max_starts must be >= 0");
  if (max_iterations < 1) return fail("max_iterations must be >= 1");
  if (movement_iterations < 1) return fail("movement_iterations must be >= 1");
  if (!(separation_cutoff < 0.0 || std::isfinite(separation_cutoff))) {
    return fail("separation_cutoff must be finite (or negative for automatic)");
  }
  if (max_pair_rounds < 1) return fail("max_pair_rounds must be >= 1");
  if (max_al_rounds < 0) return fail("max_al_rounds must be >= 0");
  if (max_side_rounds < 0) return fail("max_side_rounds must be >= 0");
  if (dense_robot_limit < 0) return fail("dense_robot_limit must be >= 0");
  if (num_threads < 1) return fail("num_threads must be >= 1");
  if (!(time_limit > 0.0)) return fail("time_limit must be > 0");
  for (const auto& [id, p] : initial_positions) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      return fail("initial_positions[" + id + "] is not finite");
    }
  }
  return true;
}

const char* RealizeStatusName(RealizeStatus status) {
  switch (status) {
    case RealizeStatus::kRealized: return "realized";
    case RealizeStatus::kNotFound: return "not_found";
    case RealizeStatus::kProvenInfeasible: return "proven_infeasible";
    case RealizeStatus::kInvalidInput: return "invalid_input";
  }
  return "?";
}

std::ostream& operator<<(std::ostream& os, RealizeStatus status) {
  return os << RealizeStatusName(status);
}

const char* CrossCheckName(CrossCheck cross_check) {
  switch (cross_check) {
    case CrossCheck::kNotChecked: return "not_checked";
    case CrossCheck::kCompatibleRealized: return "compatible_realized";
    case CrossCheck::kEnvironmentBlocks: return "environment_blocks";
    case CrossCheck::kCompatibleNotRealized: return "compatible_not_realized";
    case CrossCheck::kSlackSynergy: return "slack_synergy";
    case CrossCheck::kIncompatibleNotRealized: return "incompatible_not_realized";
  }
  return "?";
}

std::ostream& operator<<(std::ostream& os, CrossCheck cross_check) {
  return os << CrossCheckName(cross_check);
}

bool operator==(const ConstraintReport& a, const ConstraintReport& b) {
  return a.task == b.task && a.kind == b.kind && a.satisfied == b.satisfied &&
         a.margin == b.margin && a.detail == b.detail;
}

std::ostream& operator<<(std::ostream& os, const ConstraintReport& r) {
  os << (r.satisfied ? "[ok] " : "[VIOLATED] ");
  if (!r.task.empty()) os << r.task << " ";
  return os << r.kind << " margin " << FormatNumber(r.margin) << ": "
            << r.detail;
}

std::vector<std::string> Realization::ViolatedConstraints() const {
  std::vector<std::string> out;
  for (size_t i = 0; i < constraints.size(); ++i) {
    if (!constraints[i].satisfied) {
      out.push_back(ConstraintName(constraints[i]));
    }
  }
  return out;
}

bool operator==(const Realization& a, const Realization& b) {
  if (a.positions.size() != b.positions.size()) return false;
  for (auto i = a.positions.begin(), j = b.positions.begin();
       i != a.positions.end(); ++i, ++j) {
    if (i->first != j->first || i->second != j->second) return false;
  }
  return a.status == b.status && a.constraints == b.constraints &&
         a.reason == b.reason && a.certificate == b.certificate &&
         a.certificate_constraints == b.certificate_constraints && a.symbolic == b.symbolic &&
         a.cross_check == b.cross_check &&
         a.cross_check_detail == b.cross_check_detail &&
         a.error.location == b.error.location &&
         a.error.message == b.error.message;
}

bool operator!=(const Realization& a, const Realization& b) { return !(a == b); }

std::ostream& operator<<(std::ostream& os, const Realization& r) {
  os << "status: " << RealizeStatusName(r.status) << "\n";
  if (r.status == RealizeStatus::kInvalidInput) {
    return os << "error: " << r.error.ToString() << "\n";
  }
  if (!r.certificate.empty()) os << "certificate: " << r.certificate << "\n";
  if (!r.certificate_constraints.empty()) {
    os << "certificate constraints: " << Join(r.certificate_constraints) << "\n";
  }
  if (!r.reason.empty()) os << "reason: " << r.reason << "\n";
  os << "symbolic: " << (r.symbolic ? VerdictName(*r.symbolic) : "not checked")
     << " (cross-check: " << CrossCheckName(r.cross_check) << ")\n";
  if (!r.cross_check_detail.empty()) os << "  " << r.cross_check_detail << "\n";
  os << "positions:\n";
  for (const auto& [id, p] : r.positions) {
    os << "  " << id << " " << FormatPoint(p) << "\n";
  }
  os << "constraints:\n";
  for (const ConstraintReport& c : r.constraints) os << "  " << c << "\n";
  return os;
}

std::string RealizeSummary::BriefReport() const {
  std::ostringstream os;
  os << "starts " << starts_tried << ", solves " << solves << ", iterations "
     << iterations << ", cost " << FormatNumber(initial_cost) << " -> "
     << FormatNumber(final_cost) << ", " << FormatNumber(seconds) << " s";
  if (!linear_solver.empty()) os << ", " << linear_solver;
  os << ", " << residual_blocks << " residual blocks, " << separation_pairs
     << " separation pairs";
  if (!warm_start.empty()) os << "; warm start " << warm_start;
  if (!starts_by_origin.empty()) os << "; tried " << starts_by_origin;
  if (!stopped_by.empty()) os << "; stopped by " << stopped_by;
  if (!termination_message.empty()) os << "; ceres: " << termination_message;
  return os.str();
}

Realization Realize(const Scenario& scenario, const RealizeOptions& options,
                    RealizeSummary* summary) {
  const auto clock_start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start)
        .count();
  };
  RealizeSummary local_summary;
  RealizeSummary& stats = summary != nullptr ? *summary : local_summary;
  stats = RealizeSummary();

  std::string why;
  Model model;
  Error error;
  if (!options.IsValid(&why)) {
    error.location.file = scenario.file;
    error.message = "invalid RealizeOptions: " + why;
  }
  if (!error.message.empty() || !realize_internal::BuildModel(scenario, options, &model, &error)) {
    Realization result = InvalidInput(scenario, options, error);
    stats.seconds = elapsed();
    return result;
  }
  const geometry::ObstacleMap map(model.polygons);
  // The initial guesses as they are: when they pass the re-check there is
  // nothing to solve (and no proof can exist); they are the answer.
  Attempt initial = Score(model.initial, realize_internal::Recheck(
                                             model, map, model.initial, /*details=*/false));
  // (A warm start that does not hold is only the first iterate.)
  if (initial.violated == 0 && (!model.warm || options.hold_warm_start)) {
    if (model.warm) stats.warm_start = "accepted as is";
    Realization result;
    Classify(model, map, std::move(initial), Proof(), stats, &result);
    if (options.symbolic_cross_check) CrossCheckSymbolic(scenario, &result);
    stats.seconds = elapsed();
    return result;
  }
  Proof proof = realize_internal::ProveInfeasible(model, map);

  Search search(model, map, options, &stats);
  Attempt best = search.Run(elapsed, &proof, initial.checks);

  Realization result;
  Classify(model, map, std::move(best), proof, stats, &result);
  if (options.symbolic_cross_check) CrossCheckSymbolic(scenario, &result);
  stats.seconds = elapsed();
  return result;
}

Realization Realize(const Scenario& scenario, const RealizeOptions& options,
                    const Realization& previous, RealizeSummary* summary) {
  RealizeOptions warm = options;
  for (const auto& [id, p] : previous.positions) {
    warm.initial_positions.emplace(id, p);  // Explicit entries win.
  }
  return Realize(scenario, warm, summary);
}

}  // namespace mtmr
