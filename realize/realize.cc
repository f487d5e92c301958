#include "mtmr/realize.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <memory>
#include <set>
#include <sstream>
#include <utility>

#include "geometry/geometry.h"
#include "realize/costs.h"
#include "realize/model.h"

namespace mtmr {

using realize_internal::CheckedConstraint;
using realize_internal::FormatNumber;
using realize_internal::FormatPoint;
using realize_internal::Kind;
using realize_internal::Model;
using realize_internal::TaskConstraint;

namespace {

// One Ceres problem over all robots, reused across phases, pair rounds and
// starts.  The cost functions are owned here, not by the problem.
class Solver {
 public:
  Solver(const Model& model, const geometry::ObstacleMap& map,
         const RealizeOptions& options)
      : model_(model),
        map_(map),
        options_(options),
        problem_(ProblemOptions()) {
    const int n = static_cast<int>(model.ids.size());
    x_.assign(2 * n, 0.0);
    for (int i = 0; i < n; ++i) {
      problem_.AddParameterBlock(&x_[2 * i], 2);
      if (model.workspace) {
        const Workspace& w = *model.workspace;
        const double r = model.radius[i];
        if (w.min.x + r <= w.max.x - r && w.min.y + r <= w.max.y - r) {
          problem_.SetParameterLowerBound(&x_[2 * i], 0, w.min.x + r);
          problem_.SetParameterUpperBound(&x_[2 * i], 0, w.max.x - r);
          problem_.SetParameterLowerBound(&x_[2 * i], 1, w.min.y + r);
          problem_.SetParameterUpperBound(&x_[2 * i], 1, w.max.y - r);
        }
      }
      Add(std::make_unique<realize_internal::MovementCost>(model.start[i],
                                                           &sqrt_weight_),
          {i});
    }
    const double margin = model.solve_margin;
    for (const TaskConstraint& c : model.constraints) {
      switch (c.kind) {
        case Kind::kRange:
        case Kind::kRelayRange: {
          const double m = std::min(margin, 0.5 * c.range);
          if (c.other.is_robot()) {
            Add(std::make_unique<realize_internal::RangeBetweenCost>(c.range, m),
                {c.robot, c.other.robot});
          } else {
            Add(std::make_unique<realize_internal::RangeToPointCost>(
                    c.other.point, c.range, m),
                {c.robot});
          }
          break;
        }
        case Kind::kSight:
        case Kind::kRelaySight:
          if (map.empty()) break;
          if (c.other.is_robot()) {
            Add(std::make_unique<realize_internal::SightBetweenCost>(&map,
                                                                     margin),
                {c.robot, c.other.robot});
          } else {
            Add(std::make_unique<realize_internal::SightToPointCost>(
                    &map, c.other.point, margin),
                {c.robot});
          }
          break;
        case Kind::kCentroid:
        case Kind::kValue: {
          if (c.terms.empty()) break;
          std::vector<double> coefficients;
          std::vector<int> robots;
          for (const auto& [robot, coefficient] : c.terms) {
            robots.push_back(robot);
            coefficients.push_back(coefficient);
          }
          const double tolerance = c.kind == Kind::kCentroid ? c.tolerance : 0.0;
          const double m = std::min(margin, 0.5 * tolerance);
          Add(std::make_unique<realize_internal::LinearCost>(
                  std::move(coefficients), c.constant, tolerance, m),
              robots);
          break;
        }
      }
    }
    if (!map.empty()) {
      for (int i = 0; i < n; ++i) {
        Add(std::make_unique<realize_internal::ClearanceCost>(
                &map, model.radius[i] + margin),
            {i});
      }
    }
  }

  void SetPositions(const std::vector<Vec2>& positions) {
    for (size_t i = 0; i < positions.size(); ++i) {
      Vec2 p = positions[i];
      if (model_.workspace) {  // Ceres needs a feasible start.
        const Workspace& w = *model_.workspace;
        const double r = model_.radius[i];
        if (w.min.x + r <= w.max.x - r && w.min.y + r <= w.max.y - r) {
          p.x = std::clamp(p.x, w.min.x + r, w.max.x - r);
          p.y = std::clamp(p.y, w.min.y + r, w.max.y - r);
        }
      }
      x_[2 * i] = p.x;
      x_[2 * i + 1] = p.y;
    }
  }

  std::vector<Vec2> Positions() const {
    std::vector<Vec2> out(x_.size() / 2);
    for (size_t i = 0; i < out.size(); ++i) out[i] = {x_[2 * i], x_[2 * i + 1]};
    return out;
  }

  // Adds separation residuals for pairs near the current positions; returns
  // how many were new.
  int AddNearPairs(double cutoff) {
    int added = 0;
    for (const auto& [i, j] :
         realize_internal::NearPairs(Positions(), model_.radius, cutoff)) {
      if (!pairs_.insert({i, j}).second) continue;
      Add(std::make_unique<realize_internal::SeparationCost>(
              model_.radius[i] + model_.radius[j] + model_.solve_margin),
          {i, j});
      ++added;
    }
    return added;
  }

  void Solve(double sqrt_weight, bool first_phase, RealizeSummary* summary) {
    sqrt_weight_ = sqrt_weight;
    ceres::Solver::Options options;
    const bool dense =
        static_cast<int>(model_.ids.size()) <= options_.dense_robot_limit;
    options.linear_solver_type =
        dense ? ceres::DENSE_QR : ceres::SPARSE_NORMAL_CHOLESKY;
    // Eigen's sparse Cholesky: CHOLMOD's OpenMP BLAS threads cost more than
    // they gain on these small blocks (docs/realize.md, "Performance").
    options.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
    options.max_num_iterations =
        first_phase ? options_.movement_iterations : options_.max_iterations;
    options.function_tolerance = first_phase ? 1e-6 : 1e-14;
    options.gradient_tolerance = 1e-16;
    options.parameter_tolerance = first_phase ? 1e-10 : 1e-14;
    options.num_threads = options_.num_threads;
    options.logging_type = ceres::SILENT;
    options.minimizer_progress_to_stdout = false;
    ceres::Solver::Summary ceres_summary;
    ceres::Solve(options, &problem_, &ceres_summary);
    if (summary->solves == 0) summary->initial_cost = ceres_summary.initial_cost;
    ++summary->solves;
    summary->iterations += static_cast<int>(ceres_summary.iterations.size());
    summary->final_cost = ceres_summary.final_cost;
    summary->termination_message = ceres_summary.message;
    summary->linear_solver = dense ? "DENSE_QR" : "SPARSE_NORMAL_CHOLESKY";
    summary->residual_blocks = problem_.NumResidualBlocks();
    summary->separation_pairs = static_cast<int>(pairs_.size());
  }

 private:
  static ceres::Problem::Options ProblemOptions() {
    ceres::Problem::Options options;
    options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    return options;
  }

  void Add(std::unique_ptr<ceres::CostFunction> cost,
           const std::vector<int>& robots) {
    std::vector<double*> blocks;
    blocks.reserve(robots.size());
    for (int robot : robots) blocks.push_back(&x_[2 * robot]);
    problem_.AddResidualBlock(cost.get(), nullptr, blocks);
    costs_.push_back(std::move(cost));
  }

  const Model& model_;
  const geometry::ObstacleMap& map_;
  const RealizeOptions& options_;
  std::vector<double> x_;
  double sqrt_weight_ = 0.0;
  std::vector<std::unique_ptr<ceres::CostFunction>> costs_;
  std::set<std::pair<int, int>> pairs_;
  ceres::Problem problem_;  // Declared last: destroyed before costs_.
};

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
  if (max_starts < 1) return fail("max_starts must be >= 1");
  if (max_iterations < 1) return fail("max_iterations must be >= 1");
  if (movement_iterations < 1) return fail("movement_iterations must be >= 1");
  if (!(separation_cutoff < 0.0 || std::isfinite(separation_cutoff))) {
    return fail("separation_cutoff must be finite (or negative for automatic)");
  }
  if (max_pair_rounds < 1) return fail("max_pair_rounds must be >= 1");
  if (dense_robot_limit < 0) return fail("dense_robot_limit must be >= 0");
  if (num_threads < 1) return fail("num_threads must be >= 1");
  if (!(max_seconds > 0.0)) return fail("max_seconds must be > 0");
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
    case RealizeStatus::kInfeasible: return "infeasible";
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
         a.reason == b.reason && a.symbolic == b.symbolic &&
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
  if (!termination_message.empty()) os << "; ceres: " << termination_message;
  return os.str();
}

Realization Realize(const Scenario& scenario, const RealizeOptions& options,
                    RealizeSummary* summary) {
  const auto clock_start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                         clock_start)
        .count();
  };
  RealizeSummary local_summary;
  RealizeSummary& stats = summary != nullptr ? *summary : local_summary;
  stats = RealizeSummary();

  Realization result;
  auto invalid = [&](const Error& error) {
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
    stats.seconds = elapsed();
    return result;
  };
  std::string why;
  if (!options.IsValid(&why)) {
    Error error;
    error.location.file = scenario.file;
    error.message = "invalid RealizeOptions: " + why;
    return invalid(error);
  }
  Model model;
  Error error;
  if (!realize_internal::BuildModel(scenario, options, &model, &error)) {
    return invalid(error);
  }
  const geometry::ObstacleMap map(model.polygons);
  const std::string proof = realize_internal::ProveInfeasible(model, map);
  const int n = static_cast<int>(model.ids.size());

  const double cutoff = options.separation_cutoff >= 0.0
                            ? options.separation_cutoff
                            : std::max(4.0 * model.max_radius, 0.02 * model.extent);
  Solver solver(model, map, options);
  const int max_starts = proof.empty() ? options.max_starts : 1;
  std::vector<std::vector<Vec2>> seeds(n);  // Computed on the first failure.
  bool seeds_ready = false;
  std::vector<Vec2> guess = model.initial;
  Attempt best;
  bool have_best = false;
  for (int start = 0; start < max_starts; ++start) {
    ++stats.starts_tried;
    solver.SetPositions(guess);
    if (n > 0) {
      for (int round = 0; round < options.max_pair_rounds; ++round) {
        const int added = solver.AddNearPairs(cutoff);
        if (round > 0 && added == 0) break;
        if (round == 0 && options.movement_weight > 0.0) {
          solver.Solve(std::sqrt(options.movement_weight), true, &stats);
        }
        solver.Solve(0.0, false, &stats);
      }
      solver.AddNearPairs(cutoff);  // Leave the pair set complete for reuse.
    }
    std::vector<Vec2> positions = solver.Positions();
    Attempt attempt =
        Score(positions, realize_internal::Recheck(model, map, positions));
    if (!have_best || Better(attempt, best)) {
      best = std::move(attempt);
      have_best = true;
    }
    if (best.violated == 0 || start + 1 >= max_starts ||
        elapsed() > options.max_seconds) {
      break;
    }
    // Next start: the best positions so far, with every robot of a violated
    // constraint that watches a fixed point moved to a seed that sees it.
    if (!seeds_ready) {
      seeds_ready = true;
      for (int i = 0; i < n; ++i) {
        for (const TaskConstraint& c : model.constraints) {
          if (c.robot != i || c.other.is_robot() ||
              (c.kind != Kind::kSight && c.kind != Kind::kRelaySight)) {
            continue;
          }
          const double clearance = model.radius[i] + model.solve_margin;
          seeds[i] = map.SeedsSeeing(c.other.point, c.range, clearance,
                                     model.start[i], options.max_starts - 1,
                                     model.bounds_min, model.bounds_max);
          // The obstacle-free disk of radius sd(q) around q sees q; its point
          // nearest the start with room for the robot is a valid viewpoint
          // even where the sampled seeds miss a small room.
          const double sd = map.SignedDistance(c.other.point, nullptr, nullptr);
          const double reach = std::min(c.range, sd - clearance);
          if (reach >= 0.0 &&
              static_cast<int>(seeds[i].size()) < options.max_starts - 1) {
            const Vec2 away = model.start[i] - c.other.point;
            const double norm = Norm(away);
            seeds[i].push_back(norm > reach
                                   ? c.other.point + (reach / norm) * away
                                   : model.start[i]);
          }
          break;
        }
      }
    }
    guess = best.positions;
    bool moved = false;
    std::vector<bool> reseed(n, false);
    for (const CheckedConstraint& c : best.checks) {
      if (c.report.satisfied) continue;
      for (int robot : c.robots) {
        if (robot >= 0) reseed[robot] = true;
      }
    }
    for (int i = 0; i < n; ++i) {
      if (reseed[i] && start < static_cast<int>(seeds[i].size())) {
        guess[i] = seeds[i][start];
        moved = true;
      }
    }
    if (!moved) break;
  }

  for (int i = 0; i < n; ++i) result.positions[model.ids[i]] = best.positions[i];
  for (CheckedConstraint& c : best.checks) {
    result.constraints.push_back(std::move(c.report));
  }
  const std::vector<std::string> violated = result.ViolatedConstraints();
  if (violated.empty()) {
    result.status = RealizeStatus::kRealized;
  } else if (!proof.empty()) {
    result.status = RealizeStatus::kProvenInfeasible;
    result.reason = proof;
  } else {
    result.status = RealizeStatus::kInfeasible;
    result.reason = "no positions found after " +
                    std::to_string(stats.starts_tried) +
                    (stats.starts_tried == 1 ? " start" : " starts") +
                    "; still violated: " + Join(violated);
  }

  if (options.symbolic_cross_check) {
    const CheckResult check = Check(scenario, CheckOptions{});
    if (check.verdict != Verdict::kLimitReached) {
      result.symbolic = check.verdict;
      const bool compatible = check.compatible();
      const std::string tasks = Join(check.conflicting_tasks);
      if (compatible && result.realized()) {
        result.cross_check = CrossCheck::kCompatibleRealized;
        result.cross_check_detail = "symbolically compatible and realized";
      } else if (compatible) {
        result.cross_check = CrossCheck::kEnvironmentBlocks;
        result.cross_check_detail =
            "symbolically compatible but not realized: the environment blocks " +
            Join(violated);
      } else if (result.realized()) {
        result.cross_check = CrossCheck::kSlackSynergy;
        result.cross_check_detail =
            "symbolically incompatible (tasks " + tasks +
            ") yet realized: the tasks' slack (ranges, tolerances) allows a "
            "synergy the generic symbolic model cannot see";
      } else {
        result.cross_check = CrossCheck::kIncompatibleNotRealized;
        result.cross_check_detail =
            "symbolically incompatible (tasks " + tasks + ") and not realized";
      }
    } else {
      result.cross_check_detail = "the symbolic check reached a limit";
    }
  }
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
