/// \file
/// proxnlp: a ceres::CostFunction with automatic first and exact second
/// derivatives.

#ifndef PROXNLP_AUTODIFF_FUNCTION_H_
#define PROXNLP_AUTODIFF_FUNCTION_H_

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "ceres/internal/autodiff.h"
#include "ceres/internal/variadic_evaluate.h"
#include "ceres/sized_cost_function.h"
#include "ceres/types.h"
#include "proxnlp/internal/second_order_scalars.h"
#include "proxnlp/second_order_function.h"

namespace proxnlp {

/// A drop-in replacement for ceres::AutoDiffCostFunction<Functor, kNumOutputs,
/// Ns...> that also implements SecondOrderFunction, so that the solver can use
/// the exact Hessians Σ_k w_k ∇²c_k(x) of its outputs (constraints weighted by
/// their multipliers, objective terms with weight 1).
///
/// The functor is the same as for Ceres:
///
/// \code
///   struct InsideUnitCircle {
///     template <typename T>
///     bool operator()(const T* x, T* c) const {
///       c[0] = x[0] * x[0] + x[1] * x[1] - T(1.0);
///       return true;
///     }
///   };
///   problem.AddInequalityConstraintBlock(
///       new proxnlp::AutoDiffFunction<InsideUnitCircle, 1, 2>(
///           new InsideUnitCircle), {x});
/// \endcode
///
/// Evaluate() runs Ceres's own forward-mode machinery, so values and Jacobians
/// are exactly those of ceres::AutoDiffCostFunction. EvaluateWeightedHessian()
/// calls the functor once with T = internal::SecondOrderJet<N>, N = Σ Ns, a
/// scalar carrying value, gradient and Hessian in all N inputs (forward over
/// forward mode); that type converts implicitly from double and supports the
/// functions ceres::Jet supports, so functors that write T(1.0), compare T with
/// double, use Eigen types of T or call ceres/rotation.h work unchanged. Its
/// size grows as N², so the Hessian costs O(N²) per operation of the functor:
/// meant for N up to a few tens.
///
/// The Hessian is that of the code the functor runs, branch by branch. Code
/// that switches to a first-order expansion near a singular point gives the
/// Hessian of that expansion there: ceres::AngleAxisRotatePoint and
/// AngleAxisToRotationMatrix do so for θ² < ε, so at (near) zero rotation their
/// Hessian in the angle-axis vector is zero instead of the true curvature.
///
/// kNumOutputs may be ceres::DYNAMIC, with the number of outputs given to the
/// constructor, as for Ceres. Parameter block sizes must be static.
///
/// Ownership of the functor is as for ceres::AutoDiffCostFunction: taken by
/// default, not taken with ceres::DO_NOT_TAKE_OWNERSHIP.
///
/// Evaluate() and EvaluateWeightedHessian() are const and keep no state, so
/// they may be called from several threads at once if the functor allows it.
template <typename Functor, int kNumOutputs, int... Ns>
class AutoDiffFunction final
    : public ceres::SizedCostFunction<kNumOutputs, Ns...>,
      public SecondOrderFunction {
  using Base = ceres::SizedCostFunction<kNumOutputs, Ns...>;
  using ParameterDims = typename Base::ParameterDims;

 public:
  /// Total number of inputs N = Σ Ns: the size of the Hessian.
  static constexpr int kNumParameters = ParameterDims::kNumParameters;

  /// The scalar type the functor is called with by EvaluateWeightedHessian().
  using SecondOrderScalar = internal::SecondOrderJet<kNumParameters>;

  /// Uses kNumOutputs outputs. Takes ownership of `functor` unless told not to.
  explicit AutoDiffFunction(Functor* functor,
                            ceres::Ownership ownership = ceres::TAKE_OWNERSHIP)
      : functor_(functor), ownership_(ownership) {
    static_assert(kNumOutputs != ceres::DYNAMIC,
                  "With kNumOutputs == ceres::DYNAMIC, pass the number of "
                  "outputs to the constructor.");
    ReserveSecondOrderStorage(kNumOutputs);
  }

  /// For kNumOutputs == ceres::DYNAMIC: the number of outputs is chosen at run
  /// time. Takes ownership of `functor` unless told not to.
  AutoDiffFunction(Functor* functor, int num_outputs,
                   ceres::Ownership ownership = ceres::TAKE_OWNERSHIP)
      : functor_(functor), ownership_(ownership) {
    static_assert(kNumOutputs == ceres::DYNAMIC,
                  "The number of outputs is fixed by kNumOutputs; use the "
                  "constructor without num_outputs.");
    Base::set_num_residuals(num_outputs);
    ReserveSecondOrderStorage(num_outputs);
  }

  /// Takes over other's functor and its ownership (and the number of outputs,
  /// which matters when it is dynamic).
  AutoDiffFunction(AutoDiffFunction&& other)
      : functor_(std::move(other.functor_)), ownership_(other.ownership_) {
    Base::set_num_residuals(other.num_residuals());
  }

  /// Not copyable: it may own its functor.
  AutoDiffFunction(const AutoDiffFunction&) = delete;
  AutoDiffFunction& operator=(const AutoDiffFunction&) = delete;

  /// Deletes the functor if it was given with ceres::TAKE_OWNERSHIP.
  ~AutoDiffFunction() override {
    if (ownership_ == ceres::DO_NOT_TAKE_OWNERSHIP) {
      // Released, not deleted: the caller still owns the functor.
      functor_.release();  // NOLINT(bugprone-unused-return-value)
    }
  }

  /// Outputs and, where jacobians[i] is not null, the row-major Jacobian of the
  /// outputs with respect to parameter block i; exactly as
  /// ceres::AutoDiffCostFunction computes them. Returns the functor's result.
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    if (jacobians == nullptr) {
      return ceres::internal::VariadicEvaluate<ParameterDims>(
          *functor_, parameters, residuals);
    }
    return ceres::internal::AutoDifferentiate<kNumOutputs, ParameterDims>(
        *functor_, parameters, this->num_residuals(), residuals, jacobians);
  }

  /// hessian = Σ_k weights[k] ∇²c_k(x): dense, row-major, symmetric, N×N, in
  /// the ambient coordinates of the parameter blocks stacked in order. Exact
  /// up to rounding. Outputs with zero weight are skipped, and when every
  /// weight is zero (e.g. an inactive inequality) the functor is not called.
  /// Returns false if the functor fails or the result is not finite.
  bool EvaluateWeightedHessian(double const* const* parameters,
                               const double* weights,
                               double* hessian) const override {
    constexpr int n = kNumParameters;
    const int num_outputs = this->num_residuals();
    std::fill(hessian, hessian + n * n, 0.0);
    bool all_weights_zero = true;
    for (int k = 0; k < num_outputs; ++k) {
      if (weights[k] != 0.0) all_weights_zero = false;
    }
    if (all_weights_zero) return true;

    std::vector<SecondOrderScalar>& storage = SecondOrderStorage();
    storage.clear();
    storage.reserve(n + num_outputs);
    std::vector<SecondOrderScalar>& inputs = storage;
    constexpr std::array<int, sizeof...(Ns)> kBlockSizes = {Ns...};
    std::array<const SecondOrderScalar*, sizeof...(Ns)> blocks;
    for (int b = 0, offset = 0; b < static_cast<int>(sizeof...(Ns)); ++b) {
      for (int i = 0; i < kBlockSizes[b]; ++i) {
        inputs.emplace_back(parameters[b][i], offset + i);
      }
      offset += kBlockSizes[b];
    }
    for (int b = 0, offset = 0; b < static_cast<int>(sizeof...(Ns)); ++b) {
      blocks[b] = inputs.data() + offset;
      offset += kBlockSizes[b];
    }
    storage.resize(n + num_outputs);
    SecondOrderScalar* outputs = storage.data() + n;
    if (!ceres::internal::VariadicEvaluate<ParameterDims>(
            *functor_, blocks.data(), outputs)) {
      return false;
    }

    std::array<double, SecondOrderScalar::kHessianSize> packed{};
    for (int k = 0; k < num_outputs; ++k) {
      const double w = weights[k];
      if (w == 0.0) continue;
      for (int m = 0; m < SecondOrderScalar::kHessianSize; ++m) {
        packed[m] += w * outputs[k].h[m];
      }
    }
    for (int i = 0, m = 0; i < n; ++i) {
      for (int j = i; j < n; ++j, ++m) {
        if (!std::isfinite(packed[m])) return false;
        hessian[i * n + j] = packed[m];
        hessian[j * n + i] = packed[m];
      }
    }
    return true;
  }

  /// The functor, as ceres::AutoDiffCostFunction::functor() offers it.
  const Functor& functor() const { return *functor_; }

 private:
  /// The jets of EvaluateWeightedHessian: on the heap, since a jet holds
  /// (n + 1)(n + 2)/2 doubles, too many to put n + num_outputs of them on the
  /// stack for the larger n. One buffer per thread and instantiation, kept
  /// from call to call, so that a Newton iteration allocates nothing (a
  /// function object may be shared by blocks evaluated on several threads,
  /// so not a member).
  static std::vector<SecondOrderScalar>& SecondOrderStorage() {
    thread_local std::vector<SecondOrderScalar> storage;
    return storage;
  }
  /// Sizes the constructing thread's buffer now, where a solve usually runs:
  /// a block whose multipliers stay zero for a while would otherwise first
  /// need it in the middle of a solve.
  static void ReserveSecondOrderStorage(int num_outputs) {
    SecondOrderStorage().reserve(kNumParameters + num_outputs);
  }

  std::unique_ptr<Functor> functor_;
  ceres::Ownership ownership_;
};

}  // namespace proxnlp

#endif  // PROXNLP_AUTODIFF_FUNCTION_H_
