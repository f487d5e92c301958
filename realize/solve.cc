#include "realize/solve.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numeric>

namespace mtmr {
namespace realize_internal {

Solver::Solver(const Model& model, const geometry::ObstacleMap& map,
               const RealizeOptions& options, Part part)
    : model_(model), map_(map), options_(options), problem_(ProblemOptions()) {
  const int n = static_cast<int>(model.ids.size());
  x_.assign(2 * n, 0.0);
  anchors_ = model.start;  // Never resized: the movement costs point into it.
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
    Add(std::make_unique<MovementCost>(&anchors_[i], &sqrt_weight_), {i}, nullptr);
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

void Solver::SetAnchors(const std::vector<Vec2>& anchors) {
  assert(anchors.size() == anchors_.size());
  std::copy(anchors.begin(), anchors.end(), anchors_.begin());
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

void Solver::HoldRobots(const std::vector<bool>& free) {
  assert(free.empty() || free.size() == x_.size() / 2);
  for (size_t i = 0; i < x_.size() / 2; ++i) {
    if (free.empty() || free[i]) {
      problem_.SetParameterBlockVariable(&x_[2 * i]);
    } else {
      problem_.SetParameterBlockConstant(&x_[2 * i]);
    }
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

// f(x) = 1/2 sum_k max(0, |w_k(x)| - r_k)^2 over the rows, w_k = d_k + sum_i
// c_ki x_i, with its gradient and (optionally) its exact Hessian: per
// violated row, c c^T (x) (u u^T + (e / |w|)(I - u u^T)), u = w / |w|, e the
// violation (the Gauss-Newton matrix of the scalar hinge lacks the second
// term, which is why Gauss-Newton creeps on large violations).
double ViolationCost(const std::vector<ConvexRow>& rows, const Eigen::VectorXd& x,
                     Eigen::VectorXd* gradient, Eigen::MatrixXd* hessian) {
  double f = 0.0;
  if (gradient != nullptr) gradient->setZero(x.size());
  if (hessian != nullptr) hessian->setZero(x.size(), x.size());
  for (const ConvexRow& row : rows) {
    Vec2 w = row.constant;
    for (const auto& [i, c] : row.terms) w = w + c * Vec2{x[2 * i], x[2 * i + 1]};
    const double norm = Norm(w);
    const double e = norm - row.radius;
    if (!(e > 0.0) || !(norm > 0.0)) continue;
    f += 0.5 * e * e;
    const Eigen::Vector2d u(w.x / norm, w.y / norm);
    if (gradient != nullptr) {
      for (const auto& [i, c] : row.terms) gradient->segment<2>(2 * i) += (e * c) * u;
    }
    if (hessian != nullptr) {
      const Eigen::Matrix2d uu = u * u.transpose();
      const Eigen::Matrix2d m = uu + (e / norm) * (Eigen::Matrix2d::Identity() - uu);
      for (const auto& [i, ci] : row.terms) {
        for (const auto& [j, cj] : row.terms) hessian->block<2, 2>(2 * i, 2 * j) += (ci * cj) * m;
      }
    }
  }
  return f;
}

// Minimises ViolationCost over the box lo <= x <= hi by projected Newton
// steps (Bertsekas): coordinates at a bound whose gradient pushes outwards
// are held, the Newton system is solved on the others, and the step is
// projected onto the box with an Armijo backtracking along the projection
// arc.  The exact Hessian and the proper handling of active bounds matter
// here: at the minimiser of an infeasible convex part robots often sit on
// the workspace's walls, where Ceres' projected trust-region steps stall.
// Calls `done` after each iteration (true: stop).  Dense: for small teams.
void MinimizeViolationInBox(const std::vector<ConvexRow>& rows, const Eigen::VectorXd& lo,
                            const Eigen::VectorXd& hi, int max_iterations, Eigen::VectorXd* x,
                            const std::function<bool(const Eigen::VectorXd&)>& done) {
  const Eigen::Index m = x->size();
  Eigen::VectorXd g, trial;
  Eigen::MatrixXd h;
  double f = ViolationCost(rows, *x, &g, &h);
  // Below kNoProof the certificate's gap (2 f at a minimiser) is far under
  // the verifier's rounding guard (1e-12 of the terms' size) unless every
  // row and position is tiny; stopping only forgoes a proof, never makes one.
  constexpr double kNoProof = 1e-20;
  for (int iteration = 0; iteration < max_iterations && f > kNoProof; ++iteration) {
    // Coordinates held at their bounds (with a small band, so that a
    // coordinate next to its bound does not cut every step short).
    std::vector<Eigen::Index> free;
    for (Eigen::Index k = 0; k < m; ++k) {
      const double band = 1e-9 * std::max(1.0, std::abs((*x)[k]));
      const bool at_lo = (*x)[k] <= lo[k] + band && g[k] > 0.0;
      const bool at_hi = (*x)[k] >= hi[k] - band && g[k] < 0.0;
      if (!at_lo && !at_hi) free.push_back(k);
    }
    if (free.empty()) break;
    const Eigen::Index nf = static_cast<Eigen::Index>(free.size());
    Eigen::MatrixXd hf(nf, nf);
    Eigen::VectorXd gf(nf);
    double diagonal = 0.0;
    for (Eigen::Index a = 0; a < nf; ++a) {
      gf[a] = g[free[a]];
      for (Eigen::Index b = 0; b < nf; ++b) hf(a, b) = h(free[a], free[b]);
      diagonal = std::max(diagonal, hf(a, a));
    }
    if (gf.lpNorm<Eigen::Infinity>() <= 1e-15 * std::max(1.0, f)) break;
    // A robot in no violated row has a zero block: regularise (the step is
    // then 0 there, as its gradient is).
    hf.diagonal().array() += 1e-10 * std::max(1.0, diagonal);
    const Eigen::VectorXd df = hf.ldlt().solve(-gf);
    Eigen::VectorXd d = Eigen::VectorXd::Zero(m);
    for (Eigen::Index a = 0; a < nf; ++a) d[free[a]] = df[a];
    if (!d.allFinite()) break;
    // If the Newton direction is not a descent direction (numerically),
    // fall back to the negative gradient on the free coordinates.
    if (!(g.dot(d) < 0.0)) {
      d.setZero();
      for (Eigen::Index a = 0; a < nf; ++a) d[free[a]] = -gf[a];
    }
    bool moved = false;
    for (double t = 1.0; t > 1e-12; t *= 0.5) {
      trial = (*x + t * d).cwiseMax(lo).cwiseMin(hi);
      const double ft = ViolationCost(rows, trial, nullptr, nullptr);
      if (ft <= f + 1e-4 * g.dot(trial - *x)) {
        moved = ft < f;
        *x = trial;
        break;
      }
    }
    if (!moved) break;
    f = ViolationCost(rows, *x, &g, &h);
    if (done(*x)) break;
  }
}

// The re-check's workspace box of every coordinate (each robot's radius less
// `slack` from the sides; unbounded without a workspace or when it does not
// fit) and `start` projected into it.
void WorkspaceBox(const Model& model, const std::vector<Vec2>& start, double slack,
                  Eigen::VectorXd* lo, Eigen::VectorXd* hi, Eigen::VectorXd* x) {
  const int n = static_cast<int>(model.ids.size());
  *lo = Eigen::VectorXd::Constant(2 * n, -std::numeric_limits<double>::infinity());
  *hi = Eigen::VectorXd::Constant(2 * n, std::numeric_limits<double>::infinity());
  x->resize(2 * n);
  for (int i = 0; i < n; ++i) {
    (*x)[2 * i] = start[i].x;
    (*x)[2 * i + 1] = start[i].y;
    if (!model.workspace) continue;
    const double r = model.radius[i] - slack;
    const Workspace& w = *model.workspace;
    if (w.min.x + r <= w.max.x - r && w.min.y + r <= w.max.y - r) {
      lo->segment<2>(2 * i) << w.min.x + r, w.min.y + r;
      hi->segment<2>(2 * i) << w.max.x - r, w.max.y - r;
    }
  }
  *x = x->cwiseMax(*lo).cwiseMin(*hi);
}

}  // namespace

std::vector<Vec2> MinimizeConvexViolation(const Model& model, const std::vector<ConvexRow>& rows,
                                          double margin, const std::vector<Vec2>& start) {
  std::vector<ConvexRow> shrunk = rows;
  for (ConvexRow& row : shrunk) row.radius -= std::min(margin, 0.5 * row.radius);
  Eigen::VectorXd lo, hi, x;
  WorkspaceBox(model, start, 0.0, &lo, &hi, &x);
  MinimizeViolationInBox(shrunk, lo, hi, 200, &x, [](const Eigen::VectorXd&) { return false; });
  return PositionsOf(std::vector<double>(x.data(), x.data() + x.size()));
}

FarkasCertificate SearchFarkas(const Model& model, const std::vector<ConvexRow>& rows,
                               const std::vector<Vec2>& start,
                               const std::function<bool(const FarkasCertificate&)>& accept) {
  const int n = static_cast<int>(model.ids.size());
  if (n <= kDenseFarkasRobots) {
    Eigen::VectorXd lo, hi, x;
    WorkspaceBox(model, start, model.feasibility_tolerance, &lo, &hi, &x);
    auto positions = [n](const Eigen::VectorXd& v) {
      std::vector<Vec2> out(n);
      for (int i = 0; i < n; ++i) out[i] = {v[2 * i], v[2 * i + 1]};
      return out;
    };
    FarkasCertificate certificate = CertificateAt(rows, positions(x));
    if (accept(certificate)) return certificate;
    MinimizeViolationInBox(rows, lo, hi, 200, &x, [&](const Eigen::VectorXd& v) {
      certificate = CertificateAt(rows, positions(v));
      return accept(certificate);
    });
    return CertificateAt(rows, positions(x));
  }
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
