// The bound-constrained-Lagrangian (BCL) outer loop of the ProxNLP paper:
// the penalty μ, the multiplier estimate λ_e and the proximal centre x_e
// that define each subproblem, and the tolerances η (constraint progress)
// and ω (subproblem stationarity) that say when a subproblem is solved
// well enough to update them.

#ifndef PROXNLP_SRC_BCL_OUTER_LOOP_H_
#define PROXNLP_SRC_BCL_OUTER_LOOP_H_

#include <limits>

#include "Eigen/Core"
#include "constraint_projector.h"
#include "merit_function.h"
#include "minimizer_options.h"

namespace proxnlp::internal {

class BclOuterLoop {
 public:
  using Vector = Eigen::VectorXd;

  // The first subproblem: μ = mu_init, λ_e = lambda0, x_e = x0.
  BclOuterLoop(const OuterLoopOptions& options, const Vector& lambda0,
               const Vector& x0);

  const Subproblem& subproblem() const { return subproblem_; }
  double mu() const { return subproblem_.mu; }
  double eta() const { return eta_; }
  double omega() const { return omega_; }
  bool at_mu_min() const { return !(subproblem_.mu > options_.mu_min); }
  int num_outer_iterations() const { return num_outer_iterations_; }

  enum class Outcome {
    // The constraints improved by η: λ_e ← estimate, x_e ← x, the
    // tolerances tighten and μ shrinks by mu_success_factor.
    kAccepted,
    // They failed the η test but improved fast (mu_keep_progress_ratio):
    // λ_e ← estimate, x_e ← x, μ and the tolerances kept.
    kMultipliersUpdated,
    // They did not improve: μ shrinks by mu_update_factor and the
    // tolerances are reset for it.
    kPenaltyIncreased,
    // μ is at mu_min and the constraints did not improve: the first-order
    // multiplier update, the one step left, λ_e ← estimate, x_e ← x (μ and
    // the tolerances kept). Tried once: the next outer iteration accepts
    // its multipliers only by the tests above.
    kMultipliersUpdatedAtPenaltyFloor,
    // Nothing changed: μ is at mu_min, the constraints did not improve, and
    // the multiplier update at the floor was tried since the last success.
    kAtPenaltyFloor,
  };

  // One outer iteration at x, whose constraints are c, with the multiplier
  // estimate `estimate` (a subproblem solved to ω). The progress measure is
  // ‖c − prox_{μh}(c + μ estimate)‖∞.
  Outcome Update(const ConstraintProjector& projector, const Vector& c,
                 const Vector& estimate, const Vector& x);

 private:
  void ResetTolerances();

  const OuterLoopOptions options_;
  Subproblem subproblem_;
  double eta_ = 0.0;
  double omega_ = 0.0;
  // The progress measure at the last outer iteration.
  double last_progress_ = std::numeric_limits<double>::infinity();
  int num_outer_iterations_ = 0;
  // kMultipliersUpdatedAtPenaltyFloor was returned since the last
  // kAccepted or kMultipliersUpdated.
  bool floor_update_tried_ = false;
  // Update's c + μ·estimate and its prox (members, so that an update
  // allocates nothing).
  Vector shifted_;
  Vector projected_shift_;
};

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_BCL_OUTER_LOOP_H_
