/// \file
/// proxnlp: second-order information of a vector function.

#ifndef PROXNLP_SECOND_ORDER_FUNCTION_H_
#define PROXNLP_SECOND_ORDER_FUNCTION_H_

namespace proxnlp {

/// Implemented by a ceres::CostFunction (by multiple inheritance) that can
/// also evaluate the weighted sum of its outputs' Hessians. The solver finds
/// it with dynamic_cast and uses it for the exact Lagrangian Hessian
/// (HessianApproximation::EXACT): objective terms contribute ∇²g, constraint
/// blocks Σ_k λ_k ∇²c_k. AutoDiffFunction and DynamicAutoDiffFunction
/// implement it; a hand-written function may too. For constraint blocks and
/// objective terms whose function does not, the solver differences the
/// function's Jacobians instead.
class SecondOrderFunction {
 public:
  virtual ~SecondOrderFunction() = default;

  /// Computes hessian = Σ_k weights[k] ∇²c_k(x) with respect to the ambient
  /// coordinates of all parameter blocks, stacked in the order of the
  /// function's parameter blocks (N = Σ parameter_block_sizes). `hessian` is
  /// a dense, row-major, symmetric N×N array. `parameters` is laid out as for
  /// ceres::CostFunction::Evaluate; `weights` has num_residuals() entries.
  /// Returns false if the Hessian cannot be evaluated at this point.
  virtual bool EvaluateWeightedHessian(double const* const* parameters,
                                       const double* weights,
                                       double* hessian) const = 0;
};

}  // namespace proxnlp

#endif  // PROXNLP_SECOND_ORDER_FUNCTION_H_
