#include "realize/solve.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mtmr {
namespace realize_internal {

Solver::Solver(const Model& model, const geometry::ObstacleMap& map,
               const RealizeOptions& options, Part part)
    : model_(model), map_(map), options_(options), problem_(ProblemOptions()) {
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
    Add(std::make_unique<MovementCost>(model.start[i], &sqrt_weight_), {i}, nullptr);
  }
  AddConstraints(part);
}

void Solver::AddConstraints(Part part) {
  const double margin = model_.solve_margin;
  for (const TaskConstraint& c : model_.constraints) {
    switch (c.kind) {
      case Kind::kRange:
      case Kind::kRelayRange: {
        const double m = std::min(margin, 0.5 * c.range);
        if (c.other.is_robot()) {
          auto cost = std::make_unique<RangeBetweenCost>(c.range, m);
          Shifted* s = cost.get();
          Add(std::move(cost), {c.robot, c.other.robot}, s);
        } else {
          auto cost = std::make_unique<RangeToPointCost>(c.other.point, c.range, m);
          Shifted* s = cost.get();
          Add(std::move(cost), {c.robot}, s);
        }
        break;
      }
      case Kind::kSight:
      case Kind::kRelaySight:
        if (part == Part::kConvex || map_.empty()) break;
        if (c.other.is_robot()) {
          auto cost = std::make_unique<SightBetweenCost>(&map_, margin);
          Shifted* s = cost.get();
          Add(std::move(cost), {c.robot, c.other.robot}, s);
        } else {
          auto cost = std::make_unique<SightToPointCost>(&map_, c.other.point, margin);
          Shifted* s = cost.get();
          Add(std::move(cost), {c.robot}, s);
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
        auto cost = std::make_unique<LinearCost>(std::move(coefficients), c.constant,
                                                 tolerance, m);
        Shifted* s = cost.get();
        Add(std::move(cost), robots, s);
        break;
      }
    }
  }
  if (part == Part::kAll && !map_.empty()) {
    for (int i = 0; i < static_cast<int>(model_.ids.size()); ++i) {
      auto cost = std::make_unique<ClearanceCost>(&map_, model_.radius[i] + margin);
      Shifted* s = cost.get();
      Add(std::move(cost), {i}, s);
    }
  }
}

void Solver::SetPositions(const std::vector<Vec2>& positions) {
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

std::vector<Vec2> Solver::Positions() const {
  std::vector<Vec2> out(x_.size() / 2);
  for (size_t i = 0; i < out.size(); ++i) out[i] = {x_[2 * i], x_[2 * i + 1]};
  return out;
}

int Solver::AddNearPairs(double cutoff) {
  int added = 0;
  for (const auto& [i, j] : NearPairs(Positions(), model_.radius, cutoff)) {
    if (!pairs_.insert({i, j}).second) continue;
    auto cost = std::make_unique<SeparationCost>(model_.radius[i] + model_.radius[j] +
                                                 model_.solve_margin);
    Shifted* s = cost.get();
    Add(std::move(cost), {i, j}, s);
    ++added;
  }
  return added;
}

void Solver::Solve(double sqrt_weight, bool first_phase, RealizeSummary* summary,
                   int max_iterations) {
  sqrt_weight_ = sqrt_weight;
  ceres::Solver::Options options;
  const bool dense = static_cast<int>(model_.ids.size()) <= options_.dense_robot_limit;
  options.linear_solver_type = dense ? ceres::DENSE_NORMAL_CHOLESKY : ceres::SPARSE_NORMAL_CHOLESKY;
  // Eigen's sparse Cholesky: CHOLMOD's OpenMP BLAS threads cost more than
  // they gain on these small blocks (docs/realize.md, "Performance").
  options.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
  options.max_num_iterations =
      first_phase ? options_.movement_iterations : options_.max_iterations;
  if (max_iterations > 0) {
    options.max_num_iterations = std::min(options.max_num_iterations, max_iterations);
  }
  options.function_tolerance = first_phase ? 1e-6 : 1e-9;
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
  summary->linear_solver = dense ? "DENSE_NORMAL_CHOLESKY" : "SPARSE_NORMAL_CHOLESKY";
  summary->residual_blocks = problem_.NumResidualBlocks();
  summary->separation_pairs = static_cast<int>(pairs_.size());
}

void Solver::UpdateShifts() {
  for (Block& b : blocks_) b.shifted->UpdateShift(b.parameters.data());
}

double Solver::Excess() const {
  double total = 0.0;
  for (const Block& b : blocks_) total += b.shifted->Excess(b.parameters.data());
  return total;
}

std::vector<double> Solver::SideExcess() const {
  std::vector<double> out;
  for (size_t k = first_side_block_; k < blocks_.size() && !side_blocks_.empty(); ++k) {
    out.push_back(blocks_[k].shifted->Excess(blocks_[k].parameters.data()));
  }
  return out;
}

void Solver::ResetShifts() {
  for (Block& b : blocks_) b.shifted->ResetShift();
}

ceres::Problem::Options Solver::ProblemOptions() {
  ceres::Problem::Options options;
  options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  options.enable_fast_removal = true;
  return options;
}

ceres::ResidualBlockId Solver::Add(std::unique_ptr<ceres::CostFunction> cost,
                                   const std::vector<int>& robots, Shifted* shifted) {
  std::vector<double*> parameters;
  parameters.reserve(robots.size());
  for (int robot : robots) parameters.push_back(&x_[2 * robot]);
  const ceres::ResidualBlockId id = problem_.AddResidualBlock(cost.get(), nullptr, parameters);
  if (shifted != nullptr) {
    blocks_.push_back({shifted, std::vector<const double*>(parameters.begin(), parameters.end())});
  }
  costs_.push_back(std::move(cost));
  return id;
}

void Solver::AddSide(const std::vector<std::pair<int, Vec2>>& terms, double bound) {
  if (side_blocks_.empty()) first_side_block_ = blocks_.size();
  std::vector<Vec2> weights;
  std::vector<int> robots;
  for (const auto& [robot, w] : terms) {
    robots.push_back(robot);
    weights.push_back(w);
  }
  auto cost = std::make_unique<SideCost>(std::move(weights), bound, model_.solve_margin);
  Shifted* s = cost.get();
  side_blocks_.push_back(Add(std::move(cost), robots, s));
}

void Solver::ClearSides() {
  if (side_blocks_.empty()) return;
  for (ceres::ResidualBlockId id : side_blocks_) problem_.RemoveResidualBlock(id);
  // The sides were added last: drop their blocks and cost functions.
  const size_t count = side_blocks_.size();
  blocks_.resize(first_side_block_);
  costs_.resize(costs_.size() - count);
  side_blocks_.clear();
}

std::vector<std::pair<int, int>> NearPairs(const std::vector<Vec2>& positions,
                                           const std::vector<double>& radius,
                                           double cutoff) {
  const int n = static_cast<int>(positions.size());
  std::vector<std::pair<int, int>> pairs;
  if (n < 2) return pairs;
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    if (positions[a].x != positions[b].x) return positions[a].x < positions[b].x;
    return a < b;
  });
  const double max_radius = *std::max_element(radius.begin(), radius.end());
  for (int k = 0; k < n; ++k) {
    const int i = order[k];
    for (int l = k + 1; l < n; ++l) {
      const int j = order[l];
      if (positions[j].x - positions[i].x >= radius[i] + max_radius + cutoff) break;
      const double need = radius[i] + radius[j];
      if (need <= 0.0) continue;  // Point robots never collide.
      if (Norm(positions[i] - positions[j]) < need + cutoff) {
        pairs.push_back({std::min(i, j), std::max(i, j)});
      }
    }
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

FarkasCertificate CertificateAt(const std::vector<ConvexRow>& rows,
                                const std::vector<Vec2>& positions) {
  FarkasCertificate certificate;
  for (size_t k = 0; k < rows.size(); ++k) {
    Vec2 value = rows[k].constant;
    for (const auto& [robot, c] : rows[k].terms) value = value + c * positions[robot];
    const double norm = Norm(value);
    const double violation = norm - rows[k].radius;
    if (violation > 0.0 && norm > 0.0) {
      certificate.terms.push_back({static_cast<int>(k), violation, (1.0 / norm) * value});
    }
  }
  return certificate;
}

namespace {

std::vector<Vec2> PositionsOf(const std::vector<double>& x) {
  std::vector<Vec2> out(x.size() / 2);
  for (size_t i = 0; i < out.size(); ++i) out[i] = {x[2 * i], x[2 * i + 1]};
  return out;
}

}  // namespace

FarkasCertificate SearchFarkas(const Model& model, const std::vector<ConvexRow>& rows,
                               const std::vector<Vec2>& start,
                               const std::function<bool(const FarkasCertificate&)>& accept) {
  const int n = static_cast<int>(model.ids.size());
  std::vector<double> x(2 * n);
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  std::vector<std::unique_ptr<LinearCost>> costs;
  for (int i = 0; i < n; ++i) {
    x[2 * i] = start[i].x;
    x[2 * i + 1] = start[i].y;
    problem.AddParameterBlock(&x[2 * i], 2);
    if (model.workspace) {
      const double r = model.radius[i] - model.feasibility_tolerance;
      const Workspace& w = *model.workspace;
      if (w.min.x + r <= w.max.x - r && w.min.y + r <= w.max.y - r) {
        for (int axis = 0; axis < 2; ++axis) {
          const double lo = (axis == 0 ? w.min.x : w.min.y) + r;
          const double hi = (axis == 0 ? w.max.x : w.max.y) - r;
          x[2 * i + axis] = std::clamp(x[2 * i + axis], lo, hi);
          problem.SetParameterLowerBound(&x[2 * i], axis, lo);
          problem.SetParameterUpperBound(&x[2 * i], axis, hi);
        }
      }
    }
  }
  for (const ConvexRow& row : rows) {
    std::vector<double> coefficients;
    std::vector<double*> blocks;
    for (const auto& [robot, c] : row.terms) {
      coefficients.push_back(c);
      blocks.push_back(&x[2 * robot]);
    }
    // A hinge even for radius 0 (tiny positive: LinearCost's equality form
    // would square the two components instead; the minimiser is the same).
    costs.push_back(std::make_unique<LinearCost>(
        std::move(coefficients), row.constant,
        std::max(row.radius, std::numeric_limits<double>::min()), 0.0));
    problem.AddResidualBlock(costs.back().get(), nullptr, blocks);
  }
  FarkasCertificate certificate = CertificateAt(rows, PositionsOf(x));
  if (accept(certificate)) return certificate;
  ceres::Solver::Options options;
  options.linear_solver_type =
      n <= 64 ? ceres::DENSE_NORMAL_CHOLESKY : ceres::SPARSE_NORMAL_CHOLESKY;
  options.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
  options.function_tolerance = 1e-16;
  options.gradient_tolerance = 1e-20;
  options.parameter_tolerance = 1e-16;
  options.logging_type = ceres::SILENT;
  for (int iterations : {5, 10, 20, 40, 80}) {  // 155 in all
    options.max_num_iterations = iterations;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    certificate = CertificateAt(rows, PositionsOf(x));
    if (accept(certificate) || summary.termination_type == ceres::CONVERGENCE) break;
  }
  return certificate;
}

}  // namespace realize_internal
}  // namespace mtmr
