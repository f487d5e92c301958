// Internal to realize/: Ceres cost functions with analytic Jacobians.  Every
// inequality g(p) <= 0 is a hinge residual max(0, g(p) + margin), so that a
// zero residual leaves `margin` of slack; no loss functions.
#ifndef MTMR_REALIZE_COSTS_H_
#define MTMR_REALIZE_COSTS_H_

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "geometry/geometry.h"
#include "mtmr/vec2.h"

namespace mtmr {
namespace realize_internal {

inline void SetJacobian(double** jacobians, int block, Vec2 row0) {
  if (jacobians != nullptr && jacobians[block] != nullptr) {
    jacobians[block][0] = row0.x;
    jacobians[block][1] = row0.y;
  }
}

inline Vec2 ToVec2(const double* p) { return {p[0], p[1]}; }

// The augmented-Lagrangian part of a constraint residual (realize/solve.cc).
// A hinge max(0, g + margin) becomes max(0, g + margin + shift); after a solve
// UpdateShift sets shift <- max(0, shift + g + margin), the multiplier update
// of the augmented Lagrangian with penalty 1 (shift = multiplier / penalty),
// so a constraint the least-squares compromise leaves violated is pushed
// harder on the next solve until it holds.  Equalities shift by a vector.
class Shifted {
 public:
  virtual ~Shifted() = default;
  virtual void UpdateShift(double const* const* parameters) = 0;
  virtual void ResetShift() = 0;
  // How far the constraint is from holding with its margin (no shift), in
  // metres; 0 when it holds.
  virtual double Excess(double const* const* parameters) const = 0;
};

// A scalar hinge with its shift; Gap() is g + margin.
class ScalarShifted : public Shifted {
 public:
  void UpdateShift(double const* const* parameters) override {
    shift_ = std::max(0.0, shift_ + Gap(parameters));
  }
  void ResetShift() override { shift_ = 0.0; }
  double Excess(double const* const* parameters) const override {
    return std::max(0.0, Gap(parameters));
  }

 protected:
  virtual double Gap(double const* const* parameters) const = 0;
  double shift_ = 0.0;
};

// sqrt(weight) * (p - anchor), the anchor being the start (the movement
// term) or, while a warm start is repaired, the guess (Solver::SetAnchors);
// both are read through pointers so that one problem serves every phase
// (weight > 0, then 0).
class MovementCost : public ceres::SizedCostFunction<2, 2> {
 public:
  MovementCost(const Vec2* anchor, const double* sqrt_weight)
      : anchor_(anchor), sqrt_weight_(sqrt_weight) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double w = *sqrt_weight_;
    residuals[0] = w * (parameters[0][0] - anchor_->x);
    residuals[1] = w * (parameters[0][1] - anchor_->y);
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      jacobians[0][0] = w;
      jacobians[0][1] = 0.0;
      jacobians[0][2] = 0.0;
      jacobians[0][3] = w;
    }
    return true;
  }

 private:
  const Vec2* anchor_;
  const double* sqrt_weight_;
};

// Hinge on |p - q| - range: one robot and a fixed point.
class RangeToPointCost : public ceres::SizedCostFunction<1, 2>,
                         public ScalarShifted {
 public:
  RangeToPointCost(Vec2 point, double range, double margin)
      : point_(point), range_(range), margin_(margin) {}
  double Gap(double const* const* parameters) const override {
    return Norm(ToVec2(parameters[0]) - point_) - range_ + margin_;
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Vec2 d = ToVec2(parameters[0]) - point_;
    const double norm = Norm(d);
    const double g = norm - range_ + margin_ + shift_;
    residuals[0] = g > 0.0 ? g : 0.0;
    Vec2 grad;
    if (g > 0.0 && norm > 0.0) grad = (1.0 / norm) * d;
    SetJacobian(jacobians, 0, grad);
    return true;
  }

 private:
  Vec2 point_;
  double range_;
  double margin_;
};

// Hinge on |p - q| - range: two robots.
class RangeBetweenCost : public ceres::SizedCostFunction<1, 2, 2>,
                         public ScalarShifted {
 public:
  RangeBetweenCost(double range, double margin)
      : range_(range), margin_(margin) {}
  double Gap(double const* const* parameters) const override {
    return Norm(ToVec2(parameters[0]) - ToVec2(parameters[1])) - range_ +
           margin_;
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Vec2 d = ToVec2(parameters[0]) - ToVec2(parameters[1]);
    const double norm = Norm(d);
    const double g = norm - range_ + margin_ + shift_;
    residuals[0] = g > 0.0 ? g : 0.0;
    Vec2 grad;
    if (g > 0.0 && norm > 0.0) grad = (1.0 / norm) * d;
    SetJacobian(jacobians, 0, grad);
    SetJacobian(jacobians, 1, -1.0 * grad);
    return true;
  }

 private:
  double range_;
  double margin_;
};

// Separation: hinge on need - |p_i - p_j|.
class SeparationCost : public ceres::SizedCostFunction<1, 2, 2>,
                       public ScalarShifted {
 public:
  explicit SeparationCost(double need) : need_(need) {}
  double Gap(double const* const* parameters) const override {
    return need_ - Norm(ToVec2(parameters[0]) - ToVec2(parameters[1]));
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Vec2 d = ToVec2(parameters[0]) - ToVec2(parameters[1]);
    const double norm = Norm(d);
    const double g = need_ - norm + shift_;
    residuals[0] = g > 0.0 ? g : 0.0;
    Vec2 grad;  // d(g)/d(p_i)
    if (g > 0.0) grad = norm > 0.0 ? (-1.0 / norm) * d : Vec2{-1.0, 0.0};
    SetJacobian(jacobians, 0, grad);
    SetJacobian(jacobians, 1, -1.0 * grad);
    return true;
  }

 private:
  double need_;
};

// Clearance: hinge on radius + margin - SignedDistance(p).  SignedDistance
// is 1-Lipschitz, so while p stays within sd(c) - need of the last queried
// point c the hinge is exactly zero and the query is skipped.  (The cache is
// per residual block; Ceres never evaluates one block concurrently.)
class ClearanceCost : public ceres::SizedCostFunction<1, 2>,
                      public ScalarShifted {
 public:
  ClearanceCost(const geometry::ObstacleMap* map, double need)
      : map_(map), need_(need) {}
  double Gap(double const* const* parameters) const override {
    return need_ - map_->SignedDistance(ToVec2(parameters[0]), nullptr, nullptr);
  }
  void UpdateShift(double const* const* parameters) override {
    ScalarShifted::UpdateShift(parameters);
    have_cache_ = false;
  }
  void ResetShift() override {
    ScalarShifted::ResetShift();
    have_cache_ = false;
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Vec2 p = ToVec2(parameters[0]);
    if (have_cache_ && Norm(p - cached_point_) < cached_slack_) {
      residuals[0] = 0.0;
      SetJacobian(jacobians, 0, Vec2{});
      return true;
    }
    Vec2 gradient;
    const double sd = map_->SignedDistance(p, &gradient, nullptr);
    const double g = need_ + shift_ - sd;
    have_cache_ = true;
    cached_point_ = p;
    cached_slack_ = -g;
    residuals[0] = g > 0.0 ? g : 0.0;
    SetJacobian(jacobians, 0, g > 0.0 ? -1.0 * gradient : Vec2{});
    return true;
  }

 private:
  const geometry::ObstacleMap* map_;
  double need_;
  mutable bool have_cache_ = false;
  mutable Vec2 cached_point_;
  mutable double cached_slack_ = 0.0;
};

// A sight line's measure is 0 once clear, so it has no signed gap: its shift
// grows by the violation (+ margin) while blocked and halves once clear.
class SightShifted : public Shifted {
 public:
  void UpdateShift(double const* const* parameters) override {
    const double v = Violation(parameters);
    shift_ = v > 0.0 ? shift_ + v + margin() : 0.5 * shift_;
  }
  void ResetShift() override { shift_ = 0.0; }
  double Excess(double const* const* parameters) const override {
    return std::max(0.0, Violation(parameters));
  }

 protected:
  virtual double Violation(double const* const* parameters) const = 0;
  virtual double margin() const = 0;
  double shift_ = 0.0;
};

// Sight: SightViolation(a, b) + margin while blocked, 0 once clear.  The
// jump by `margin` makes a Gauss-Newton step overshoot the grazing position
// by about margin, so the exact re-check sees a clear line.
class SightToPointCost : public ceres::SizedCostFunction<1, 2>,
                         public SightShifted {
 public:
  SightToPointCost(const geometry::ObstacleMap* map, Vec2 point, double margin)
      : map_(map), point_(point), margin_(margin) {}
  double Violation(double const* const* parameters) const override {
    return map_->SightViolation(ToVec2(parameters[0]), point_, nullptr, nullptr);
  }
  double margin() const override { return margin_; }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    Vec2 grad_a, grad_b;
    const double v =
        map_->SightViolation(ToVec2(parameters[0]), point_, &grad_a, &grad_b);
    residuals[0] = v > 0.0 ? v + margin_ + shift_ : 0.0;
    SetJacobian(jacobians, 0, v > 0.0 ? grad_a : Vec2{});
    return true;
  }

 private:
  const geometry::ObstacleMap* map_;
  Vec2 point_;
  double margin_;
};

class SightBetweenCost : public ceres::SizedCostFunction<1, 2, 2>,
                         public SightShifted {
 public:
  SightBetweenCost(const geometry::ObstacleMap* map, double margin)
      : map_(map), margin_(margin) {}
  double Violation(double const* const* parameters) const override {
    return map_->SightViolation(ToVec2(parameters[0]), ToVec2(parameters[1]),
                                nullptr, nullptr);
  }
  double margin() const override { return margin_; }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    Vec2 grad_a, grad_b;
    const double v = map_->SightViolation(ToVec2(parameters[0]),
                                          ToVec2(parameters[1]), &grad_a,
                                          &grad_b);
    residuals[0] = v > 0.0 ? v + margin_ + shift_ : 0.0;
    SetJacobian(jacobians, 0, v > 0.0 ? grad_a : Vec2{});
    SetJacobian(jacobians, 1, v > 0.0 ? grad_b : Vec2{});
    return true;
  }

 private:
  const geometry::ObstacleMap* map_;
  double margin_;
};

// L = sum_i c_i p_i + constant.  tolerance > 0: one hinge residual
// max(0, |L| - tolerance + margin); tolerance == 0: the two components of L
// (an equality).
class LinearCost : public ceres::CostFunction, public Shifted {
 public:
  LinearCost(std::vector<double> coefficients, Vec2 constant, double tolerance,
             double margin)
      : coefficients_(std::move(coefficients)),
        constant_(constant),
        tolerance_(tolerance),
        margin_(margin) {
    set_num_residuals(tolerance_ > 0.0 ? 1 : 2);
    mutable_parameter_block_sizes()->assign(coefficients_.size(), 2);
  }
  Vec2 Value(double const* const* parameters) const {
    Vec2 value = constant_;
    for (size_t i = 0; i < coefficients_.size(); ++i) {
      value = value + coefficients_[i] * ToVec2(parameters[i]);
    }
    return value;
  }
  // Hinge: shift <- max(0, shift + |L| - tolerance + margin); equality:
  // vector shift <- shift + L (the residual is L + shift).
  void UpdateShift(double const* const* parameters) override {
    const Vec2 value = Value(parameters);
    if (tolerance_ > 0.0) {
      shift_ = std::max(0.0, shift_ + Norm(value) - tolerance_ + margin_);
    } else {
      vector_shift_ = vector_shift_ + value;
    }
  }
  void ResetShift() override {
    shift_ = 0.0;
    vector_shift_ = Vec2{};
  }
  double Excess(double const* const* parameters) const override {
    const double norm = Norm(Value(parameters));
    return tolerance_ > 0.0 ? std::max(0.0, norm - tolerance_ + margin_)
                            : (norm <= 1e-12 ? 0.0 : norm);
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Vec2 value = Value(parameters);
    if (tolerance_ > 0.0) {
      const double norm = Norm(value);
      const double g = norm - tolerance_ + margin_ + shift_;
      residuals[0] = g > 0.0 ? g : 0.0;
      Vec2 unit;
      if (g > 0.0 && norm > 0.0) unit = (1.0 / norm) * value;
      for (size_t i = 0; i < coefficients_.size(); ++i) {
        SetJacobian(jacobians, static_cast<int>(i), coefficients_[i] * unit);
      }
    } else {
      residuals[0] = value.x + vector_shift_.x;
      residuals[1] = value.y + vector_shift_.y;
      if (jacobians != nullptr) {
        for (size_t i = 0; i < coefficients_.size(); ++i) {
          if (jacobians[i] == nullptr) continue;
          jacobians[i][0] = coefficients_[i];
          jacobians[i][1] = 0.0;
          jacobians[i][2] = 0.0;
          jacobians[i][3] = coefficients_[i];
        }
      }
    }
    return true;
  }

 private:
  std::vector<double> coefficients_;
  Vec2 constant_;
  double tolerance_;
  double margin_;
  double shift_ = 0.0;
  Vec2 vector_shift_;
};

// A chosen side (realize/sides.h): the linear restriction
// sum_k w_k . p_k >= bound, as the hinge max(0, bound - sum_k w_k . p_k +
// margin + shift).
class SideCost : public ceres::CostFunction, public ScalarShifted {
 public:
  SideCost(std::vector<Vec2> weights, double bound, double margin)
      : weights_(std::move(weights)), bound_(bound), margin_(margin) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->assign(weights_.size(), 2);
  }
  double Gap(double const* const* parameters) const override {
    double g = bound_ + margin_;
    for (size_t k = 0; k < weights_.size(); ++k) g -= Dot(weights_[k], ToVec2(parameters[k]));
    return g;
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double g = Gap(parameters) + shift_;
    residuals[0] = g > 0.0 ? g : 0.0;
    for (size_t k = 0; k < weights_.size(); ++k) {
      SetJacobian(jacobians, static_cast<int>(k), g > 0.0 ? -1.0 * weights_[k] : Vec2{});
    }
    return true;
  }

 private:
  std::vector<Vec2> weights_;
  double bound_;
  double margin_;
};

}  // namespace realize_internal
}  // namespace mtmr

#endif  // MTMR_REALIZE_COSTS_H_
