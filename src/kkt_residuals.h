// The original problem's KKT residuals at an iterate, and the choice of the
// multiplier estimate that certifies it. Two estimates are at hand: λ⁺ =
// Π_N(c + μλ_e)/μ and the dual iterate λ. λ⁺ is exact in the limit but
// carries the rounding error of c amplified by 1/μ, which dominates once μ
// is tiny; λ is smooth. The better certificate is reported; both are
// checked in full. With hard bounds each estimate takes the bound
// multipliers that match it.

#ifndef PROXNLP_SRC_KKT_RESIDUALS_H_
#define PROXNLP_SRC_KKT_RESIDUALS_H_

#include "Eigen/Core"
#include "constraint_projector.h"
#include "evaluator.h"
#include "hard_bounds.h"
#include "nlp_scaling.h"

namespace proxnlp::internal {

// In the user's units, without the proximal term.
struct KktResiduals {
  double dual = 0.0;             // ‖∇F + Jᵀλ‖∞
  double complementarity = 0.0;  // ‖c − prox_h(c + λ)‖∞ (Π_C for indicators)
};

struct KktCertificate {
  KktResiduals residuals;
  // The certifying estimate, of the scaled problem.
  Eigen::VectorXd multipliers;
};

// The residuals of the evaluator's point for the estimate λ (scaled
// problem's), c being the scaled constraints there.
// The vectors ComputeKktResiduals and ChooseKktCertificate work in, kept by
// a caller that computes them every iteration so that none allocates.
struct KktWorkspace {
  Eigen::VectorXd lagrangian_gradient;
  Eigen::VectorXd user_c;
  Eigen::VectorXd user_lambda;
  Eigen::VectorXd projected;
  Eigen::VectorXd iterate_estimate;
};

KktResiduals ComputeKktResiduals(const Evaluator& evaluator,
                                 const ConstraintProjector& projector,
                                 const NlpScaling& scaling,
                                 const Eigen::VectorXd& c,
                                 const Eigen::VectorXd& lambda,
                                 KktWorkspace* workspace = nullptr);

// The better of λ⁺ (`plus`) and λ (`lambda`) at the evaluator's point x,
// measured by max(dual/dual_tolerance, complementarity/primal_tolerance);
// λ⁺ on ties and without constraint rows.
KktCertificate ChooseKktCertificate(
    const Evaluator& evaluator, const ConstraintProjector& projector,
    const NlpScaling& scaling, const HardBounds& bounds,
    const Eigen::VectorXd& x, const Eigen::VectorXd& c,
    const Eigen::VectorXd& plus, const Eigen::VectorXd& lambda,
    double primal_tolerance, double dual_tolerance);

// The same into `certificate`, with the caller's workspace.
void ChooseKktCertificate(const Evaluator& evaluator,
                          const ConstraintProjector& projector,
                          const NlpScaling& scaling, const HardBounds& bounds,
                          const Eigen::VectorXd& x, const Eigen::VectorXd& c,
                          const Eigen::VectorXd& plus,
                          const Eigen::VectorXd& lambda,
                          double primal_tolerance, double dual_tolerance,
                          KktWorkspace* workspace,
                          KktCertificate* certificate);

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_KKT_RESIDUALS_H_
