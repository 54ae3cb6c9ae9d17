/// \file
/// proxnlp: a ceres::DynamicAutoDiffCostFunction with exact second
/// derivatives, for functions of a number of parameter blocks known only at
/// run time.

#ifndef PROXNLP_DYNAMIC_AUTODIFF_FUNCTION_H_
#define PROXNLP_DYNAMIC_AUTODIFF_FUNCTION_H_

#include <algorithm>
#include <memory>
#include <numeric>
#include <utility>
#include <vector>

#include "ceres/dynamic_autodiff_cost_function.h"
#include "ceres/dynamic_cost_function.h"
#include "ceres/types.h"
#include "proxnlp/internal/second_order_scalars.h"
#include "proxnlp/second_order_function.h"

namespace proxnlp {

/// A drop-in replacement for ceres::DynamicAutoDiffCostFunction<Functor,
/// Stride> that also implements SecondOrderFunction, so that the solver can
/// use the exact Hessians Σ_k w_k ∇²c_k(x) of its outputs (constraints
/// weighted by their multipliers, objective terms with weight 1, residual
/// blocks with ρ′ r_k).
///
/// The functor is the same as for Ceres, and so is the set-up:
///
/// \code
///   // Total length of a polyline through a run-time number of 2D points.
///   struct TotalLength {
///     explicit TotalLength(int num_points) : num_points(num_points) {}
///     template <typename T>
///     bool operator()(T const* const* p, T* length) const {
///       length[0] = T(0.0);
///       for (int i = 0; i + 1 < num_points; ++i) {
///         const T dx = p[i + 1][0] - p[i][0], dy = p[i + 1][1] - p[i][1];
///         length[0] += sqrt(dx * dx + dy * dy);
///       }
///       length[0] -= 10.0;
///       return true;
///     }
///     int num_points;
///   };
///   auto* length = new proxnlp::DynamicAutoDiffFunction<TotalLength>(
///       new TotalLength(num_points));
///   for (int i = 0; i < num_points; ++i) length->AddParameterBlock(2);
///   length->SetNumResiduals(1);
///   problem.AddEqualityConstraintBlock(length, points);
/// \endcode
///
/// Evaluate() is ceres::DynamicAutoDiffCostFunction's own (Stride
/// derivatives per pass of the functor), so values and Jacobians are exactly
/// Ceres's. EvaluateWeightedHessian() calls the functor once with T =
/// internal::TapedScalar, which records every operation and its partial
/// derivatives, then sweeps the record forward and backward once per group
/// of 8 inputs (forward over reverse mode). The cost is linear in the number
/// of inputs N for a functor whose work is fixed (against N² for forward over
/// forward mode, which AutoDiffFunction uses for its few inputs); the memory
/// is 56 bytes per recorded operation plus 128 per operation for the
/// sweeps.
///
/// The scalar type converts implicitly from double, compares with double (on
/// the value), works as the scalar of Eigen types and supports every function
/// ceres::Jet supports, so functors written for
/// ceres::DynamicAutoDiffCostFunction compile unchanged. The Hessian is that
/// of the code the functor runs at the point, branch by branch.
///
/// Ownership of the functor is as for ceres::DynamicAutoDiffCostFunction:
/// taken by default, not taken with ceres::DO_NOT_TAKE_OWNERSHIP.
///
/// Evaluate() and EvaluateWeightedHessian() are const and keep no state (the
/// record is local to each call), so they may be called from several threads
/// at once if the functor allows it.
template <typename Functor, int Stride = 4>
class DynamicAutoDiffFunction final : public ceres::DynamicCostFunction,
                                      public SecondOrderFunction {
 public:
  /// The scalar type the functor is called with by EvaluateWeightedHessian().
  using SecondOrderScalar = internal::TapedScalar;

  /// Takes ownership of `functor` unless told not to. Add the parameter
  /// blocks and set the number of outputs before use.
  explicit DynamicAutoDiffFunction(
      Functor* functor, ceres::Ownership ownership = ceres::TAKE_OWNERSHIP)
      : functor_(functor),
        ownership_(ownership),
        first_order_(functor, ceres::DO_NOT_TAKE_OWNERSHIP) {}

  /// Not copyable or movable: it may own its functor, and the Jacobian
  /// machinery refers to it.
  DynamicAutoDiffFunction(const DynamicAutoDiffFunction&) = delete;
  DynamicAutoDiffFunction& operator=(const DynamicAutoDiffFunction&) = delete;

  /// Deletes the functor if it was given with ceres::TAKE_OWNERSHIP.
  ~DynamicAutoDiffFunction() override {
    if (ownership_ == ceres::DO_NOT_TAKE_OWNERSHIP) {
      // Released, not deleted: the caller still owns the functor.
      functor_.release();  // NOLINT(bugprone-unused-return-value)
    }
  }

  /// Appends a parameter block of `size` numbers, as
  /// ceres::DynamicAutoDiffCostFunction::AddParameterBlock: the functor's
  /// parameters[i] is the i-th block added.
  void AddParameterBlock(int size) override {
    ceres::DynamicCostFunction::AddParameterBlock(size);
    first_order_.AddParameterBlock(size);
  }

  /// Sets the number of outputs, as
  /// ceres::DynamicAutoDiffCostFunction::SetNumResiduals.
  void SetNumResiduals(int num_residuals) override {
    ceres::DynamicCostFunction::SetNumResiduals(num_residuals);
    first_order_.SetNumResiduals(num_residuals);
  }

  /// Outputs and, where jacobians[i] is not null, the row-major Jacobian of
  /// the outputs with respect to parameter block i; exactly as
  /// ceres::DynamicAutoDiffCostFunction computes them. Returns the functor's
  /// result.
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    return first_order_.Evaluate(parameters, residuals, jacobians);
  }

  /// hessian = Σ_k weights[k] ∇²c_k(x): dense, row-major, symmetric, N×N
  /// (N the sum of the parameter block sizes), in the ambient coordinates of
  /// the parameter blocks stacked in order. Exact up to rounding. When every
  /// weight is zero (e.g. an inactive inequality) the functor is not called.
  /// Returns false if the functor fails or the result is not finite.
  bool EvaluateWeightedHessian(double const* const* parameters,
                               const double* weights,
                               double* hessian) const override {
    const std::vector<int>& sizes = parameter_block_sizes();
    const int n = std::accumulate(sizes.begin(), sizes.end(), 0);
    const int num_outputs = num_residuals();
    bool all_weights_zero = true;
    for (int k = 0; k < num_outputs; ++k) {
      if (weights[k] != 0.0) all_weights_zero = false;
    }
    if (all_weights_zero) {
      std::fill(hessian, hessian + n * n, 0.0);
      return true;
    }
    internal::HessianTape tape;
    const internal::HessianTape::Recording recording(&tape);
    std::vector<SecondOrderScalar> inputs;
    inputs.reserve(n);
    std::vector<const SecondOrderScalar*> blocks(sizes.size());
    for (size_t b = 0; b < sizes.size(); ++b) {
      blocks[b] = inputs.data() + inputs.size();
      for (int i = 0; i < sizes[b]; ++i) {
        inputs.push_back(tape.AddInput(parameters[b][i]));
      }
    }
    std::vector<SecondOrderScalar> outputs(num_outputs);
    if (!(*functor_)(blocks.data(), outputs.data())) return false;
    return tape.WeightedHessian(outputs.data(), weights, num_outputs, hessian);
  }

  /// The functor.
  const Functor& functor() const { return *functor_; }

 private:
  std::unique_ptr<Functor> functor_;
  ceres::Ownership ownership_;
  // Ceres's Jacobians, on the same functor (not owned by it).
  ceres::DynamicAutoDiffCostFunction<Functor, Stride> first_order_;
};

}  // namespace proxnlp

#endif  // PROXNLP_DYNAMIC_AUTODIFF_FUNCTION_H_
