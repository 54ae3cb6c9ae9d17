// The BFGS model of the Lagrangian's Hessian (HessianApproximation::BFGS):
// a dense n×n matrix, damped as Powell's so that it stays positive
// definite, written into the (dense, lower) pattern of the evaluator's H.

#ifndef PROXNLP_SRC_QUASI_NEWTON_H_
#define PROXNLP_SRC_QUASI_NEWTON_H_

#include "Eigen/Core"
#include "Eigen/SparseCore"

namespace proxnlp::internal {

class QuasiNewtonModel {
 public:
  // B = I, in the pattern of `hessian_pattern`.
  explicit QuasiNewtonModel(const Eigen::SparseMatrix<double>& hessian_pattern);

  // B ← the damped BFGS update for the step s and the change y of the
  // Lagrangian gradient along it. Skipped when sᵀBs or the damped sᵀr is
  // not positive.
  void Update(const Eigen::VectorXd& s, const Eigen::VectorXd& y);

  // B in H's pattern (lower triangle).
  const Eigen::SparseMatrix<double>& hessian() const { return hessian_; }
  const Eigen::MatrixXd& matrix() const { return model_; }

 private:
  void Write();

  Eigen::MatrixXd model_;
  Eigen::SparseMatrix<double> hessian_;
};

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_QUASI_NEWTON_H_
