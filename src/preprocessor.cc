#include "preprocessor.h"

#include <algorithm>

#include "bound_projection.h"
#include "constraint_projector.h"
#include "elimination_group.h"
#include "finite_difference_hessian.h"
#include "hard_bounds.h"
#include "linear_solver_ordering.h"
#include "problem_impl.h"

namespace proxnlp::internal {
namespace {

void FillProblemCounts(const Program& program, Solver::Summary* summary) {
  summary->num_parameter_blocks = static_cast<int>(program.variables.size());
  summary->num_parameters = program.num_ambient;
  summary->num_effective_parameters = program.num_tangent;
  summary->num_residual_blocks =
      static_cast<int>(program.residual_blocks.size());
  summary->num_residuals = program.num_residuals;
  summary->num_objective_terms =
      static_cast<int>(program.objective_terms.size());
  summary->num_constraint_blocks = program.num_user_constraint_blocks;
  summary->num_constraints = program.num_constraints;
  summary->num_equality_constraints = program.num_equality_constraints;
  summary->num_inequality_constraints = program.num_inequality_constraints;
  summary->num_bound_constraints = program.num_bound_constraints;
}

// Where each block's second-order term comes from (bounds are linear and not
// counted).
void FillHessianCounts(const Program& program, HessianApproximation hessian,
                       Solver::Summary* summary) {
  summary->num_exact_hessian_blocks = 0;
  summary->num_finite_difference_hessian_blocks = 0;
  summary->num_gauss_newton_hessian_blocks = 0;
  if (hessian == HessianApproximation::BFGS) return;
  for (const auto* list : {&program.residual_blocks, &program.constraint_blocks,
                           &program.objective_terms}) {
    for (const FunctionBlock& block : *list) {
      if (block.kind == FunctionKind::kBound) continue;
      const SecondOrderSource source = hessian == HessianApproximation::EXACT
                                           ? block.second_order_source
                                           : SecondOrderSource::kNone;
      switch (source) {
        case SecondOrderSource::kExact:
          ++summary->num_exact_hessian_blocks;
          break;
        case SecondOrderSource::kFiniteDifferences:
          ++summary->num_finite_difference_hessian_blocks;
          break;
        case SecondOrderSource::kNone:
          ++summary->num_gauss_newton_hessian_blocks;
          break;
      }
    }
  }
}

KktSolverOptions TranslateKktSolverOptions(const Solver::Options& options,
                                           LinearSolverType type) {
  KktSolverOptions kkt;
  kkt.type = type;
  kkt.min_regularization = options.expert.min_regularization;
  kkt.max_regularization = options.expert.max_regularization;
  kkt.regularization_increase_factor =
      options.expert.regularization_increase_factor;
  kkt.max_num_refinement_steps = options.expert.max_num_refinement_steps;
  return kkt;
}

// The multipliers kept in the problem's constraint blocks (from SetMultipliers
// or the last Solve), one per row; bound rows start at 0.
Eigen::VectorXd GatherMultipliers(const Program& program) {
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(program.num_constraints);
  for (const FunctionBlock& block : program.constraint_blocks) {
    if (block.source == nullptr) continue;
    const std::vector<double>& multipliers = block.source->multipliers();
    for (int k = 0; k < block.num_rows; ++k) {
      lambda[block.row_offset + k] = multipliers[k];
    }
  }
  return lambda;
}

// Reuses `kept` when it serves `program` with the same options (true), or
// replaces it by a structure built for `program` (false). On a failure to
// build, `kept` is left null and `error` says why.
bool KeepOrBuildStructure(Program program,
                          const EvaluatorOptions& evaluator_options,
                          const KktSolverOptions& kkt_options,
                          std::unique_ptr<SolveStructure>* kept,
                          std::string* error) {
  if (*kept != nullptr &&
      SameEvaluatorOptions((*kept)->evaluator_options, evaluator_options) &&
      SameKktSolverOptions((*kept)->kkt_options, kkt_options) &&
      (*kept)->Serves(program)) {
    (*kept)->evaluator->StartSolve();
    (*kept)->kkt_solver->StartSolve();
    return true;
  }
  // Whatever was kept no longer serves; it goes before a new one is built.
  kept->reset();
  auto built = std::make_unique<SolveStructure>(std::move(program));
  built->evaluator_options = evaluator_options;
  built->kkt_options = kkt_options;
  built->evaluator =
      std::make_unique<Evaluator>(built->program, evaluator_options);
  built->kkt_solver =
      KktSolver::Create(kkt_options, built->evaluator->hessian(),
                        built->evaluator->jacobian(), error);
  if (built->kkt_solver != nullptr) *kept = std::move(built);
  return false;
}

// The first μ of a warm start. The first subproblem's multiplier estimate
// λ0 + c/μ moves the given multipliers by c(x0)/μ: μ0 = ‖c(x0)‖/‖λ0‖
// keeps that move within their size, trusting them as far as the start is
// feasible, clamped to [warm_start_mu_init, mu_init] for conditioning.
// `unscaled_c0` is c(x0) before the constraint scales; without it (no
// evaluation at x0 was needed for the scaling), the floor.
double WarmStartMu(const Solver::Options& options, const Program& program,
                   const NlpScaling& scaling, const Eigen::VectorXd& lambda0,
                   const Eigen::VectorXd* unscaled_c0) {
  double mu0 = options.warm_start_mu_init;
  if (unscaled_c0 != nullptr) {
    Eigen::VectorXd c = *unscaled_c0;
    if (scaling.constraint_scales().size() > 0) {
      c.array() *= scaling.constraint_scales().array();
    }
    mu0 = ConstraintProjector(program).Violation(c) /
          lambda0.lpNorm<Eigen::Infinity>();
  }
  return std::clamp(mu0, std::min(options.warm_start_mu_init, options.mu_init),
                    options.mu_init);
}

}  // namespace

MinimizerOptions TranslateMinimizerOptions(const Solver::Options& options,
                                           const NlpScaling& scaling) {
  const Solver::Options::Expert& expert = options.expert;
  MinimizerOptions out;

  OuterLoopOptions& outer = out.outer_loop;
  outer.mu_init = options.mu_init;
  outer.mu_min = expert.mu_min;
  outer.mu_update_factor = expert.mu_update_factor;
  outer.mu_success_factor = expert.mu_success_factor;
  outer.mu_keep_progress_ratio = expert.mu_keep_progress_ratio;
  outer.eta_init = expert.eta_init;
  outer.omega_init = expert.omega_init;
  outer.eta_exponent = expert.eta_exponent;
  outer.omega_exponent = expert.omega_exponent;
  outer.max_num_stalled_inner_iterations =
      expert.max_num_stalled_inner_iterations;
  outer.primal_tolerance = options.primal_tolerance;
  outer.scaled_dual_tolerance = scaling.ToScaledDual(options.dual_tolerance);
  outer.dual_tolerance = options.dual_tolerance;
  outer.rho = options.rho;

  NewtonStepOptions& newton = out.newton_step;
  newton.rho = options.rho;
  newton.max_step_to_iterate_ratio = expert.max_step_to_iterate_ratio;
  newton.min_step_regularization = expert.min_step_regularization;
  newton.regularization_floor_drop_ratio =
      expert.regularization_floor_drop_ratio;
  newton.max_regularization = expert.max_regularization;
  newton.max_num_active_set_iterations = expert.max_num_active_set_iterations;
  newton.max_num_active_set_changes = expert.max_num_active_set_changes;
  newton.max_num_binding_set_resolves = expert.max_num_binding_set_resolves;

  StepSearchOptions& search = out.step_search;
  search.line_search.armijo_c1 =
      options.line_search_sufficient_function_decrease;
  search.line_search.min_contraction = options.max_line_search_step_contraction;
  search.line_search.max_contraction = options.min_line_search_step_contraction;
  search.line_search.min_step_size = options.min_line_search_step_size;
  search.line_search.max_bends = expert.max_num_second_order_corrections;
  search.nonmonotone_memory = expert.line_search_nonmonotone_memory;

  TerminationOptions& termination = out.termination;
  termination.max_num_iterations = options.max_num_iterations;
  termination.max_solver_time_in_seconds = options.max_solver_time_in_seconds;
  termination.primal_tolerance = options.primal_tolerance;
  termination.dual_tolerance = options.dual_tolerance;
  termination.function_tolerance = options.function_tolerance;
  termination.parameter_tolerance = options.parameter_tolerance;
  termination.gradient_tolerance = options.gradient_tolerance;
  termination.progress_to_stdout = options.minimizer_progress_to_stdout;
  termination.callbacks = options.callbacks;

  out.infeasibility.primal_tolerance = options.primal_tolerance;
  out.infeasibility.mu_min = expert.mu_min;
  out.rho = options.rho;
  out.hard_parameter_bounds = options.hard_parameter_bounds;
  out.quasi_newton =
      options.hessian_approximation == HessianApproximation::BFGS;
  out.update_state_every_iteration = options.update_state_every_iteration;
  return out;
}

LinearSolverType ResolveLinearSolverType(const Solver::Options& options,
                                         const Program& program) {
  if (options.linear_solver_type != LinearSolverType::AUTO) {
    return options.linear_solver_type;
  }
  const bool quasi_newton =
      options.hessian_approximation == HessianApproximation::BFGS;
  if (quasi_newton || program.num_tangent + program.num_constraints <=
                          options.expert.max_dense_kkt_size) {
    return LinearSolverType::DENSE_LDLT;
  }
  // Schur elimination pays when the reduced system is a small part of the
  // whole (bundle adjustment: the cameras); a pose graph or a trajectory
  // eliminates at most about half of its blocks, and the reduced system
  // then has more fill than the condensed matrix itself. A problem whose
  // blocks are all eliminable has no reduced system to speak of and keeps
  // the plain Cholesky.
  constexpr double kMinSchurEliminatedFraction = 0.8;
  // A user's ordering asks for the Schur solve.
  if (options.linear_solver_ordering != nullptr) {
    return LinearSolverType::SPARSE_SCHUR;
  }
  const int eliminable = EliminableTangentSize(program);
  return eliminable < program.num_tangent &&
                 eliminable >= kMinSchurEliminatedFraction * program.num_tangent
             ? LinearSolverType::SPARSE_SCHUR
             : LinearSolverType::SPARSE_CHOLESKY;
}

bool Preprocess(const Solver::Options& options, Problem* problem,
                PreprocessedProblem* out, Solver::Summary* summary,
                std::string* error) {
  std::string reason;
  if (!options.IsValid(&reason)) {
    *error = "Invalid options: " + reason;
    return false;
  }
  if (!problem->IsValid(&reason)) {
    *error = "Invalid problem: " + reason;
    return false;
  }
  Program program;
  if (!BuildProgram(problem, &program, &reason)) {
    *error = "Invalid problem: " + reason;
    return false;
  }
  if (options.hessian_approximation == HessianApproximation::EXACT) {
    AddFiniteDifferenceHessians(
        options.expert.finite_difference_residual_hessians, &program);
  }
  FillProblemCounts(program, summary);
  FillHessianCounts(program, options.hessian_approximation, summary);
  out->linear_solver_type = ResolveLinearSolverType(options, program);
  summary->linear_solver_type_used = out->linear_solver_type;
  summary->num_threads_used = options.num_threads;

  EvaluatorOptions evaluator_options;
  evaluator_options.hessian_approximation = options.hessian_approximation;
  evaluator_options.num_threads = options.num_threads;
  evaluator_options.dense_hessian =
      options.hessian_approximation == HessianApproximation::BFGS;
  KktSolverOptions kkt_options =
      TranslateKktSolverOptions(options, out->linear_solver_type);
  if (out->linear_solver_type == LinearSolverType::SPARSE_SCHUR &&
      options.linear_solver_ordering != nullptr &&
      !EliminatedColumnsOfOrdering(*options.linear_solver_ordering, program,
                                   &kkt_options.eliminated_columns,
                                   &reason)) {
    *error = "Invalid options: " + reason;
    return false;
  }
  std::unique_ptr<SolveStructure>& kept =
      ProblemAccess::Impl(*problem).solve_structure();
  out->structure_reused = KeepOrBuildStructure(
      std::move(program), evaluator_options, kkt_options, &kept, &reason);
  if (kept == nullptr) {
    *error = "Linear solver setup failed: " + reason;
    return false;
  }
  summary->structure_reused = out->structure_reused;
  const KktSolver::Elimination elimination = kept->kkt_solver->elimination();
  summary->num_eliminated_blocks = elimination.num_blocks;
  summary->num_eliminated_parameters = elimination.num_columns;
  out->structure = kept.get();
  const Program& kept_program = kept->program;
  Evaluator& evaluator = *kept->evaluator;

  // Start inside the parameter bounds (Euclidean variables), where the
  // functions are meant to be evaluated, hard or not.
  out->user_state.resize(kept_program.num_ambient);
  GatherState(kept_program, out->user_state.data());
  out->x0 = out->user_state;
  BoundProjection(kept_program).Project(&out->x0);
  out->lambda0 = GatherMultipliers(kept_program);
  HardBounds(kept_program, options.hard_parameter_bounds).ZeroRows(&out->lambda0);

  NlpScalingOptions scaling_options;
  scaling_options.objective_max_gradient =
      options.expert.objective_scaling_max_gradient;
  scaling_options.constraint_max_gradient =
      options.expert.constraint_scaling_max_gradient;
  // The evaluator holds c(x0) (unscaled) once the scaling is decided.
  bool evaluated_at_x0 = false;
  if (NlpScaling::MayApply(scaling_options, kept_program)) {
    evaluated_at_x0 = true;
    if (!evaluator.EvaluateDerivatives(out->x0.data(), out->lambda0, &reason)) {
      *error = "Evaluation at the initial point failed: " + reason;
      return false;
    }
    out->scaling = NlpScaling::Compute(
        scaling_options, kept_program,
        ConstraintProjector(kept_program).has_penalties(),
        evaluator.gradient(), evaluator.jacobian());
    evaluator.set_objective_scale(out->scaling.objective_scale());
    if (out->scaling.constraint_scales().size() > 0) {
      evaluator.set_constraint_scales(out->scaling.constraint_scales());
    }
    out->lambda0 = out->scaling.ToScaledMultipliers(out->lambda0);
    out->start_evaluated = out->scaling.objective_scale() == 1.0 &&
                           out->scaling.constraint_scales().size() == 0;
  }
  summary->objective_scale = out->scaling.objective_scale();
  summary->num_scaled_constraints = out->scaling.num_scaled_constraints();
  summary->min_constraint_scale = out->scaling.min_constraint_scale();
  out->options = TranslateMinimizerOptions(options, out->scaling);
  out->warm_start =
      out->lambda0.size() > 0 && out->lambda0.lpNorm<Eigen::Infinity>() > 0.0;
  if (out->warm_start) {
    out->options.outer_loop.mu_init = WarmStartMu(
        options, kept_program, out->scaling, out->lambda0,
        evaluated_at_x0 ? &evaluator.constraints() : nullptr);
  }
  summary->warm_start = out->warm_start;
  return true;
}

}  // namespace proxnlp::internal
