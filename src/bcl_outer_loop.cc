#include "bcl_outer_loop.h"

#include <algorithm>
#include <cmath>

#include "inf_norm.h"

namespace proxnlp::internal {

BclOuterLoop::BclOuterLoop(const OuterLoopOptions& options,
                           const Vector& lambda0, const Vector& x0)
    : options_(options) {
  subproblem_.mu = options_.mu_init;
  subproblem_.lambda_e = lambda0;
  subproblem_.x_e = x0;
  shifted_.resize(lambda0.size());
  projected_shift_.resize(lambda0.size());
  ResetTolerances();
}

void BclOuterLoop::ResetTolerances() {
  eta_ = std::max(options_.eta_init * std::pow(subproblem_.mu, 0.1),
                  options_.primal_tolerance);
  omega_ = std::max(options_.omega_init * subproblem_.mu,
                    options_.scaled_dual_tolerance);
}

BclOuterLoop::Outcome BclOuterLoop::Update(const ConstraintProjector& projector,
                                           const Vector& c,
                                           const Vector& estimate,
                                           const Vector& x) {
  ++num_outer_iterations_;
  double& mu = subproblem_.mu;
  shifted_ = c + mu * estimate;
  projector.Prox(shifted_, mu, &projected_shift_);
  projected_shift_ -= c;
  const double progress = InfNorm(projected_shift_);
  const double previous_progress = last_progress_;
  last_progress_ = progress;
  if (progress <= eta_) {
    subproblem_.lambda_e = estimate;
    eta_ = std::max(eta_ * std::pow(mu, options_.eta_exponent),
                    options_.primal_tolerance);
    omega_ = std::max(omega_ * std::pow(mu, options_.omega_exponent),
                      options_.scaled_dual_tolerance);
    subproblem_.x_e = x;
    floor_update_tried_ = false;
    // With μ fixed the multiplier iteration converges only linearly, at a
    // rate proportional to μ; shrinking μ on success too makes it
    // superlinear.
    mu = std::max(mu * options_.mu_success_factor, options_.mu_min);
    return Outcome::kAccepted;
  }
  if (progress <= options_.mu_keep_progress_ratio * previous_progress) {
    // The constraints improved fast at this μ: the multiplier update is
    // working, so keep μ (shrinking it only worsens conditioning) and the
    // tolerances.
    subproblem_.lambda_e = estimate;
    subproblem_.x_e = x;
    floor_update_tried_ = false;
    return Outcome::kMultipliersUpdated;
  }
  if (mu > options_.mu_min) {
    mu = std::max(mu * options_.mu_update_factor, options_.mu_min);
    ResetTolerances();
    return Outcome::kPenaltyIncreased;
  }
  // A solved subproblem has c = μ(λ − λ_e): at the floor only a new λ_e
  // moves it. Once: where the multipliers do not exist (a constraint
  // qualification fails at the solution) such updates make them grow
  // without end while the violation barely falls.
  if (!floor_update_tried_) {
    floor_update_tried_ = true;
    subproblem_.lambda_e = estimate;
    subproblem_.x_e = x;
    return Outcome::kMultipliersUpdatedAtPenaltyFloor;
  }
  return Outcome::kAtPenaltyFloor;
}

}  // namespace proxnlp::internal
