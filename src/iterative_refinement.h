// Iterative refinement of a solution of K x = −rhs computed with a factor of
// K: x ← x − K⁻¹(K x + rhs), repeated while it helps. Every KKT solver
// refines its step this way (kkt_solver_base.h says against which K).

#ifndef PROXNLP_SRC_ITERATIVE_REFINEMENT_H_
#define PROXNLP_SRC_ITERATIVE_REFINEMENT_H_

#include "Eigen/Core"
#include "function_ref.h"

namespace proxnlp::internal {

struct RefinementResult {
  // Corrections accepted.
  int num_steps = 0;
  // ‖K x + rhs‖∞ of the returned x.
  double residual_norm = 0.0;
};

// multiply(v, out): out = K v. solve(b): b ← K⁻¹ b with the factor, false on
// failure. Stops when ‖K x + rhs‖∞ ≤ relative_tolerance · (1 + ‖rhs‖∞),
// after max_num_steps corrections, when the solve fails, or when a
// correction does not reduce the residual; `solution` is then the best
// iterate. Keeping the best matters: refinement in working precision can
// stall, and with a badly conditioned factor (an unpivoted LDLᵀ, or a
// condensed matrix standing in for K) a correction can make the residual
// grow. rhs must not be empty.
// The vectors of one refinement, kept by a caller that refines every
// solve so that none allocates once the sizes have been seen.
struct RefinementWorkspace {
  Eigen::VectorXd residual;
  Eigen::VectorXd candidate;
  Eigen::VectorXd candidate_residual;
};

RefinementResult RefineSolution(
    FunctionRef<void(const Eigen::VectorXd&, Eigen::VectorXd*)> multiply,
    FunctionRef<bool(Eigen::VectorXd*)> solve, const Eigen::VectorXd& rhs,
    double relative_tolerance, int max_num_steps, Eigen::VectorXd* solution,
    RefinementWorkspace* workspace = nullptr);

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_ITERATIVE_REFINEMENT_H_
