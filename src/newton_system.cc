#include "newton_system.h"

#include <algorithm>

namespace proxnlp::internal {

void NewtonSystem::AddToDiagonal(double value) {
  double* values = hessian_->valuePtr();
  for (int index : diagonal_) values[index] += value;
}

void NewtonSystem::RestoreValues(const SparseMatrix& values) {
  std::copy(values.valuePtr(), values.valuePtr() + values.nonZeros(),
            hessian_->valuePtr());
  masked_ = false;
}

void NewtonSystem::Mask(const std::vector<bool>& fixed,
                        const SparseMatrix& jacobian) {
  bool any = false;
  for (bool f : fixed) any = any || f;
  if (!any) return;
  for (int col = 0; col < hessian_->outerSize(); ++col) {
    for (SparseMatrix::InnerIterator it(*hessian_, col); it; ++it) {
      if (fixed[it.row()] || fixed[col]) {
        it.valueRef() = it.row() == col ? 1.0 : 0.0;
      }
    }
  }
  masked_jacobian_ = jacobian;
  for (int col = 0; col < masked_jacobian_.outerSize(); ++col) {
    if (!fixed[col]) continue;
    for (SparseMatrix::InnerIterator it(masked_jacobian_, col); it; ++it) {
      it.valueRef() = 0.0;
    }
  }
  masked_ = true;
}

void ComputeNewtonResiduals(const MeritFunction& merit,
                            const Subproblem& subproblem,
                            const Iterate& iterate,
                            const std::vector<bool>& active,
                            const Eigen::VectorXd& plus,
                            const Eigen::VectorXd& shift, Eigen::VectorXd* r_x,
                            Eigen::VectorXd* r_lambda,
                            Eigen::VectorXd* workspace) {
  // λ⁺ is exactly 0 on the inactive rows of an indicator; a penalty's is
  // not (L1: ±w). On the active rows of a model read at s + J dx, Π_N's
  // affine piece at s is Π_N(s + J dx) − J dx.
  const Eigen::VectorXd& lambda = iterate.lambda;
  const int m = static_cast<int>(lambda.size());
  Eigen::VectorXd local;
  Eigen::VectorXd& lambda_active = workspace != nullptr ? *workspace : local;
  lambda_active = lambda;
  *r_lambda = subproblem.mu * (plus - lambda);
  for (int i = 0; i < m; ++i) {
    if (active[i]) {
      (*r_lambda)[i] -= shift[i];
    } else {
      lambda_active[i] = plus[i];
    }
  }
  // A block with a dense Π_N Jacobian P = S² enters with rows S J: r_x
  // takes λ⁺ − S(λ⁺ − λ) on its rows, which is λ for S = I, λ⁺ for S = 0.
  const Eigen::VectorXd& iterate_plus = iterate.shifted.lambda_plus;
  for (const ConstraintProjector::DenseBlock& block :
       merit.projector().dense_blocks()) {
    const auto block_plus = iterate_plus.segment(block.row_offset, block.size);
    const auto block_lambda = lambda.segment(block.row_offset, block.size);
    lambda_active.segment(block.row_offset, block.size) =
        block_plus - block.square_root * (block_plus - block_lambda);
  }
  const Evaluator& evaluator = merit.evaluator();
  *r_x = evaluator.gradient();
  if (m > 0) {
    r_x->noalias() += evaluator.jacobian().transpose() * lambda_active;
  }
  if (merit.rho() > 0.0) *r_x += merit.ProximalGradient(subproblem, iterate.x);
}

}  // namespace proxnlp::internal
