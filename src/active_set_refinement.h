// Active-set rounds on the Newton step. The Newton system linearises Π_N at
// s = c + μλ_e, so a constraint that is inactive at s is ignored by the
// step even when the step crosses it (and one about to be left is still
// held), and the line search then cuts the step at the kink. Here the
// active set is re-read at the step's linearised end s + J dx and the step
// re-solved, until the set repeats: a primal-dual active-set iteration on
// the piecewise-quadratic model of the merit, which places the step much as
// SQP's QP would (docs/algorithm.md).

#ifndef PROXNLP_SRC_ACTIVE_SET_REFINEMENT_H_
#define PROXNLP_SRC_ACTIVE_SET_REFINEMENT_H_

#include <vector>

#include "Eigen/Core"
#include "merit_function.h"
#include "minimizer_options.h"
#include "newton_step.h"

namespace proxnlp::internal {

// The vectors RefineActiveSet works in, kept by the minimizer so that a
// Newton iteration allocates nothing once the sizes are known.
struct ActiveSetWorkspace {
  Eigen::VectorXd first_dx;
  Eigen::VectorXd first_dlambda;
  std::vector<bool> model_active;
  std::vector<bool> next_active;
  Eigen::VectorXd shift;
  Eigen::VectorXd predicted;
  Eigen::VectorXd normal;
  Eigen::VectorXd plus;
  Eigen::VectorXd r_x;
  Eigen::VectorXd r_lambda;
  Eigen::VectorXd residual_multipliers;
  Eigen::VectorXd round_dx;
  Eigen::VectorXd round_dlambda;
  Eigen::VectorXd j_dx;
  Eigen::VectorXd h_dx;
};

// Re-solves the step (dx, dλ) that `newton` computed at `iterate` (whose
// factorisation its solver still holds) with the active set read at its
// linearised end, up to options.max_num_active_set_iterations times: by
// GMRES with that factorisation, or, when GMRES does not converge, by a new
// factorisation for the round's active set (which `newton` then keeps).
// Blocks with a dense Π_N Jacobian are not refined. The result is a descent
// direction of the merit; otherwise the step is left as it was.
void RefineActiveSet(const NewtonStepOptions& options, NewtonStep* newton,
                     const MeritFunction& merit, const Subproblem& subproblem,
                     const Iterate& iterate, Eigen::VectorXd* dx,
                     Eigen::VectorXd* dlambda,
                     ActiveSetWorkspace* workspace = nullptr);

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_ACTIVE_SET_REFINEMENT_H_
