/// \file
/// proxnlp: solver options, summary and the Solve entry point.

#ifndef PROXNLP_SOLVER_H_
#define PROXNLP_SOLVER_H_

#include <memory>
#include <string>
#include <vector>

#include "ceres/ordered_groups.h"

#include "proxnlp/iteration_callback.h"
#include "proxnlp/problem.h"
#include "proxnlp/types.h"

namespace proxnlp {

/// Namespace-like holder of the solver's Options and Summary, as
/// ceres::Solver is.
struct Solver {
  /// The solver's settings. Every field has a default suitable for most
  /// problems. IsValid names the first rule a set of options breaks.
  struct Options {
    /// The algorithm's internal constants: the inertia-correction ladder,
    /// the BCL update rules, the active-set rounds, the scaling thresholds.
    /// Their defaults are what docs/algorithm.md's tuning history measured
    /// best; change them to study the method, not to make a problem solve
    /// (see docs/options_and_statuses.md, "Expert options").
    struct Expert {
      // --- Scaling ----------------------------------------------------------

      /// Objective scaling, as IPOPT's nlp_scaling_max_gradient: when the
      /// problem has constraint rows and ‖∇F(x₀)‖∞ exceeds this, the solver
      /// works on s·F with s = objective_scaling_max_gradient / ‖∇F(x₀)‖∞
      /// (multipliers scale with it). Everything reported, and every
      /// tolerance, stays in the user's units. Not applied with
      /// L1PenaltySet blocks. 0 (the default) disables it: at 100 the
      /// double-pendulum swing-up needs more iterations, since a smaller
      /// objective against the same μ makes the penalty stiffer.
      double objective_scaling_max_gradient = 0.0;
      /// Constraint scaling, as IPOPT's gradient-based scaling: each output
      /// i of a constraint block whose set IsInvariantUnderRowScaling
      /// (equality and inequality blocks) with ‖∇c_i(x₀)‖∞ above this is
      /// multiplied by d_i = constraint_scaling_max_gradient / ‖∇c_i(x₀)‖∞
      /// inside the solver, so that one steep row does not take the whole
      /// penalty. The problem is unchanged; violations, multipliers and
      /// primal_tolerance stay in the user's units. 0 disables it.
      double constraint_scaling_max_gradient = 100.0;

      // --- Linear algebra ---------------------------------------------------

      /// With LinearSolverType::AUTO, problems with at most this many
      /// tangent variables plus constraint outputs use DENSE_LDLT, larger
      /// ones SPARSE_SCHUR or SPARSE_CHOLESKY (LinearSolverType::AUTO).
      int max_dense_kkt_size = 200;
      /// Smallest nonzero regularisation δ, added to the Hessian when the
      /// KKT matrix shows it is not positive definite on the constraints'
      /// null space. Each iteration first tries δ = 0, then a third of the
      /// previous δ (this value when that is smaller), then larger ones.
      double min_regularization = 1e-8;
      /// Largest δ; beyond it the step is a numerical breakdown (FAILURE).
      double max_regularization = 1e10;
      /// Factor by which δ grows while the KKT inertia is wrong (the first
      /// increase is ×100 when the previous iteration needed no δ).
      double regularization_increase_factor = 10.0;
      /// Iterative-refinement steps on each Newton system (against the
      /// matrix actually factored, K(δ); see docs/algorithm.md).
      int max_num_refinement_steps = 5;

      // --- Newton step ------------------------------------------------------

      /// With HessianApproximation::EXACT, residual blocks whose function is
      /// not a SecondOrderFunction get their second-order term
      /// Σ_k ρ′ r_k ∇²r_k by finite differences of their Jacobians, as
      /// constraint blocks and objective terms always do, instead of
      /// Gauss–Newton. Off by default: it costs two Jacobian evaluations per
      /// parameter of the block per iteration, and on least-squares problems
      /// Gauss–Newton is usually the better trade (see docs/algorithm.md,
      /// "Second derivatives of any CostFunction").
      bool finite_difference_residual_hessians = false;
      /// A Newton step longer than this × max(1, ‖x‖∞) is solved again with
      /// more regularisation (at least min_step_regularization, then ×10),
      /// which bends it towards steepest descent, like a trust region.
      double max_step_to_iterate_ratio = 1e3;
      /// The first δ of those re-solves, and the floor of the
      /// regularisation memory after a step the line search cut below 0.1.
      double min_step_regularization = 1e-4;
      /// The regularisation memory is Levenberg–Marquardt-like damping: it
      /// grows after a step the line search cut and decays ÷10 after a full
      /// one. A full step whose merit decrease is at least this many times
      /// the decrease the Newton model predicted (half the merit's slope
      /// along it) drops it at once: the merit is nearly linear along the
      /// step, so the damping, not the model, was what kept the step
      /// short. Infinity disables the drop.
      double regularization_floor_drop_ratio = 1.5;
      /// The Newton step linearises the constraints' projections at the
      /// current point, so a constraint the step crosses is seen only by
      /// the line search, which then cuts the step at the kink. With k > 0
      /// the step is re-solved, up to k times, with the active set read at
      /// the step's linearised end, until that set repeats: a primal-dual
      /// active-set iteration on the piecewise-quadratic model of the
      /// merit, which places the step much as an SQP step would. Each round
      /// is solved by GMRES preconditioned with the step's own
      /// factorisation (no new factorisation). 0 solves once. Not applied
      /// to blocks with a non-diagonal projection Jacobian (cones).
      int max_num_active_set_iterations = 5;
      /// The rounds stop once the model's active set differs from the
      /// iterate's in more rows than this. A round with k changed rows is a
      /// change of rank ≤ 2k of the factored matrix, which GMRES solves in
      /// 2k + 1 iterations in exact arithmetic; it is given k + this many.
      int max_num_active_set_changes = 20;
      /// With hard_parameter_bounds: re-solves of one step whose set of
      /// coordinates held at their bound changed (a coordinate the step
      /// pushes out of the box, or a held one it would move inwards).
      int max_num_binding_set_resolves = 10;

      // --- Augmented Lagrangian (BCL outer loop) ----------------------------

      /// Smallest μ. Only at this floor can an outer failure end in
      /// INFEASIBLE.
      double mu_min = 1e-9;
      /// μ ← max(μ · mu_update_factor, mu_min) when the constraints did not
      /// improve enough in an outer iteration.
      double mu_update_factor = 0.01;
      /// μ ← max(μ · mu_success_factor, mu_min) after an outer iteration
      /// whose constraints did improve enough (the η test passed), once the
      /// tolerances η and ω have been tightened with the old μ. 1 keeps μ,
      /// as classic BCL does; smaller values make the multiplier updates
      /// converge superlinearly.
      double mu_success_factor = 0.03;
      /// Progress-driven penalty: when an outer iteration fails the η test
      /// but the constraint progress measure ‖c − Π_C(c + μλ)‖∞ fell below
      /// this fraction of its previous value, the multipliers are updated
      /// and μ is kept. 0 gives the classic BCL rule (μ shrinks on every
      /// failure).
      double mu_keep_progress_ratio = 0.25;
      /// Initial constraint-progress tolerance η of the subproblems; when μ
      /// shrinks, η is reset to eta_init μ^0.1.
      double eta_init = 1.0;
      /// Initial inner stationarity tolerance ω of the subproblems; when μ
      /// shrinks, ω is reset to omega_init μ. The subproblem need not be
      /// solved tightly at a μ about to shrink.
      double omega_init = 10.0;
      /// On an outer iteration that accepts the multipliers,
      /// η ← η μ^eta_exponent.
      double eta_exponent = 0.9;
      /// On an outer iteration that accepts the multipliers,
      /// ω ← ω μ^omega_exponent.
      double omega_exponent = 1.0;
      /// A subproblem whose stationarity ‖∇F + Jᵀλ‖∞ (for the multiplier
      /// estimate the outer update would use: λ⁺, or the dual iterate where
      /// the outer loop may take it) has not halved in this many iterations
      /// while within twice the inner tolerance ω counts as solved: the
      /// outer update runs (new multipliers, or a smaller μ) instead of more
      /// steps that do not get below ω. 0 disables it.
      int max_num_stalled_inner_iterations = 10;

      // --- Line search ------------------------------------------------------

      /// Nonmonotone line search: the sufficient-decrease test compares
      /// with the largest merit of this many previous iterations of the
      /// current subproblem (μ and λ_e fixed) instead of the current merit,
      /// which lets full Newton steps through curved constraints (the
      /// Maratos effect). A rise from an iterate where no constraint row is
      /// active (every iterate, without rows) is kept only if one of the
      /// next two steps brings the merit below its value before the rise;
      /// otherwise the solve returns to that point and the subproblem is
      /// monotone from there, as ceres::Solve's line search is by default.
      /// 0 gives the monotone Armijo test.
      int line_search_nonmonotone_memory = 4;
      /// Second-order corrections: when the full Newton step fails the
      /// sufficient-decrease test, the line search runs along the curved
      /// path x ⊕ (α dx + α² d), where d (from the step's factorisation)
      /// cancels the constraints' second-order error at α = 1; a full step
      /// that still fails is corrected again from the error left there, up
      /// to this many corrections in all, while each lowers the merit at
      /// α = 1 (IPOPT's max_soc, whose default is 4). 0 disables them.
      int max_num_second_order_corrections = 2;
    };

    // --- Termination -------------------------------------------------------

    /// Maximum number of Newton iterations, over all outer iterations.
    int max_num_iterations = 200;
    /// Wall-time budget of the solve.
    double max_solver_time_in_seconds = 1e9;
    /// Converged when the ∞-norm of the constraint violation (bounds included)
    /// and of the complementarity residual c − Π_C(c + λ) are at most this,
    /// and the dual infeasibility is at most dual_tolerance.
    double primal_tolerance = 1e-6;
    /// Converged when the ∞-norm of the Lagrangian gradient ∇F + Jᵀλ (tangent
    /// space) is at most this, and the primal quantities are at most
    /// primal_tolerance.
    double dual_tolerance = 1e-6;
    /// Ceres's function tolerance, with Ceres's default: converged when a
    /// full Newton step changes the cost by at most this fraction of it,
    /// |ΔF| ≤ function_tolerance · |F|, as ceres::Solve decides. One guard:
    /// the Newton model must predict as little, so that a step across a
    /// flat region (HS TP 25, where the cost barely moves though the
    /// minimum is far) does not end the solve. Without constraint blocks
    /// (parameter bounds allowed when hard_parameter_bounds is on) that is
    /// the whole test. With augmented-Lagrangian rows it applies to
    /// unregularised steps that also change the merit that little: while
    /// the constraints are violated beyond primal_tolerance, such a step
    /// ends the current subproblem (the outer loop updates the multipliers
    /// and μ), and once they are met, with the complementarity, it ends the
    /// solve, with a dual infeasibility that can be above dual_tolerance
    /// (the same trade ceres::Solve makes). 0 disables it, leaving the KKT
    /// test alone, which is IPOPT's.
    double function_tolerance = 1e-6;
    /// Ceres's parameter tolerance, on problems without augmented-Lagrangian
    /// rows (as function_tolerance's whole test): converged when a full,
    /// unregularised Newton step moves x by at most (‖x‖∞ +
    /// parameter_tolerance) · parameter_tolerance (∞-norms, in tangent
    /// space), with Ceres's default. 0 disables it.
    double parameter_tolerance = 1e-8;
    /// Ceres's gradient tolerance, on problems without augmented-Lagrangian
    /// rows: converged when the ∞-norm of the (projected) gradient is at
    /// most this, with Ceres's default. It matters only below dual_tolerance,
    /// which is the same test for every problem.
    double gradient_tolerance = 1e-10;

    // --- Newton step -------------------------------------------------------

    /// Hessian of the Lagrangian used in the Newton step.
    HessianApproximation hessian_approximation = HessianApproximation::EXACT;
    /// Linear solver for the Newton (KKT) system.
    LinearSolverType linear_solver_type = LinearSolverType::AUTO;
    /// SPARSE_SCHUR: which parameter blocks to eliminate, as Ceres's
    /// Solver::Options::linear_solver_ordering. The blocks of the
    /// lowest-numbered group are eliminated by their block-diagonal
    /// inverses; they must not share a residual block, constraint block or
    /// objective term with one another (Solve fails naming the two blocks
    /// and the one they share). Every other parameter block, named in a
    /// later group or not, is in the reduced system. A block named here
    /// must be a parameter block of the problem; constant ones are skipped.
    /// Null (the default): the group is found automatically. Under AUTO a
    /// given ordering selects SPARSE_SCHUR unless the KKT system is small
    /// enough for DENSE_LDLT; the other linear solvers ignore it.
    std::shared_ptr<ceres::ParameterBlockOrdering> linear_solver_ordering;
    /// Threads used to evaluate residual, constraint and objective-term
    /// blocks. Results do not depend on it.
    int num_threads = 1;
    /// How parameter bounds (`ceres::Problem::SetParameterLowerBound` and
    /// `SetParameterUpperBound`) on blocks without a manifold are kept.
    /// true: every point the solver evaluates lies inside them. The step
    /// holds the coordinates at a bound that the merit pushes outwards, the
    /// line search runs along the step projected onto the box (Bertsekas's
    /// projected Newton method), and the bound multipliers are read off the
    /// Lagrangian gradient. Use it when the functions are undefined or
    /// meaningless outside the bounds (logarithms, square roots, joint
    /// limits of a model). false: bounds are augmented-Lagrangian rows like
    /// any other constraint, and iterates may leave them until the solve
    /// converges. Bounds on blocks with a manifold are always rows.
    bool hard_parameter_bounds = true;

    // --- Augmented Lagrangian ----------------------------------------------

    /// Initial penalty parameter μ. Smaller values trust the starting
    /// multipliers more (warm starts); larger ones let the first
    /// subproblems move far from infeasible starts.
    double mu_init = 1e-2;
    /// The floor of μ's start in a warm start, a solve that starts with
    /// multipliers (set with Problem::SetMultipliers, or left in the blocks
    /// by the last Solve). The first subproblem's multiplier estimate
    /// λ0 + c(x0)/μ moves the given λ0 by c(x0)/μ, so μ starts at
    /// ‖c(x0)‖∞ / ‖λ0‖∞, which keeps that move within the multipliers'
    /// size, clamped to [warm_start_mu_init, mu_init]: a start that nearly
    /// meets the constraints gets a firm penalty that keeps the first
    /// subproblem there, where mu_init would let it wander off and come
    /// back. Summary::warm_start says which start a solve had.
    double warm_start_mu_init = 1e-4;
    /// Primal proximal weight ρ: adds ρ/2 ‖x ⊖ x_e‖² to each subproblem
    /// (0 disables it).
    double rho = 0.0;

    // --- Line search (Ceres's names and meanings) ---------------------------

    /// Armijo sufficient-decrease constant, as Ceres's
    /// line_search_sufficient_function_decrease.
    double line_search_sufficient_function_decrease = 1e-4;
    /// Each backtracking step shrinks the step length α to at least this
    /// fraction of its previous value (safeguarded quadratic/cubic
    /// interpolation), as Ceres's max_line_search_step_contraction.
    double max_line_search_step_contraction = 0.1;
    /// Each backtracking step shrinks α to at most this fraction of its
    /// previous value, as Ceres's min_line_search_step_contraction.
    double min_line_search_step_contraction = 0.5;
    /// Below this step length the line search gives up, as Ceres's
    /// min_line_search_step_size; the step is then taken when its point
    /// evaluates (the merit is flat to rounding along it).
    double min_line_search_step_size = 1e-12;

    // --- Output -------------------------------------------------------------

    /// Print one row per iteration to stdout.
    bool minimizer_progress_to_stdout = false;
    /// As Ceres's option of the same name: when true, the parameter blocks
    /// hold the current iterate whenever a callback is called, so that a
    /// callback can read (e.g. draw) the state. When the solve then ends
    /// without a usable solution they are restored to their initial values.
    bool update_state_every_iteration = false;
    /// Called after every iteration; not owned.
    std::vector<IterationCallback*> callbacks;

    /// The algorithm's expert knobs.
    Expert expert;

    /// True if every field is in range; otherwise `error` names the field
    /// and the rule.
    bool IsValid(std::string* error) const;
  };

  /// What happened in a solve. Before Solve it says so (FAILURE, "Solve was
  /// not called.").
  struct Summary {
    /// How the solve ended.
    TerminationType termination_type = TerminationType::FAILURE;
    /// Why the solve ended, in words; for FAILURE, which input or step
    /// failed.
    std::string message = "proxnlp::Solve was not called.";

    /// F(x) at the start.
    double initial_cost = -1.0;
    /// F(x) at the end.
    double final_cost = -1.0;
    /// Final ∞-norm of the constraint violation (bounds included).
    double primal_infeasibility = -1.0;
    /// Final ∞-norm of the Lagrangian gradient in tangent space.
    double dual_infeasibility = -1.0;
    /// Final ∞-norm of c − Π_C(c + λ): zero iff c ∈ C and λ ∈ N_C(c).
    double complementarity = -1.0;
    /// Final penalty parameter μ.
    double final_mu = -1.0;
    /// The objective scale s the solver worked with (1 when unscaled; see
    /// Options::Expert::objective_scaling_max_gradient).
    double objective_scale = 1.0;
    /// Constraint outputs the solver rescaled (see
    /// Options::Expert::constraint_scaling_max_gradient).
    int num_scaled_constraints = 0;
    /// The smallest scale d_i applied to a constraint output (1 when none).
    double min_constraint_scale = 1.0;

    /// Newton iterations, over all outer iterations.
    int num_iterations = 0;
    /// BCL outer iterations.
    int num_outer_iterations = 0;
    /// Total line-search merit evaluations.
    int num_line_search_evaluations = 0;
    /// Number of factorisations (inertia correction included).
    int num_factorizations = 0;
    /// Newton steps solved through the condensed SPD system
    /// (SPARSE_CHOLESKY). With hard parameter bounds a step may be solved
    /// more than once, and each solve counts.
    int num_condensed_linear_solves = 0;
    /// Newton steps solved through an LDLᵀ of the full KKT matrix
    /// (DENSE_LDLT, SPARSE_LDLT, and SPARSE_CHOLESKY's fallback), counted
    /// in the same way.
    int num_full_kkt_linear_solves = 0;

    /// Wall time of the whole solve.
    double total_time_in_seconds = -1.0;
    /// Wall time spent building the program (validation, variable order,
    /// sparsity patterns).
    double preprocessor_time_in_seconds = -1.0;
    /// Wall time spent evaluating the functions and their derivatives.
    double evaluation_time_in_seconds = -1.0;
    /// Wall time spent assembling and solving the linear systems.
    double linear_solver_time_in_seconds = -1.0;
    /// Wall time of the minimizer overall.
    double minimizer_time_in_seconds = -1.0;

    /// Number of variable (non-constant) parameter blocks.
    int num_parameter_blocks = -1;
    /// Sum of the ambient sizes of the variable parameter blocks.
    int num_parameters = -1;
    /// Sum of the tangent sizes of the variable parameter blocks.
    int num_effective_parameters = -1;
    /// Number of residual blocks of the ceres::Problem.
    int num_residual_blocks = -1;
    /// Total number of residuals of those blocks.
    int num_residuals = -1;
    /// Number of objective terms.
    int num_objective_terms = -1;
    /// Number of constraint blocks (parameter bounds not included).
    int num_constraint_blocks = -1;
    /// Constraint outputs in all: the sum of the three counts below.
    int num_constraints = -1;
    /// Constraint outputs in EqualitySets.
    int num_equality_constraints = -1;
    /// Constraint outputs in other sets.
    int num_inequality_constraints = -1;
    /// Parameter bounds of the ceres::Problem, one per bounded coordinate.
    int num_bound_constraints = -1;

    /// The Hessian approximation used.
    HessianApproximation hessian_approximation = HessianApproximation::EXACT;
    /// Residual blocks, constraint blocks and objective terms (not parameter
    /// bounds, which are linear) whose second-order term Σ_k w_k ∇²c_k
    /// entered the Lagrangian Hessian exactly: the SecondOrderFunctions
    /// (AutoDiffFunction, DynamicAutoDiffFunction, one's own) under EXACT.
    /// 0 under GAUSS_NEWTON and BFGS.
    int num_exact_hessian_blocks = -1;
    /// Blocks whose second-order term came from finite differences of their
    /// Jacobians: under EXACT, the constraint blocks and objective terms that
    /// are not SecondOrderFunctions (NumericDiffCostFunction,
    /// ceres::DynamicAutoDiffCostFunction, hand-written derivatives), and
    /// such residual blocks with
    /// Options::Expert::finite_difference_residual_hessians.
    int num_finite_difference_hessian_blocks = -1;
    /// Blocks without a second-order term: Gauss–Newton, JᵀJ for residual
    /// blocks and no curvature for constraint blocks and objective terms.
    /// Every block under GAUSS_NEWTON; the residual blocks that are not
    /// SecondOrderFunctions under EXACT; 0 under BFGS, whose model stands
    /// for the whole Hessian.
    int num_gauss_newton_hessian_blocks = -1;
    /// Options::linear_solver_type as given.
    LinearSolverType linear_solver_type_given = LinearSolverType::AUTO;
    /// The linear solver used (AUTO resolved).
    LinearSolverType linear_solver_type_used = LinearSolverType::AUTO;
    /// SPARSE_SCHUR: the blocks of the elimination group (Ceres's e-blocks,
    /// e.g. the points of bundle adjustment), eliminated by their
    /// block-diagonal inverses before the reduced system is factored. 0 with
    /// the other linear solvers.
    int num_eliminated_blocks = 0;
    /// SPARSE_SCHUR: the parameters (tangent size) of those blocks.
    int num_eliminated_parameters = 0;
    /// Options::num_threads as given.
    int num_threads_given = -1;
    /// The number of threads used.
    int num_threads_used = -1;
    /// True when this Solve reused what the last Solve of the same Problem
    /// built from its structure (the block layout, the sparsity patterns,
    /// the linear solver's ordering and symbolic factorisation), since
    /// nothing structural changed in between: no block added or removed,
    /// no block made constant or variable, no manifold or bound changed,
    /// and the same Hessian approximation, linear solver, threads and
    /// regularisation options. Results do not depend on it.
    bool structure_reused = false;
    /// True when the solve started with multipliers, not all zero (see
    /// Options::warm_start_mu_init).
    bool warm_start = false;

    /// One entry per iteration, starting with iteration 0.
    std::vector<IterationSummary> iterations;

    /// One line: status, costs, infeasibilities, iterations, time.
    std::string BriefReport() const;
    /// Multi-line report in the layout of ceres::Solver::Summary::FullReport.
    std::string FullReport() const;
    /// Whether Solve wrote an iterate of the solve into the parameter
    /// blocks and multipliers (true), or left them at their initial values
    /// (false). By outcome:
    /// - CONVERGENCE: true; the iterate met the tolerances (also when a
    ///   failure came after it: the message then says so).
    /// - NO_CONVERGENCE: true; at an iteration or time budget the last
    ///   iterate, after the "No progress" stall the best one. It may be
    ///   good enough: check primal_infeasibility and dual_infeasibility.
    /// - USER_SUCCESS: true; the iterate the callback stopped at.
    /// - FAILURE: true only when the failure (a Newton step, the line
    ///   search, a derivative evaluation) came after the first step
    ///   (num_iterations > 0): the best iterate seen, the one with the
    ///   smallest KKT residuals relative to the tolerances, which the final
    ///   values of this Summary describe. False for invalid options or
    ///   problems, a failed evaluation at the start and a failure in the
    ///   first iteration.
    /// - INFEASIBLE, USER_FAILURE: false.
    /// A control loop that must act on a solution checks
    /// termination_type == CONVERGENCE; one that can act on a best effort
    /// checks IsSolutionUsable() and the infeasibilities.
    bool IsSolutionUsable() const;
  };
};

/// Solves `problem` from the values in its parameter blocks and multipliers.
/// On return the parameter blocks hold the iterate the solve returned when
/// summary->IsSolutionUsable() (see there which one, for each outcome), and
/// their initial values otherwise; the multipliers (GetMultipliers) are
/// updated likewise.
void Solve(const Solver::Options& options, Problem* problem,
           Solver::Summary* summary);

}  // namespace proxnlp

#endif  // PROXNLP_SOLVER_H_
