// The minimizer's settings, one struct per stage. The preprocessor
// translates Solver::Options into them once per Solve
// (TranslateMinimizerOptions); no stage reads Solver::Options itself.

#ifndef PROXNLP_SRC_MINIMIZER_OPTIONS_H_
#define PROXNLP_SRC_MINIMIZER_OPTIONS_H_

#include <vector>

#include "infeasibility_detector.h"
#include "kkt_solver.h"
#include "line_search.h"
#include "proxnlp/iteration_callback.h"

namespace proxnlp::internal {

// The BCL outer loop (bcl_outer_loop.h).
struct OuterLoopOptions {
  double mu_init = 1e-2;
  double mu_min = 1e-9;
  double mu_update_factor = 0.01;
  double mu_success_factor = 0.03;
  double mu_keep_progress_ratio = 0.25;
  double eta_init = 1.0;
  double omega_init = 10.0;
  double eta_exponent = 0.9;
  double omega_exponent = 1.0;
  // The floors of η and ω: the final tolerances, ω's in the units of the
  // scaled objective.
  double primal_tolerance = 1e-6;
  double scaled_dual_tolerance = 1e-6;
  // The user's dual tolerance, for the infeasibility test at μ_min.
  double dual_tolerance = 1e-6;
  // Iterations without progress near ω after which a subproblem counts as
  // solved (subproblem_stall.h); 0: never.
  int max_num_stalled_inner_iterations = 10;
  // The proximal weight ρ: its centre x_e moves with every multiplier
  // update, which the outer loop must know (see BclOuterLoop).
  double rho = 0.0;
};

// The Newton step (newton_step.h, active_set_refinement.h).
struct NewtonStepOptions {
  double rho = 0.0;
  double max_step_to_iterate_ratio = 1e3;
  double min_step_regularization = 1e-4;
  double regularization_floor_drop_ratio = 1.5;
  double max_regularization = 1e10;
  int max_num_active_set_iterations = 5;
  int max_num_active_set_changes = 20;
  int max_num_binding_set_resolves = 10;
};

// The search along the step (step_search.h).
struct StepSearchOptions {
  LineSearchOptions line_search;
  int nonmonotone_memory = 4;
  // line_search.max_bends > 0: second-order corrections are tried.
};

// How the solve ends (termination.h).
struct TerminationOptions {
  int max_num_iterations = 200;
  double max_solver_time_in_seconds = 1e9;
  double primal_tolerance = 1e-6;
  double dual_tolerance = 1e-6;
  double function_tolerance = 1e-6;
  double parameter_tolerance = 1e-8;
  double gradient_tolerance = 1e-10;
  bool progress_to_stdout = false;
  std::vector<IterationCallback*> callbacks;
};

struct MinimizerOptions {
  OuterLoopOptions outer_loop;
  NewtonStepOptions newton_step;
  StepSearchOptions step_search;
  TerminationOptions termination;
  InfeasibilityDetectorOptions infeasibility;
  double rho = 0.0;
  bool hard_parameter_bounds = true;
  bool quasi_newton = false;
  // Write the iterate into the user's parameter blocks before each callback.
  bool update_state_every_iteration = false;
};

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_MINIMIZER_OPTIONS_H_
