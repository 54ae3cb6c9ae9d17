#include "merit_function.h"

namespace proxnlp::internal {

void MeritFunction::Shift(const Subproblem& subproblem, const Vector& c,
                          ShiftedConstraints* out) const {
  const double mu = subproblem.mu;
  out->shifted = c + mu * subproblem.lambda_e;
  projector_->ProxResidual(out->shifted, mu, &out->normal);
  projector_->ComputeProxActiveSet(out->shifted, mu, &out->active);
  bounds_.ClearRows(&out->active, &out->normal);
  out->lambda_plus = out->normal / mu;
  if (!projector_->dense_blocks().empty()) {
    projector_->ComputeDenseJacobians(out->shifted, mu);
  }
}

double MeritFunction::Value(const Subproblem& subproblem, double cost,
                            const Vector& c, const Vector& lambda,
                            const Vector& x) const {
  const double mu = subproblem.mu;
  Vector& normal = scratch_.normal;
  Vector& shifted = scratch_.shifted;
  shifted = c + mu * subproblem.lambda_e;
  projector_->ProxResidual(shifted, mu, &normal);
  double merit = cost + (0.5 / mu) * normal.squaredNorm() +
                 (0.5 / mu) * (normal - mu * lambda).squaredNorm();
  if (projector_->has_penalties()) {
    merit += projector_->PenaltyAtProx(shifted, mu);
  }
  if (rho_ > 0.0) {
    merit += 0.5 * ProximalGradient(subproblem, x).squaredNorm() / rho_;
  }
  return merit;
}

const MeritFunction::Vector& MeritFunction::ProximalGradient(
    const Subproblem& subproblem, const Vector& x) const {
  Vector& delta = scratch_.proximal_gradient;
  delta.setZero(evaluator_.gradient().size());
  if (rho_ > 0.0) {
    evaluator_.Minus(x.data(), subproblem.x_e.data(), delta.data());
    delta *= rho_;
  }
  return delta;
}

const MeritFunction::Vector& MeritFunction::LagrangianGradient(
    const Subproblem& subproblem, const Vector& lambda, const Vector& x) const {
  Vector& g = scratch_.lagrangian_gradient;
  g = evaluator_.gradient();
  if (lambda.size() > 0) {
    g.noalias() += evaluator_.jacobian().transpose() * lambda;
  }
  if (rho_ > 0.0) g += ProximalGradient(subproblem, x);
  return g;
}

const MeritFunction::Vector& MeritFunction::Gradient(
    const Subproblem& subproblem, const ShiftedConstraints& shifted,
    const Vector& lambda, const Vector& x) const {
  // On the rows where Π_N is diagonal the weights are 2λ⁺ − λ (active) and
  // λ⁺ (inactive).
  const Vector& plus = shifted.lambda_plus;
  const int m = static_cast<int>(plus.size());
  Vector& weights = scratch_.weights;
  weights = 2.0 * plus - lambda;
  for (int i = 0; i < m; ++i) {
    if (!shifted.active[i]) weights[i] = plus[i];
  }
  for (const ConstraintProjector::DenseBlock& block :
       projector_->dense_blocks()) {
    const auto block_plus = plus.segment(block.row_offset, block.size);
    const auto block_lambda = lambda.segment(block.row_offset, block.size);
    weights.segment(block.row_offset, block.size) =
        block_plus + block.jacobian * (block_plus - block_lambda);
  }
  Vector& gradient = scratch_.gradient;
  gradient = evaluator_.gradient();
  if (m > 0) gradient.noalias() += evaluator_.jacobian().transpose() * weights;
  if (rho_ > 0.0) gradient += ProximalGradient(subproblem, x);
  return gradient;
}

double MeritFunction::DirectionalDerivative(const Subproblem& subproblem,
                                            const ShiftedConstraints& shifted,
                                            const Vector& lambda,
                                            const Vector& x, const Vector& dx,
                                            const Vector& dlambda) const {
  return Gradient(subproblem, shifted, lambda, x).dot(dx) -
         subproblem.mu * (shifted.lambda_plus - lambda).dot(dlambda);
}

double MeritFunction::ProjectedDirectionalDerivative(
    const Subproblem& subproblem, const ShiftedConstraints& shifted,
    const Vector& lambda, const Vector& x, const Vector& dx,
    const Vector& dlambda) const {
  Vector& moved = scratch_.moved;
  moved = dx;
  bounds_.HoldAtBounds(x, &moved);
  return DirectionalDerivative(subproblem, shifted, lambda, x, moved, dlambda);
}

}  // namespace proxnlp::internal
