#include "kkt_residuals.h"

#include <algorithm>

#include "inf_norm.h"

namespace proxnlp::internal {
KktResiduals ComputeKktResiduals(const Evaluator& evaluator,
                                 const ConstraintProjector& projector,
                                 const NlpScaling& scaling,
                                 const Eigen::VectorXd& c,
                                 const Eigen::VectorXd& lambda) {
  Eigen::VectorXd g = evaluator.gradient();
  if (c.size() > 0) g.noalias() += evaluator.jacobian().transpose() * lambda;
  // Under objective scaling g is s(∇F + Jᵀλ/s); constraint scaling leaves
  // Jᵀλ unchanged. c = prox_h(c + λ) ⟺ λ ∈ ∂h(c); for an indicator,
  // prox_h = Π_C.
  const Eigen::VectorXd user_c = scaling.ToUserConstraints(c);
  Eigen::VectorXd projected;
  projector.Prox(user_c + scaling.ToUserMultipliers(lambda), 1.0, &projected);
  return {scaling.ToUserObjective(InfNorm(g)), InfNorm(user_c - projected)};
}

KktCertificate ChooseKktCertificate(
    const Evaluator& evaluator, const ConstraintProjector& projector,
    const NlpScaling& scaling, const HardBounds& bounds,
    const Eigen::VectorXd& x, const Eigen::VectorXd& c,
    const Eigen::VectorXd& plus, const Eigen::VectorXd& lambda,
    double primal_tolerance, double dual_tolerance) {
  KktCertificate certificate;
  certificate.multipliers = plus;
  bounds.FillMultipliers(x, evaluator.gradient(), evaluator.jacobian(),
                         &certificate.multipliers);
  certificate.residuals = ComputeKktResiduals(evaluator, projector, scaling, c,
                                              certificate.multipliers);
  if (c.size() == 0) return certificate;
  Eigen::VectorXd iterate_estimate = lambda;
  bounds.FillMultipliers(x, evaluator.gradient(), evaluator.jacobian(),
                         &iterate_estimate);
  const KktResiduals with_iterate =
      ComputeKktResiduals(evaluator, projector, scaling, c, iterate_estimate);
  auto scaled = [&](const KktResiduals& r) {
    return std::max(r.dual / dual_tolerance,
                    r.complementarity / primal_tolerance);
  };
  if (scaled(with_iterate) < scaled(certificate.residuals)) {
    certificate.multipliers = iterate_estimate;
    certificate.residuals = with_iterate;
  }
  return certificate;
}

}  // namespace proxnlp::internal
