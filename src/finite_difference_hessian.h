// The second-order term of a block whose function is a plain
// ceres::CostFunction (NumericDiffCostFunction, DynamicAutoDiffCostFunction,
// a hand-written SizedCostFunction, ...): Σ_k w_k ∇²c_k by central
// differences of the weighted gradient Jᵀw that the function's own Jacobian
// gives, along the ambient coordinates of the block's variable parameters,
// symmetrised. The preprocessor gives one to every such constraint block and
// objective term under EXACT (and to residual blocks when asked), owned by
// the Program, so that the evaluator treats the block as it treats a
// SecondOrderFunction.

#ifndef PROXNLP_SRC_FINITE_DIFFERENCE_HESSIAN_H_
#define PROXNLP_SRC_FINITE_DIFFERENCE_HESSIAN_H_

#include <vector>

#include "ceres/cost_function.h"
#include "program.h"
#include "proxnlp/second_order_function.h"

namespace proxnlp::internal {

// A parameter block of the function, as the differences see it.
struct FiniteDifferenceParameter {
  // Constants get no rows or columns (zero) and are never moved.
  bool variable = false;
  // Ambient bounds of a variable (empty: none; else one per coordinate,
  // ±infinity where unbounded). The differences do not cross them from the
  // side the point is on.
  std::vector<double> lower;
  std::vector<double> upper;
};

class FiniteDifferenceHessian final : public SecondOrderFunction {
 public:
  // Step along coordinate i: max(kStep, kRelativeStep · |x_i|), absolute
  // up to |x_i| = 10⁴ (where rounding in the function, about ε|x_i| of its
  // Jacobian, is still 2e-8 of h). Central differences err by O(h²) plus the
  // Jacobian's own error / h. On the rope's total length over 8 to 200
  // points (tests/rope_problem.h; docs/algorithm.md, tuning history) this
  // step gives 1e-8 of the largest entry from exact Jacobians and 2e-5 to
  // 7e-4 from ceres::DynamicNumericDiffCostFunction's; a step scaled by
  // |x_i| (Ceres's rule for its own differences) gave up to 2e-5 from exact
  // Jacobians, since the rope's coordinates reach 140.
  static constexpr double kStep = 1e-4;
  static constexpr double kRelativeStep = 1e-8;

  // `function` is not owned and must outlive this object.
  FiniteDifferenceHessian(const ceres::CostFunction* function,
                          std::vector<FiniteDifferenceParameter> parameters);

  // Two evaluations of the function with Jacobians per variable ambient
  // coordinate: (g(x + h eᵢ) − g(x − h eᵢ)) / 2h with g = Jᵀw. Where a bound
  // leaves less than h on one side, or the function fails there, the
  // one-sided second-order formula (−3g(x) + 4g(x ± h eᵢ) − g(x ± 2h eᵢ)) / 2h
  // on the other side (h shrunk to half the room left when less than 2h is);
  // where both fail, coordinate i's row and column are zero (Gauss–Newton in
  // that coordinate). Always returns true: the differences add curvature to
  // a block that evaluated, and do not make it fail (a function whose
  // derivatives fail even at x, which the evaluator has just evaluated, is
  // left with no curvature).
  bool EvaluateWeightedHessian(double const* const* parameters,
                               const double* weights,
                               double* hessian) const override;

  // Function evaluations with Jacobians per call with a nonzero weight: 2 per
  // variable ambient coordinate (3 where a one-sided formula is used).
  int num_variable_coordinates() const { return num_variable_coordinates_; }

 private:
  struct Scratch;
  // gradient = Σ_k w_k ∇c_k at `scratch->point` over all coordinates
  // (constants' entries zero). False if the function fails or returns a
  // non-finite value.
  bool WeightedGradient(const double* weights, Scratch* scratch,
                        double* gradient) const;

  const ceres::CostFunction* function_;
  std::vector<FiniteDifferenceParameter> parameters_;
  int num_variable_coordinates_ = 0;
};

// Gives every constraint block and objective term of `program` that has no
// SecondOrderFunction a FiniteDifferenceHessian (residual blocks too when
// `residual_blocks`), owned by the program, and marks them
// SecondOrderSource::kFiniteDifferences.
void AddFiniteDifferenceHessians(bool residual_blocks, Program* program);

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_FINITE_DIFFERENCE_HESSIAN_H_
