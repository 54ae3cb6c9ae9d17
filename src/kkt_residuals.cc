#include "kkt_residuals.h"

#include <algorithm>

#include "inf_norm.h"

namespace proxnlp::internal {
KktResiduals ComputeKktResiduals(const Evaluator& evaluator,
                                 const ConstraintProjector& projector,
                                 const NlpScaling& scaling,
                                 const Eigen::VectorXd& c,
                                 const Eigen::VectorXd& lambda,
                                 KktWorkspace* workspace) {
  KktWorkspace local;
  KktWorkspace& w = workspace != nullptr ? *workspace : local;
  Eigen::VectorXd& g = w.lagrangian_gradient;
  g = evaluator.gradient();
  if (c.size() > 0) g.noalias() += evaluator.jacobian().transpose() * lambda;
  // Under objective scaling g is s(∇F + Jᵀλ/s); constraint scaling leaves
  // Jᵀλ unchanged. c = prox_h(c + λ) ⟺ λ ∈ ∂h(c); for an indicator,
  // prox_h = Π_C.
  scaling.ToUserConstraints(c, &w.user_c);
  scaling.ToUserMultipliers(lambda, &w.user_lambda);
  w.user_lambda += w.user_c;
  projector.Prox(w.user_lambda, 1.0, &w.projected);
  w.projected -= w.user_c;
  return {scaling.ToUserObjective(InfNorm(g)), InfNorm(w.projected)};
}

KktCertificate ChooseKktCertificate(
    const Evaluator& evaluator, const ConstraintProjector& projector,
    const NlpScaling& scaling, const HardBounds& bounds,
    const Eigen::VectorXd& x, const Eigen::VectorXd& c,
    const Eigen::VectorXd& plus, const Eigen::VectorXd& lambda,
    double primal_tolerance, double dual_tolerance) {
  KktWorkspace workspace;
  KktCertificate certificate;
  ChooseKktCertificate(evaluator, projector, scaling, bounds, x, c, plus,
                       lambda, primal_tolerance, dual_tolerance, &workspace,
                       &certificate);
  return certificate;
}

void ChooseKktCertificate(const Evaluator& evaluator,
                          const ConstraintProjector& projector,
                          const NlpScaling& scaling, const HardBounds& bounds,
                          const Eigen::VectorXd& x, const Eigen::VectorXd& c,
                          const Eigen::VectorXd& plus,
                          const Eigen::VectorXd& lambda,
                          double primal_tolerance, double dual_tolerance,
                          KktWorkspace* workspace,
                          KktCertificate* certificate) {
  certificate->multipliers = plus;
  bounds.FillMultipliers(x, evaluator.gradient(), evaluator.jacobian(),
                         &certificate->multipliers);
  certificate->residuals = ComputeKktResiduals(
      evaluator, projector, scaling, c, certificate->multipliers, workspace);
  if (c.size() == 0) return;
  Eigen::VectorXd& iterate_estimate = workspace->iterate_estimate;
  iterate_estimate = lambda;
  bounds.FillMultipliers(x, evaluator.gradient(), evaluator.jacobian(),
                         &iterate_estimate);
  const KktResiduals with_iterate = ComputeKktResiduals(
      evaluator, projector, scaling, c, iterate_estimate, workspace);
  auto scaled = [&](const KktResiduals& r) {
    return std::max(r.dual / dual_tolerance,
                    r.complementarity / primal_tolerance);
  };
  if (scaled(with_iterate) < scaled(certificate->residuals)) {
    certificate->multipliers.swap(iterate_estimate);
    certificate->residuals = with_iterate;
  }
}

}  // namespace proxnlp::internal
