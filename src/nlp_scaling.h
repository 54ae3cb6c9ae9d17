// Gradient-based NLP scaling, as IPOPT's: decided once at the starting
// point, from the gradient of F and the rows of J there. The evaluator
// applies the scales (every cost, gradient, Jacobian and Hessian it returns
// is of the scaled problem); this class is the one place that converts the
// scaled problem's quantities back into the user's units and the user's
// starting multipliers into the scaled problem's.

#ifndef PROXNLP_SRC_NLP_SCALING_H_
#define PROXNLP_SRC_NLP_SCALING_H_

#include "Eigen/Core"
#include "Eigen/SparseCore"
#include "program.h"

namespace proxnlp::internal {

struct NlpScalingOptions {
  // Solver::Options::Expert::objective_scaling_max_gradient and
  // constraint_scaling_max_gradient; 0 disables each.
  double objective_max_gradient = 0.0;
  double constraint_max_gradient = 100.0;
};

class NlpScaling {
 public:
  using Vector = Eigen::VectorXd;

  // No scaling.
  NlpScaling() = default;

  // True if Compute may scale anything for this program: constraint rows
  // exist and some scaling is enabled. Otherwise Compute need not be given
  // an evaluation.
  static bool MayApply(const NlpScalingOptions& options,
                       const Program& program);

  // The scaling of `program` from ∇F and J at the starting point.
  // Objective scaling: with constraint rows and ‖∇F‖∞ above the threshold,
  // s = threshold/‖∇F‖∞, so that penalty, tolerances and regularization
  // meet an objective of moderate slope. Without constraint rows it changes
  // nothing that matters (the Newton step is scale-invariant), and with
  // penalty blocks it would change the problem (s F + h ≠ s (F + h)), so it
  // is applied to neither. Constraint scaling: each row of a scalable set
  // (ConstraintSet::IsInvariantUnderRowScaling) whose gradient exceeds the
  // threshold gets d_i = threshold/‖∇c_i‖∞; a row thousands of times
  // steeper than its neighbours otherwise takes the whole penalty, and the
  // line search crawls along its curvature.
  static NlpScaling Compute(const NlpScalingOptions& options,
                            const Program& program, bool has_penalties,
                            const Vector& gradient,
                            const Eigen::SparseMatrix<double>& jacobian);

  double objective_scale() const { return objective_scale_; }
  // d, one per row; empty when no row is scaled.
  const Vector& constraint_scales() const { return constraint_scales_; }
  int num_scaled_constraints() const { return num_scaled_constraints_; }
  double min_constraint_scale() const { return min_constraint_scale_; }

  // The user's multipliers λ as multipliers of the scaled problem: s λ / d.
  Vector ToScaledMultipliers(const Vector& user_lambda) const;
  // The scaled problem's multipliers in the user's units: λ d / s.
  Vector ToUserMultipliers(const Vector& lambda) const;
  // The same into `user_lambda` (no allocation once it has the size).
  void ToUserMultipliers(const Vector& lambda, Vector* user_lambda) const;
  // Scaled rows d c in the user's units.
  Vector ToUserConstraints(const Vector& c) const;
  void ToUserConstraints(const Vector& c, Vector* user_c) const;
  // s F, or a norm of s ∇F, in the user's units.
  double ToUserObjective(double scaled) const {
    return scaled / objective_scale_;
  }
  // A tolerance on the user's ∇F + Jᵀλ as one on the scaled problem's.
  double ToScaledDual(double user) const { return user * objective_scale_; }

 private:
  double objective_scale_ = 1.0;
  Vector constraint_scales_;
  int num_scaled_constraints_ = 0;
  double min_constraint_scale_ = 1.0;
};

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_NLP_SCALING_H_
