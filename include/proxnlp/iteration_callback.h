/// \file
/// proxnlp: per-iteration log and user callbacks.

#ifndef PROXNLP_ITERATION_CALLBACK_H_
#define PROXNLP_ITERATION_CALLBACK_H_

#include "ceres/iteration_callback.h"

namespace proxnlp {

/// What a callback returns: ceres::SOLVER_CONTINUE, ceres::SOLVER_ABORT
/// (Solve ends with USER_FAILURE) or ceres::SOLVER_TERMINATE_SUCCESSFULLY
/// (Solve ends with USER_SUCCESS).
using CallbackReturnType = ceres::CallbackReturnType;

/// State after one Newton iteration (iteration 0 is the starting point).
struct IterationSummary {
  /// Newton iteration counter, over all outer iterations.
  int iteration = 0;
  /// BCL outer iteration this Newton iteration belongs to.
  int outer_iteration = 0;
  /// F(x) at the new iterate.
  double cost = 0.0;
  /// Value of the pdAL merit function at the new iterate (of the scaled
  /// problem when Solver::Options::Expert::objective_scaling_max_gradient
  /// applies).
  double merit = 0.0;
  /// ∞-norm of the constraint violation c(x) − Π_C(c(x)) (bounds included).
  double primal_infeasibility = 0.0;
  /// ∞-norm of the Lagrangian gradient ∇F + Jᵀλ in tangent space.
  double dual_infeasibility = 0.0;
  /// ∞-norm of the step dx (tangent space) actually taken.
  double step_norm = 0.0;
  /// Line-search step length accepted (1 is the full Newton step).
  double step_size = 0.0;
  /// Primal regularisation δ added to the Hessian by inertia correction.
  double regularization = 0.0;
  /// Penalty parameter μ of the augmented Lagrangian.
  double mu = 0.0;
  /// Number of merit evaluations the line search used.
  int line_search_evaluations = 0;
  /// Wall time of this iteration.
  double iteration_time_in_seconds = 0.0;
  /// Wall time since Solve was called.
  double cumulative_time_in_seconds = 0.0;
};

/// Called after every Newton iteration (and once at the starting point),
/// including the iterate that converges, whose answer is ignored. The
/// iterate is not written back to the user's parameter blocks during the
/// solve; use the summary.
class IterationCallback {
 public:
  virtual ~IterationCallback() = default;
  /// Sees the state after an iteration. Returning ceres::SOLVER_CONTINUE
  /// goes on; the other values end the solve (see CallbackReturnType).
  virtual CallbackReturnType operator()(const IterationSummary& summary) = 0;
};

}  // namespace proxnlp

#endif  // PROXNLP_ITERATION_CALLBACK_H_
