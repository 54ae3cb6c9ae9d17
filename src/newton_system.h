// The pdAL Newton system at an iterate: the Hessian model H that the step
// modifies (proximal weight, regularization floor and step-limit δ on its
// diagonal, the binding coordinates masked), the Jacobian with those
// coordinates' columns zeroed, and the right-hand sides. H is modified in
// place (the evaluator's, which its next derivative evaluation rewrites
// whole), so that a step does not copy an H-sized matrix: tens of MiB on a
// bundle adjustment.

#ifndef PROXNLP_SRC_NEWTON_SYSTEM_H_
#define PROXNLP_SRC_NEWTON_SYSTEM_H_

#include <vector>

#include "Eigen/Core"
#include "Eigen/SparseCore"
#include "merit_function.h"

namespace proxnlp::internal {

class NewtonSystem {
 public:
  using Vector = Eigen::VectorXd;
  using SparseMatrix = Eigen::SparseMatrix<double>;

  // `diagonal`: the value index of each diagonal entry of H's pattern.
  explicit NewtonSystem(const std::vector<int>& diagonal)
      : diagonal_(diagonal) {}

  // Gives the masked Jacobian its storage (a copy of `jacobian`'s pattern)
  // before the first Mask, so that masking allocates nothing.
  void ReserveMask(const SparseMatrix& jacobian) { masked_jacobian_ = jacobian; }

  // H ← *model_hessian, unmasked, modified in place from now on: the
  // caller gives it up until it evaluates H again.
  void Reset(SparseMatrix* model_hessian) {
    hessian_ = model_hessian;
    masked_ = false;
  }
  // H's values ← `values`'s, which has H's pattern (an earlier state of
  // H kept by the caller), unmasked.
  void RestoreValues(const SparseMatrix& values);
  // Adds `value` to every diagonal entry of H.
  void AddToDiagonal(double value);
  // Replaces the rows and columns of H of the `fixed` tangent coordinates by
  // those of the identity and makes jacobian() J with their columns zeroed.
  // Nothing is masked when none is fixed.
  void Mask(const std::vector<bool>& fixed, const SparseMatrix& jacobian);

  const SparseMatrix& hessian() const { return *hessian_; }
  // J as the Newton system sees it: masked after Mask, else `jacobian`.
  const SparseMatrix& jacobian(const SparseMatrix& jacobian) const {
    return masked_ ? masked_jacobian_ : jacobian;
  }

 private:
  const std::vector<int> diagonal_;
  SparseMatrix* hessian_ = nullptr;
  SparseMatrix masked_jacobian_;
  bool masked_ = false;
};

// The right-hand sides of the Newton system for the active set `active`,
// with λ⁺ = plus and J dx = shift at which the active set was read (the
// iterate's λ⁺ and 0 for the iterate's own active set). `workspace`, when
// given, holds the multipliers of r_x, so that the call allocates nothing
// once it has the size:
//   r_x = ∇F + Jᵀ(λ on active rows, λ⁺ on inactive ones) (+ prox),
//   r_λ = μ(λ⁺ − λ), less J dx on the active rows.
void ComputeNewtonResiduals(const MeritFunction& merit,
                            const Subproblem& subproblem,
                            const Iterate& iterate,
                            const std::vector<bool>& active,
                            const Eigen::VectorXd& plus,
                            const Eigen::VectorXd& shift, Eigen::VectorXd* r_x,
                            Eigen::VectorXd* r_lambda,
                            Eigen::VectorXd* workspace = nullptr);

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_NEWTON_SYSTEM_H_
