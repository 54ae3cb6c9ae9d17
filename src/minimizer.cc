#include "minimizer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <functional>
#include <limits>
#include <memory>
#include <utility>

#include "bound_projection.h"
#include "constraint_projector.h"
#include "infeasibility_detector.h"
#include "kkt_solver.h"
#include "line_search.h"

namespace proxnlp::internal {
namespace {

using Vector = Eigen::VectorXd;

double Now() {
  return std::chrono::duration<double>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// A Newton step longer than this × max(1, ‖x‖∞) is re-solved with more
// regularization, starting at kMinStepRegularization (see
// ComputeNewtonStep).
constexpr double kMaxStepToIterateRatio = 1e3;
constexpr double kMinStepRegularization = 1e-4;
// RefineActiveSet stops at a model active set that differs from the
// iterate's in more rows than this, and gives GMRES k + this many
// iterations for k changed rows: enough for the 2k + 1 of exact arithmetic
// up to k = 19 (on the HS set 2k + 10 gives the same results).
constexpr int kMaxActiveSetChanges = 20;
constexpr int kExtraGmresIterations = 20;
// GMRES iterations of the second-order correction's solve.
constexpr int kSecondOrderGmresIterations = 10;
// Re-solves of a step whose set of coordinates fixed at their bound changed.
constexpr int kMaxBindingResolves = 10;
// Regularization memory (UpdateRegularizationFloor): after a step the line
// search cut below kShortStepSize, the next Newton systems start from δ ≥
// max(kMinStepRegularization, kFloorGrowth × the cut step's δ); each full
// step divides that floor by kFloorDecay, and below kMinStepRegularization
// it is dropped.
constexpr double kShortStepSize = 0.1;
constexpr double kFloorGrowth = 2.0;
constexpr double kFloorDecay = 10.0;
// A step of at most this × max(1, ‖x‖∞) counts as not moving x.
constexpr double kStalledStepRatio =
    16.0 * std::numeric_limits<double>::epsilon();

double InfNorm(const Vector& v) {
  return v.size() == 0 ? 0.0 : v.lpNorm<Eigen::Infinity>();
}

// Residuals of the original problem's KKT conditions for a multiplier
// estimate.
struct KktResiduals {
  double dual = 0.0;             // ‖∇F + Jᵀλ‖∞
  double complementarity = 0.0;  // ‖c − Π_C(c + λ)‖∞
};

class PdalMinimizer {
 public:
  PdalMinimizer(const Solver::Options& options, LinearSolverType solver_type,
                const Program& program, Evaluator* evaluator, double start_time,
                Solver::Summary* summary)
      : options_(options),
        solver_type_(solver_type),
        program_(program),
        evaluator_(evaluator),
        projector_(program),
        bounds_(program),
        start_time_(start_time),
        summary_(summary),
        n_(program.num_tangent),
        m_(program.num_constraints),
        quasi_newton_(options.hessian_approximation ==
                      HessianApproximation::BFGS),
        infeasibility_(DetectorOptions(options)) {}

  void Run(const Vector& x0, const Vector& lambda0, MinimizerResult* result);

 private:
  // The last accepted step, for the iteration log.
  struct StepInfo {
    double step_size = 0.0;
    double step_norm = 0.0;
    double regularization = 0.0;
    int line_search_evaluations = 0;
  };

  bool Evaluate(std::string* error) {
    return evaluator_->EvaluateDerivatives(x_.data(), lambda_, error);
  }

  // From the evaluation at x_: s = c + μλ_e, λ⁺ = Π_N(s)/μ, active set
  // (with penalties: Π_N(s) = s − prox_{μh}(s)), and the Jacobians of the
  // blocks where Π_N's is not diagonal.
  void UpdateShiftedConstraints() {
    shifted_ = evaluator_->constraints() + mu_ * lambda_e_;
    projector_.ProxResidual(shifted_, mu_, &normal_);
    projector_.ComputeProxActiveSet(shifted_, mu_, &active_);
    ClearHardBoundRows(&active_, &normal_);
    lambda_plus_ = normal_ / mu_;
    if (!projector_.dense_blocks().empty()) {
      projector_.ComputeDenseJacobians(shifted_, mu_);
    }
  }

  // F(x) + Σ h_b(c_b) over penalty blocks: the objective users see (the
  // evaluator's cost is s·F under objective scaling).
  double Objective(double cost, const Vector& c) const {
    const double unscaled = cost / evaluator_->objective_scale();
    return projector_.has_penalties() ? unscaled + projector_.Penalty(c)
                                      : unscaled;
  }

  // Gradient-based objective scaling, as IPOPT's: with a gradient at x₀
  // above objective_scaling_max_gradient, the minimizer works on sF with
  // s = max_gradient/‖∇F(x₀)‖∞ (and multipliers sλ), so that penalty,
  // tolerances and regularization meet an objective of moderate slope.
  // Without constraint rows scaling changes nothing that matters (the
  // Newton step is scale-invariant), and with penalty blocks it would
  // change the problem (s F + h ≠ s (F + h)), so it is applied to neither.
  bool ScaleObjective(std::string* error) {
    const double max_gradient = options_.expert.objective_scaling_max_gradient;
    if (max_gradient <= 0.0 || m_ == 0 || projector_.has_penalties()) {
      return true;
    }
    const double gradient = InfNorm(evaluator_->gradient());
    if (!(gradient > max_gradient) || !std::isfinite(gradient)) return true;
    const double scale = max_gradient / gradient;
    evaluator_->set_objective_scale(scale);
    summary_->objective_scale = scale;
    lambda_ *= scale;
    lambda_e_ *= scale;
    ResetTolerances();
    return Evaluate(error);
  }

  // Gradient-based constraint scaling, as IPOPT's: rows of scalable sets
  // (ConstraintSet::IsInvariantUnderRowScaling) whose gradient at x₀
  // exceeds constraint_scaling_max_gradient are multiplied by
  // d_i = max_gradient/‖∇c_i(x₀)‖∞, and their multipliers divided by d_i.
  // A row thousands of times steeper than its neighbours otherwise takes
  // the whole penalty, and the line search crawls along its curvature
  // (TP 109).
  bool ScaleConstraints(std::string* error) {
    const double max_gradient = options_.expert.constraint_scaling_max_gradient;
    if (max_gradient <= 0.0 || m_ == 0) return true;
    Vector row_gradient = Vector::Zero(m_);
    const Evaluator::SparseMatrix& jacobian = evaluator_->jacobian();
    for (int col = 0; col < jacobian.outerSize(); ++col) {
      for (Evaluator::SparseMatrix::InnerIterator it(jacobian, col); it;
           ++it) {
        row_gradient[it.row()] =
            std::max(row_gradient[it.row()], std::abs(it.value()));
      }
    }
    Vector scales = Vector::Ones(m_);
    int num_scaled = 0;
    for (const FunctionBlock& block : program_.constraint_blocks) {
      if (block.kind != FunctionKind::kConstraint ||
          !block.set->IsInvariantUnderRowScaling()) {
        continue;
      }
      for (int k = 0; k < block.num_rows; ++k) {
        const double gradient = row_gradient[block.row_offset + k];
        if (gradient > max_gradient && std::isfinite(gradient)) {
          scales[block.row_offset + k] = max_gradient / gradient;
          ++num_scaled;
        }
      }
    }
    if (num_scaled == 0) return true;
    evaluator_->set_constraint_scales(scales);
    summary_->num_scaled_constraints = num_scaled;
    summary_->min_constraint_scale = scales.minCoeff();
    lambda_ = lambda_.cwiseQuotient(scales);
    lambda_e_ = lambda_e_.cwiseQuotient(scales);
    return Evaluate(error);
  }

  // c (scaled rows) in the user's units, and the user's multipliers of the
  // minimizer's λ.
  Vector UserConstraints(const Vector& c) const {
    const Vector& scales = evaluator_->constraint_scales();
    return scales.size() == 0 ? c : c.cwiseQuotient(scales);
  }
  Vector UserMultipliers(const Vector& lambda) const {
    const Vector unscaled = lambda / evaluator_->objective_scale();
    const Vector& scales = evaluator_->constraint_scales();
    return scales.size() == 0 ? unscaled : unscaled.cwiseProduct(scales);
  }

  // Without the proximal term: these are the original problem's residuals,
  // in the user's units.
  KktResiduals ComputeKktResiduals(const Vector& c,
                                   const Vector& lambda) const {
    Vector g = evaluator_->gradient();
    if (m_ > 0) g.noalias() += evaluator_->jacobian().transpose() * lambda;
    // Under objective scaling g is s(∇F + Jᵀλ/s); constraint scaling
    // leaves Jᵀλ unchanged.
    const double scale = evaluator_->objective_scale();
    // c = prox_h(c + λ) ⟺ λ ∈ ∂h(c); for an indicator, prox_h = Π_C.
    const Vector user_c = UserConstraints(c);
    Vector projected;
    projector_.Prox(user_c + UserMultipliers(lambda), 1.0, &projected);
    return {InfNorm(g) / scale, InfNorm(user_c - projected)};
  }

  // x ⊖ x_e, scaled by ρ: the gradient of the proximal term (zero without).
  Vector ProximalGradient(const Vector& x) const {
    Vector delta = Vector::Zero(n_);
    if (options_.rho > 0.0) {
      evaluator_->Minus(x.data(), x_e_.data(), delta.data());
      delta *= options_.rho;
    }
    return delta;
  }

  // pdAL merit at (F, c, λ) for the current μ and λ_e. With penalties the
  // first penalty term is the Moreau envelope of μh, whose value part
  // h(prox_{μh}(s)) is added.
  double Merit(double cost, const Vector& c, const Vector& lambda,
               const Vector& x) const {
    Vector normal;
    const Vector shifted = c + mu_ * lambda_e_;
    projector_.ProxResidual(shifted, mu_, &normal);
    double merit = cost + (0.5 / mu_) * normal.squaredNorm() +
                   (0.5 / mu_) * (normal - mu_ * lambda).squaredNorm();
    if (projector_.has_penalties()) {
      merit += projector_.PenaltyAtProx(shifted, mu_);
    }
    if (options_.rho > 0.0) {
      merit += 0.5 * ProximalGradient(x).squaredNorm() / options_.rho;
    }
    return merit;
  }

  // ∇F + Jᵀλ (+ the proximal term).
  Vector LagrangianGradient(const Vector& lambda) const {
    Vector g = evaluator_->gradient();
    if (m_ > 0) g.noalias() += evaluator_->jacobian().transpose() * lambda;
    if (options_.rho > 0.0) g += ProximalGradient(x_);
    return g;
  }

  // The inner tolerance ω applies to the scaled Lagrangian gradient.
  double ScaledDualTolerance() const {
    return options_.dual_tolerance * evaluator_->objective_scale();
  }

  void ResetTolerances() {
    eta_ = std::max(options_.expert.eta_init * std::pow(mu_, 0.1),
                    options_.primal_tolerance);
    omega_ = std::max(options_.expert.omega_init * mu_, ScaledDualTolerance());
  }

  // Appends the log row of the current iterate and updates the summary.
  IterationSummary RecordIteration(int iteration, int outer_iterations,
                                   const Vector& c, double violation,
                                   const KktResiduals& kkt,
                                   const StepInfo& step, double now,
                                   double* previous_iteration_end);

  // Callbacks and limits; true (after Terminate) when the run must stop.
  bool StopRequested(const IterationSummary& row, double now);

  // Hard bounds (options_.hard_parameter_bounds): the Euclidean parameter
  // bounds are kept by projection, as in Bertsekas's projected Newton
  // method, not as augmented-Lagrangian rows. Their rows stay in c but are
  // never active and carry λ = λ_e = 0 in the iteration; their multipliers
  // are read off the Lagrangian gradient for the certificate.
  void ClearHardBoundRows(std::vector<bool>* active, Vector* normal) const {
    if (!hard_bounds_) return;
    for (const BoundProjection::Coordinate& k : bounds_.coordinates()) {
      (*active)[k.row] = false;
      (*normal)[k.row] = 0.0;
    }
  }
  // Writes into λ's hard-bound rows the multipliers that cancel ∇F + Jᵀλ
  // on the coordinates at a bound, where their sign puts them in the
  // normal cone of the box (and 0 elsewhere).
  void FillBoundMultipliers(Vector* lambda) const;
  // The binding set: coordinates at a bound that the merit's gradient
  // pushes out of the box. They are fixed (dx = 0) in the Newton step.
  void ComputeBindingSet();
  // Replaces the binding coordinates' rows and columns of the evaluator's
  // H by those of the identity, and writes J with their columns zeroed into
  // masked_jacobian_.
  void MaskBindingCoordinates();

  // Adds `value` to every diagonal entry of the evaluator's H.
  void AddToHessianDiagonal(double value);
  // Puts the unmasked H (`hessian`, plus `regularization` on the diagonal)
  // back into the evaluator and masks it for the current binding set.
  void RemaskBindingCoordinates(const Evaluator::SparseMatrix& hessian,
                                double regularization);
  // After a solve with the binding set fixed: fixes the coordinates at a
  // bound that dx would carry out of the box and, when `release`, frees the
  // fixed ones where the step's predicted Lagrangian gradient
  // ∇L + H dx + J_Aᵀdλ (`predicted`) points into it. A coordinate is
  // released only if untouched in this step, and fixed again at most once
  // after a release (the step then pushes it out all the same), so the
  // re-solves cannot cycle. True if the set changed.
  bool UpdateBindingSetFromStep(const Vector& dx, const Vector* predicted);
  void ZeroBindingRows(Vector* r_x) const {
    for (int index : binding_) (*r_x)[bounds_.coordinates()[index].tangent] = 0.0;
  }
  const Evaluator::SparseMatrix& NewtonJacobian() const {
    return binding_.empty() ? evaluator_->jacobian() : masked_jacobian_;
  }
  bool AtLower(const BoundProjection::Coordinate& k) const {
    return x_[k.ambient] <= k.lower;
  }
  bool AtUpper(const BoundProjection::Coordinate& k) const {
    return x_[k.ambient] >= k.upper;
  }
  // True if moving coordinate k along `direction` leaves the box at the
  // bound it is on. A gradient g pushes out where −g does.
  bool PointsOut(const BoundProjection::Coordinate& k,
                 double direction) const {
    return (AtLower(k) && direction < 0.0) || (AtUpper(k) && direction > 0.0);
  }
  // Zeroes the components of `direction` that leave the box: what the
  // projection onto the box holds at small steps.
  void HoldAtBounds(Vector* direction) const {
    for (const BoundProjection::Coordinate& k : bounds_.coordinates()) {
      if (PointsOut(k, (*direction)[k.tangent])) (*direction)[k.tangent] = 0.0;
    }
  }
  // The merit's x-gradient at the iterate.
  Vector MeritGradient() const;
  // JᵀΠ_N(c), the gradient of ½‖Π_N(c)‖², without the components hard
  // bounds block: at a bound, those a descent step would push out.
  Vector ViolationGradient(const Vector& normal) const {
    Vector gradient = evaluator_->jacobian().transpose() * normal;
    if (hard_bounds_) {
      for (const BoundProjection::Coordinate& k : bounds_.coordinates()) {
        if (PointsOut(k, -gradient[k.tangent])) gradient[k.tangent] = 0.0;
      }
    }
    return gradient;
  }
  // True if dx moves a coordinate at its bound out of the box.
  bool PushesOutOfBox(const Vector& dx) const {
    if (!hard_bounds_) return false;
    for (const BoundProjection::Coordinate& k : bounds_.coordinates()) {
      if (PointsOut(k, dx[k.tangent])) return true;
    }
    return false;
  }
  // The merit's slope along the path Π_box(x + α dx) at α = 0: the
  // coordinates at a bound that dx pushes outwards do not move.
  double ProjectedDirectionalDerivative(const Vector& dx,
                                        const Vector& dlambda) const;
  // With hard bounds: a step that does not descend along the projected path
  // (the coordinates it would push out of the box at their bound hold still)
  // is replaced by steepest descent of the merit on the free coordinates,
  // dλ = λ⁺ − λ. Rare (TP 97 met it and, without this, cycled through nine
  // points for 3000 iterations), but the line search needs descent.
  void EnsureProjectedDescent(Vector* dx, Vector* dlambda) const;
  // Solves the Newton system with right-hand sides r_x, r_λ (from
  // NewtonResiduals at the iterate) once, with the binding coordinates
  // fixed.
  bool SolveForBindingSet(KktSolver* kkt, const Vector& r_x,
                          const Vector& r_lambda, Vector* dx, Vector* dlambda,
                          KktSolveStats* stats, double* extra_regularization);

  // BCL outer updates while the subproblem is solved to ω. False (after
  // Terminate) when the problem is found infeasible.
  bool UpdateOuterLoop(const Vector& c, double violation,
                       int* outer_iterations);

  // Solves the pdAL Newton system at the current iterate.
  bool ComputeNewtonStep(KktSolver* kkt, Vector* dx, Vector* dlambda,
                         StepInfo* step);

  // The right-hand sides of the Newton system for the active set `active`,
  // with λ⁺ = plus and J dx = shift at which the active set was read (the
  // current λ⁺ and 0 for the iterate's own active set).
  void NewtonResiduals(const std::vector<bool>& active, const Vector& plus,
                       const Vector& shift, Vector* r_x,
                       Vector* r_lambda) const;

  // Re-solves the step of ComputeNewtonStep (in dx, dλ, whose
  // factorisation the solver still holds) with the active set read at its
  // linearised end, up to max_num_active_set_iterations times. Blocks with
  // a dense Π_N Jacobian are not refined, so J enters unscaled.
  void RefineActiveSet(KktSolver* kkt, Vector* dx, Vector* dlambda);

  // One KKT solve, re-solved with more regularization while the step is
  // much longer than the iterate. False, with `failure`, when the linear
  // solver breaks down.
  bool SolveWithStepLimit(KktSolver* kkt,
                          const Evaluator::SparseMatrix& jacobian,
                          const std::vector<bool>& active, const Vector& r_x,
                          const Vector& r_lambda, Vector* dx, Vector* dlambda,
                          KktSolveStats* stats, double* extra_regularization,
                          std::string* failure);

  // The merit's directional derivative at the iterate along (dx, dλ).
  double MeritDirectionalDerivative(const Vector& dx,
                                    const Vector& dlambda) const;

  // Armijo backtracking on the merit along (dx, dλ), or along the
  // second-order-corrected path when the full step fails; on success
  // x_trial_ and lambda_trial_ hold the accepted point.
  bool SearchAlongStep(KktSolver* kkt, const Vector& c, const Vector& dx,
                       const Vector& dlambda, StepInfo* step);

  // The second-order correction (d, dλ_d) of the full step dx, from the
  // constraints c_full at its end: J d − μ dλ_d = −(c_full − c − J dx) on
  // the active rows, H d + J_Aᵀ dλ_d = 0, solved with the step's
  // factorisation. False when there is nothing to correct or the
  // correction is longer than the step (the quadratic model of c along dx
  // then says nothing about the full step).
  bool ComputeSecondOrderCorrection(KktSolver* kkt, const Vector& c,
                                    const Vector& c_full, const Vector& dx,
                                    Vector* correction,
                                    Vector* correction_dlambda) const;

  // The regularization memory after an accepted step (see kShortStepSize).
  void UpdateRegularizationFloor(const StepInfo& step);

  // The derivatives failed at the point the line search accepted (whose
  // values did evaluate): tries shorter steps from (x_old, λ_old), then
  // x_old itself, until the derivatives evaluate. A function that fails
  // only now and then is then stepped around instead of ending the solve;
  // a point that never evaluates is never accepted. False when nothing
  // evaluates.
  bool RetreatAlongStep(const Vector& x_old, const Vector& lambda_old,
                        const Vector& dx, const Vector& dlambda, StepInfo* step,
                        std::string* error);

  // BFGS: writes the dense model into the Hessian's (full lower) pattern.
  void WriteQuasiNewtonHessian();
  void UpdateQuasiNewton(const Vector& s, const Vector& y);

  static InfeasibilityDetectorOptions DetectorOptions(
      const Solver::Options& options) {
    InfeasibilityDetectorOptions detector;
    detector.primal_tolerance = options.primal_tolerance;
    detector.mu_min = options.mu_min;
    return detector;
  }

  void Terminate(TerminationType type, const std::string& message) {
    summary_->termination_type = type;
    summary_->message = message;
  }

  // CONVERGENCE at `row`. The callbacks see the converged iterate too;
  // there is nothing left for their answer to stop.
  void Converge(const std::string& message, const IterationSummary& row) {
    Terminate(TerminationType::CONVERGENCE, message);
    for (IterationCallback* callback : options_.callbacks) (*callback)(row);
  }

  const Solver::Options& options_;
  const LinearSolverType solver_type_;
  const Program& program_;
  Evaluator* evaluator_;
  ConstraintProjector projector_;
  const BoundProjection bounds_;
  const double start_time_;
  Solver::Summary* summary_;
  const int n_;
  const int m_;
  const bool quasi_newton_;

  Vector x_, x_e_, x_trial_;
  Vector lambda_, lambda_e_, lambda_plus_, lambda_trial_;
  Vector shifted_, normal_;
  std::vector<bool> active_;
  // J with the rows of dense blocks scaled by their S (only with such
  // blocks).
  Evaluator::SparseMatrix scaled_jacobian_;
  double mu_ = 0.0;
  double eta_ = 0.0;
  double omega_ = 0.0;
  // Constraint progress measure at the last outer iteration.
  double last_progress_ = std::numeric_limits<double>::infinity();
  double linear_solver_time_ = 0.0;
  // δ added to H before the inertia correction of the next Newton step
  // (UpdateRegularizationFloor).
  double regularization_floor_ = 0.0;
  // ‖α dx‖∞ of the last accepted step (0 before the first).
  double last_step_norm_ = 0.0;
  bool hard_bounds_ = false;
  // Indices into bounds_.coordinates() fixed in the current step, and how
  // often a re-solve of this step changed each coordinate's status.
  std::vector<int> binding_;
  std::vector<int> binding_changes_;
  Evaluator::SparseMatrix masked_jacobian_;
  Eigen::MatrixXd bfgs_;
  // Merits at the last iterations of the current subproblem (μ, λ_e fixed),
  // for the nonmonotone line search.
  std::deque<double> recent_merits_;
  // Every constraint row is a hard bound (no augmented-Lagrangian row).
  bool only_hard_bound_rows_ = false;
  // The rest of the current subproblem uses the monotone test (see
  // SearchAlongStep).
  bool monotone_search_ = false;
  InfeasibilityDetector infeasibility_;
};

IterationSummary PdalMinimizer::RecordIteration(
    int iteration, int outer_iterations, const Vector& c, double violation,
    const KktResiduals& kkt, const StepInfo& step, double now,
    double* previous_iteration_end) {
  IterationSummary row;
  row.iteration = iteration;
  row.outer_iteration = outer_iterations;
  row.cost = Objective(evaluator_->cost(), c);
  row.merit = Merit(evaluator_->cost(), c, lambda_, x_);
  row.primal_infeasibility = violation;
  row.dual_infeasibility = kkt.dual;
  row.step_norm = step.step_norm;
  row.step_size = step.step_size;
  row.regularization = step.regularization;
  row.mu = mu_;
  row.line_search_evaluations = step.line_search_evaluations;
  row.iteration_time_in_seconds = now - *previous_iteration_end;
  row.cumulative_time_in_seconds = now - start_time_;
  *previous_iteration_end = now;

  summary_->iterations.push_back(row);
  summary_->num_iterations = iteration;
  summary_->final_cost = row.cost;
  summary_->primal_infeasibility = violation;
  summary_->dual_infeasibility = kkt.dual;
  summary_->complementarity = kkt.complementarity;
  summary_->final_mu = mu_;

  if (options_.minimizer_progress_to_stdout) {
    if (iteration == 0) {
      std::printf(
          "iter      cost         primal      dual        mu        "
          "step      reg       outer  time\n");
    }
    std::printf("%4d  % .6e  %.2e  %.2e  %.2e  %.2e  %.2e  %4d  %.2e\n",
                iteration, row.cost, violation, kkt.dual, mu_, row.step_size,
                row.regularization, outer_iterations,
                row.cumulative_time_in_seconds);
  }
  return row;
}

bool PdalMinimizer::StopRequested(const IterationSummary& row, double now) {
  for (IterationCallback* callback : options_.callbacks) {
    const CallbackReturnType answer = (*callback)(row);
    if (answer == ceres::SOLVER_ABORT) {
      Terminate(TerminationType::USER_FAILURE,
                "User callback returned SOLVER_ABORT.");
      return true;
    }
    if (answer == ceres::SOLVER_TERMINATE_SUCCESSFULLY) {
      Terminate(TerminationType::USER_SUCCESS,
                "User callback returned SOLVER_TERMINATE_SUCCESSFULLY.");
      return true;
    }
  }
  if (row.iteration >= options_.max_num_iterations) {
    Terminate(TerminationType::NO_CONVERGENCE,
              "Maximum number of iterations reached.");
    return true;
  }
  if (now - start_time_ >= options_.max_solver_time_in_seconds) {
    Terminate(TerminationType::NO_CONVERGENCE, "Maximum solver time reached.");
    return true;
  }
  return false;
}

bool PdalMinimizer::UpdateOuterLoop(const Vector& c, double violation,
                                    int* outer_iterations) {
  // A few updates may follow each other at one iterate (a subproblem that
  // is already solved for the new multipliers); the cap keeps μ = μ_min
  // from looping.
  constexpr int kMaxUpdatesPerIteration = 8;
  for (int update = 0; m_ > 0 && update < kMaxUpdatesPerIteration; ++update) {
    // A step that no longer moves x means the subproblem is solved as well
    // as rounding allows (λ⁺ carries c's rounding error times 1/μ, which
    // can exceed ω): go on with the outer update rather than repeat it.
    const bool stalled =
        update == 0 && last_step_norm_ > 0.0 &&
        last_step_norm_ <= kStalledStepRatio * std::max(1.0, InfNorm(x_));
    Vector plus_estimate = lambda_plus_;
    FillBoundMultipliers(&plus_estimate);
    if (!stalled && InfNorm(LagrangianGradient(plus_estimate)) > omega_) {
      // λ⁺ certifies the subproblem only once the dual iterate has caught
      // up with it. Near a solution the dual iterate λ of the Newton steps
      // is the sharper estimate (it is SQP's multiplier as μ → 0): when it
      // meets ω, take it for λ_e, and the next steps are SQP-like steps on
      // the original problem. Not in a first subproblem still far from
      // feasible (the swing-up: 129 → 641 iterations), and not at μ_min,
      // where only λ⁺'s correction c/μ still moves the violation (TP 26
      // and 46 stalled at 10⁻⁷). Only for indicator sets with diagonal
      // Π_N: on a penalty's rows or a cone's, λ need not lie in the set's
      // normal cone (the lasso and friction-cone tests then stall). Not
      // with the proximal term either, whose centre x_e then moves with
      // every such update (humanoid_pose --rho=1e-2: 55 → 158 iterations).
      // HS set: median iteration ratio 1.13 → 1.04, HS71 11 → 9
      // (docs/benchmarks.md, "Tuning").
      if (update > 0 || !(mu_ > options_.mu_min) || options_.rho > 0.0 ||
          projector_.has_penalties() || !projector_.dense_blocks().empty() ||
          !(*outer_iterations > 0 || violation <= mu_)) {
        return true;
      }
      Vector iterate_estimate = lambda_;
      FillBoundMultipliers(&iterate_estimate);
      if (InfNorm(LagrangianGradient(iterate_estimate)) > omega_) return true;
      lambda_plus_ = lambda_;
    }
    ++*outer_iterations;
    Vector projected_shift;
    projector_.Prox(c + mu_ * lambda_plus_, mu_, &projected_shift);
    const double progress = InfNorm(c - projected_shift);
    const double previous_progress = last_progress_;
    last_progress_ = progress;
    if (progress <= eta_) {
      lambda_e_ = lambda_plus_;
      lambda_ = lambda_plus_;
      eta_ = std::max(eta_ * std::pow(mu_, options_.expert.eta_exponent),
                      options_.primal_tolerance);
      omega_ = std::max(omega_ * std::pow(mu_, options_.expert.omega_exponent),
                        ScaledDualTolerance());
      x_e_ = x_;
      // With μ fixed the multiplier iteration converges only linearly, at
      // a rate proportional to μ; shrinking μ on success too makes it
      // superlinear (HS71: 14 → 10 iterations; docs/benchmarks.md).
      mu_ = std::max(mu_ * options_.expert.mu_success_factor, options_.mu_min);
    } else if (progress <=
               options_.expert.mu_keep_progress_ratio * previous_progress) {
      // The constraints improved fast at this μ: the multiplier update is
      // working, so keep μ (shrinking it only worsens conditioning) and the
      // tolerances.
      lambda_e_ = lambda_plus_;
      lambda_ = lambda_plus_;
      x_e_ = x_;
    } else if (mu_ > options_.mu_min) {
      mu_ = std::max(mu_ * options_.expert.mu_update_factor, options_.mu_min);
      ResetTolerances();
    } else {
      // μ cannot shrink: if the violation is stationary for ½‖c − Π_C(c)‖²,
      // no feasible point is reachable from here.
      Vector normal;
      projector_.ProjectOnNormalCone(c, &normal);
      const double stationarity = InfNorm(ViolationGradient(normal));
      if (stationarity <= options_.dual_tolerance) {
        Terminate(TerminationType::INFEASIBLE,
                  "Converged to a stationary point of the constraint "
                  "violation that is not feasible (violation " +
                      std::to_string(projector_.Violation(UserConstraints(c))) +
                      ").");
        return false;
      }
      return true;
    }
    // The merit function changed with μ or λ_e.
    recent_merits_.clear();
    monotone_search_ = false;
    UpdateShiftedConstraints();
  }
  return true;
}

bool PdalMinimizer::ComputeNewtonStep(KktSolver* kkt, Vector* dx,
                                      Vector* dlambda, StepInfo* step) {
  if (options_.rho > 0.0) AddToHessianDiagonal(options_.rho);
  // The same right-hand sides serve every solve of this step; r_x is also
  // the Lagrangian gradient the re-solves below predict from.
  Vector r_x, r_lambda;
  NewtonResiduals(active_, lambda_plus_, Vector::Zero(m_), &r_x, &r_lambda);
  KktSolveStats stats;
  // The regularization floor is counted as extra regularization, so that
  // re-solves that restore the unmasked H restore it too.
  double extra_regularization = regularization_floor_;
  if (!hard_bounds_) {
    if (regularization_floor_ > 0.0) AddToHessianDiagonal(regularization_floor_);
    if (!SolveForBindingSet(kkt, r_x, r_lambda, dx, dlambda, &stats,
                            &extra_regularization)) {
      return false;
    }
    step->regularization = stats.regularization + extra_regularization;
    return true;
  }
  ComputeBindingSet();
  const Evaluator::SparseMatrix unmasked_hessian = evaluator_->hessian();
  if (regularization_floor_ > 0.0) AddToHessianDiagonal(regularization_floor_);
  MaskBindingCoordinates();
  if (!SolveForBindingSet(kkt, r_x, r_lambda, dx, dlambda, &stats,
                          &extra_regularization)) {
    return false;
  }
  // The binding set read off the gradient misses what the step itself
  // shows: a coordinate at its bound that the step pushes out (its
  // projection would then distort the step of the others), and, when the
  // model is convex (no inertia correction) and without cone blocks, a
  // fixed coordinate whose predicted Lagrangian gradient points into the
  // box (the step would rather move it inwards). Such steps are re-solved
  // with the corrected set, up to kMaxBindingResolves times. HS set: 104 →
  // 107 solved with hard bounds; parking-garage ±0.5 m 44 → 19 iterations
  // with the release, ±0.05 m 288 → 106 with 10 re-solves instead of 3
  // (docs/algorithm.md).
  const Vector first_dx = *dx;
  const Vector first_dlambda = *dlambda;
  const std::vector<int> first_binding = binding_;
  const double first_extra_regularization = extra_regularization;
  bool resolved = false;
  for (int resolve = 0; resolve < kMaxBindingResolves; ++resolve) {
    Vector predicted;
    const bool release = projector_.dense_blocks().empty() &&
                         stats.regularization + extra_regularization == 0.0;
    if (release) {
      predicted = r_x;
      predicted.noalias() +=
          unmasked_hessian.selfadjointView<Eigen::Lower>() * *dx;
      if (m_ > 0) {
        Vector active_dlambda = *dlambda;
        for (int i = 0; i < m_; ++i) {
          if (!active_[i]) active_dlambda[i] = 0.0;
        }
        predicted.noalias() +=
            evaluator_->jacobian().transpose() * active_dlambda;
      }
    }
    if (!UpdateBindingSetFromStep(*dx, release ? &predicted : nullptr)) break;
    RemaskBindingCoordinates(unmasked_hessian, extra_regularization);
    if (!SolveForBindingSet(kkt, r_x, r_lambda, dx, dlambda, &stats,
                            &extra_regularization)) {
      return false;
    }
    resolved = true;
  }
  // A re-solved step must still descend along the projected path; the
  // first one does (the binding set makes it so, Bertsekas 1982).
  if (resolved && !(ProjectedDirectionalDerivative(*dx, *dlambda) < 0.0)) {
    *dx = first_dx;
    *dlambda = first_dlambda;
    binding_ = first_binding;
    extra_regularization = first_extra_regularization;
    RemaskBindingCoordinates(unmasked_hessian, extra_regularization);
  }
  step->regularization = stats.regularization + extra_regularization;
  return true;
}

bool PdalMinimizer::SolveForBindingSet(KktSolver* kkt, const Vector& r_x,
                                       const Vector& r_lambda, Vector* dx,
                                       Vector* dlambda, KktSolveStats* stats,
                                       double* extra_regularization) {
  // A block with a dense Π_N Jacobian P = S² enters with rows S J (see
  // docs/algorithm.md): the condensed system is then H + Jᵀ P J/μ, and r_x
  // takes λ⁺ − S(λ⁺ − λ) on its rows, which is λ for S = I, λ⁺ for S = 0.
  const Evaluator::SparseMatrix* jacobian = &NewtonJacobian();
  if (!projector_.dense_blocks().empty()) {
    scaled_jacobian_ = NewtonJacobian();
    if (!projector_.ScaleDenseRows(&scaled_jacobian_)) {
      Terminate(TerminationType::FAILURE,
                "Internal error: a constraint block's Jacobian rows do not "
                "share one column pattern.");
      return false;
    }
    jacobian = &scaled_jacobian_;
  }
  Vector fixed_r_x = r_x;
  ZeroBindingRows(&fixed_r_x);
  std::string failure;
  if (!SolveWithStepLimit(kkt, *jacobian, active_, fixed_r_x, r_lambda, dx,
                          dlambda,
                          stats, extra_regularization, &failure)) {
    Terminate(TerminationType::FAILURE, failure);
    return false;
  }
  ++(stats->used_condensed_system ? summary_->num_condensed_linear_solves
                                  : summary_->num_full_kkt_linear_solves);
  // The solver's dual unknown w on a dense block is in S-coordinates:
  // dλ = (λ⁺ − λ) + S(w − (λ⁺ − λ)), i.e. P J dx/μ + λ⁺ − λ.
  for (const ConstraintProjector::DenseBlock& block :
       projector_.dense_blocks()) {
    const Vector gap =
        (lambda_plus_ - lambda_).segment(block.row_offset, block.size);
    auto d = dlambda->segment(block.row_offset, block.size);
    d = gap + block.square_root * (Vector(d) - gap);
  }
  return true;
}

void PdalMinimizer::EnsureProjectedDescent(Vector* dx, Vector* dlambda) const {
  if (!hard_bounds_ || ProjectedDirectionalDerivative(*dx, *dlambda) < 0.0) {
    return;
  }
  *dx = -MeritGradient();
  HoldAtBounds(dx);
  *dlambda = lambda_plus_ - lambda_;
}

void PdalMinimizer::ComputeBindingSet() {
  binding_.clear();
  const auto& coordinates = bounds_.coordinates();
  binding_changes_.assign(coordinates.size(), 0);
  const Vector g = MeritGradient();
  for (int index = 0; index < static_cast<int>(coordinates.size()); ++index) {
    if (PointsOut(coordinates[index], -g[coordinates[index].tangent])) {
      binding_.push_back(index);
    }
  }
}

bool PdalMinimizer::UpdateBindingSetFromStep(const Vector& dx,
                                             const Vector* predicted) {
  const auto& coordinates = bounds_.coordinates();
  std::vector<bool> is_binding(coordinates.size(), false);
  for (int index : binding_) is_binding[index] = true;
  std::vector<int> next;
  bool changed = false;
  for (int index = 0; index < static_cast<int>(coordinates.size()); ++index) {
    const BoundProjection::Coordinate& k = coordinates[index];
    const int t = k.tangent;
    bool binding = is_binding[index];
    if (binding && binding_changes_[index] == 0) {
      // A fixed variable (lower = upper) is never released.
      binding = predicted == nullptr || k.lower == k.upper ||
                !(AtLower(k) ? (*predicted)[t] < 0.0 : (*predicted)[t] > 0.0);
    } else if (!binding && binding_changes_[index] <= 1) {
      const double end = x_[k.ambient] + dx[t];
      binding = (AtLower(k) && end < k.lower) || (AtUpper(k) && end > k.upper);
    }
    if (binding != is_binding[index]) {
      ++binding_changes_[index];
      changed = true;
    }
    if (binding) next.push_back(index);
  }
  binding_.swap(next);
  return changed;
}

void PdalMinimizer::RemaskBindingCoordinates(
    const Evaluator::SparseMatrix& hessian, double regularization) {
  *evaluator_->mutable_hessian() = hessian;
  if (regularization > 0.0) AddToHessianDiagonal(regularization);
  MaskBindingCoordinates();
}

void PdalMinimizer::AddToHessianDiagonal(double value) {
  Evaluator::SparseMatrix* h = evaluator_->mutable_hessian();
  for (int index : evaluator_->hessian_diagonal()) {
    h->valuePtr()[index] += value;
  }
}

void PdalMinimizer::MaskBindingCoordinates() {
  if (binding_.empty()) return;
  Evaluator::SparseMatrix* h = evaluator_->mutable_hessian();
  std::vector<bool> fixed(n_, false);
  for (int index : binding_) fixed[bounds_.coordinates()[index].tangent] = true;
  for (int col = 0; col < h->outerSize(); ++col) {
    for (Evaluator::SparseMatrix::InnerIterator it(*h, col); it; ++it) {
      if (fixed[it.row()] || fixed[col]) {
        it.valueRef() = it.row() == col ? 1.0 : 0.0;
      }
    }
  }
  masked_jacobian_ = evaluator_->jacobian();
  for (int col = 0; col < masked_jacobian_.outerSize(); ++col) {
    if (!fixed[col]) continue;
    for (Evaluator::SparseMatrix::InnerIterator it(masked_jacobian_, col); it;
         ++it) {
      it.valueRef() = 0.0;
    }
  }
}

void PdalMinimizer::FillBoundMultipliers(Vector* lambda) const {
  if (!hard_bounds_) return;
  for (const BoundProjection::Coordinate& k : bounds_.coordinates()) {
    (*lambda)[k.row] = 0.0;
  }
  Vector g = evaluator_->gradient();
  g.noalias() += evaluator_->jacobian().transpose() * *lambda;
  for (const BoundProjection::Coordinate& k : bounds_.coordinates()) {
    if (PointsOut(k, -g[k.tangent])) (*lambda)[k.row] = -g[k.tangent];
  }
}

void PdalMinimizer::NewtonResiduals(const std::vector<bool>& active,
                                    const Vector& plus, const Vector& shift,
                                    Vector* r_x, Vector* r_lambda) const {
  // r_x = ∇F + Jᵀ(λ on active rows, λ⁺ on inactive ones). λ⁺ is exactly 0
  // on the inactive rows of an indicator; a penalty's is not (L1: ±w).
  // r_λ = μ(λ⁺ − λ), less J dx on the active rows of a model read at
  // s + J dx: there Π_N's affine piece at s is Π_N(s + J dx) − J dx.
  Vector lambda_active = lambda_;
  *r_lambda = mu_ * (plus - lambda_);
  for (int i = 0; i < m_; ++i) {
    if (active[i]) {
      (*r_lambda)[i] -= shift[i];
    } else {
      lambda_active[i] = plus[i];
    }
  }
  for (const ConstraintProjector::DenseBlock& block :
       projector_.dense_blocks()) {
    const auto block_plus = lambda_plus_.segment(block.row_offset, block.size);
    const auto lambda = lambda_.segment(block.row_offset, block.size);
    lambda_active.segment(block.row_offset, block.size) =
        block_plus - block.square_root * (block_plus - lambda);
  }
  *r_x = evaluator_->gradient();
  if (m_ > 0) {
    r_x->noalias() += evaluator_->jacobian().transpose() * lambda_active;
  }
  if (options_.rho > 0.0) *r_x += ProximalGradient(x_);
}

void PdalMinimizer::RefineActiveSet(KktSolver* kkt, Vector* dx,
                                    Vector* dlambda) {
  // The Newton system linearises Π_N at s = c + μλ_e, so a constraint that
  // is inactive at s is ignored by the step even when the step crosses it
  // (and one about to be left is still held), and the line search then
  // cuts the step at the kink. Here the active set is re-read at the
  // step's linearised end s + J dx and the step re-solved, until the set
  // repeats: a primal-dual active-set iteration on the piecewise-quadratic
  // model of the merit, which places the step much as SQP's QP would
  // (docs/algorithm.md).
  const int max_rounds = options_.expert.max_num_active_set_iterations;
  if (max_rounds <= 0 || m_ == 0 || !projector_.dense_blocks().empty()) {
    return;
  }
  const Vector first_dx = *dx;
  const Vector first_dlambda = *dlambda;
  std::vector<bool> model_active = active_;
  bool refined = false;
  for (int round = 1; round <= max_rounds; ++round) {
    const Vector shift = NewtonJacobian() * *dx;
    const Vector predicted = shifted_ + shift;
    std::vector<bool> next_active;
    projector_.ComputeProxActiveSet(predicted, mu_, &next_active);
    Vector normal;
    projector_.ProxResidual(predicted, mu_, &normal);
    ClearHardBoundRows(&next_active, &normal);
    if (next_active == model_active) break;
    model_active.swap(next_active);
    int changed = 0;
    for (int i = 0; i < m_; ++i) changed += model_active[i] != active_[i];
    if (changed > kMaxActiveSetChanges) break;
    Vector r_x, r_lambda;
    NewtonResiduals(model_active, normal / mu_, shift, &r_x, &r_lambda);
    ZeroBindingRows(&r_x);
    // k changed rows are a change of rank ≤ 2k of the matrix the solver
    // has factored, so GMRES preconditioned by that factor solves the round
    // in at most 2k + 1 products (exact arithmetic), with no new
    // factorisation (a refactorisation per round made the parking-garage
    // benchmark slower than it saved).
    Vector round_dx, round_dlambda;
    if (!kkt->SolveWithLastFactorization(
            evaluator_->hessian(), NewtonJacobian(), model_active, mu_,
            r_x, r_lambda, changed + kExtraGmresIterations, &round_dx,
            &round_dlambda)) {
      break;
    }
    // GMRES checks no inertia: the model must at least curve upwards along
    // the step, (H + δI + J_AᵀJ_A/μ) positive on dx.
    // GMRES leaves the binding coordinates at rounding level; they are
    // fixed.
    ZeroBindingRows(&round_dx);
    const Vector j_dx = NewtonJacobian() * round_dx;
    double curvature =
        round_dx.dot(evaluator_->hessian().selfadjointView<Eigen::Lower>() *
                     round_dx) +
        kkt->last_factorization_regularization() * round_dx.squaredNorm();
    for (int i = 0; i < m_; ++i) {
      if (model_active[i]) curvature += j_dx[i] * j_dx[i] / mu_;
    }
    if (!(curvature > 0.0)) break;
    // With hard bounds the round must not push a coordinate at its bound
    // out of the box: the projection would hold it and bend the step the
    // binding set was chosen for (ur10_reach crawled at steps of 1e-7).
    if (PushesOutOfBox(round_dx)) break;
    *dx = round_dx;
    *dlambda = round_dlambda;
    refined = true;
  }
  // The line search needs a descent direction, which the step from the
  // current active set is by the inertia correction; a model step on a
  // nonconvex piece need not be.
  if (refined && !(MeritDirectionalDerivative(*dx, *dlambda) < 0.0)) {
    *dx = first_dx;
    *dlambda = first_dlambda;
  }
}

bool PdalMinimizer::SolveWithStepLimit(
    KktSolver* kkt, const Evaluator::SparseMatrix& jacobian,
    const std::vector<bool>& active, const Vector& r_x, const Vector& r_lambda,
    Vector* dx, Vector* dlambda, KktSolveStats* stats,
    double* extra_regularization, std::string* failure) {
  // The smallest δ that gives the right inertia can leave K(δ) nearly
  // singular, and the step then dwarfs the iterate: the line search would
  // cut it to a sliver and the iterates crawl. Such a step is re-solved
  // with a larger δ (added to H here, on top of the solver's own), which
  // bends it towards the steepest-descent direction, like a trust region.
  const double step_limit = kMaxStepToIterateRatio * std::max(1.0, InfNorm(x_));
  for (;;) {
    std::string error;
    const double start = Now();
    const bool solved = kkt->Solve(evaluator_->hessian(), jacobian, active, mu_,
                                   r_x, r_lambda, dx, dlambda, stats, &error);
    linear_solver_time_ += Now() - start;
    summary_->num_factorizations += stats->num_factorizations;
    if (!solved) {
      *failure = "Numerical breakdown in the linear solver: " + error;
      return false;
    }
    const double delta = stats->regularization + *extra_regularization;
    if (InfNorm(*dx) <= step_limit ||
        10.0 * delta > options_.expert.max_regularization) {
      return true;
    }
    const double increase =
        std::max(10.0 * delta, kMinStepRegularization) - *extra_regularization;
    AddToHessianDiagonal(increase);
    *extra_regularization += increase;
  }
}

Vector PdalMinimizer::MeritGradient() const {
  // ∇_x M = ∇F + Jᵀλ⁺ + J_Aᵀ(λ⁺ − λ) (+ prox).
  // In general the weights are λ⁺ + P(λ⁺ − λ), P = ∂Π_N/∂s.
  Vector weights = 2.0 * lambda_plus_ - lambda_;
  for (int i = 0; i < m_; ++i) {
    if (!active_[i]) weights[i] = lambda_plus_[i];
  }
  for (const ConstraintProjector::DenseBlock& block :
       projector_.dense_blocks()) {
    const auto plus = lambda_plus_.segment(block.row_offset, block.size);
    const auto lambda = lambda_.segment(block.row_offset, block.size);
    weights.segment(block.row_offset, block.size) =
        plus + block.jacobian * (plus - lambda);
  }
  Vector merit_gradient = evaluator_->gradient();
  if (m_ > 0) {
    merit_gradient.noalias() += evaluator_->jacobian().transpose() * weights;
  }
  if (options_.rho > 0.0) merit_gradient += ProximalGradient(x_);
  return merit_gradient;
}

double PdalMinimizer::MeritDirectionalDerivative(const Vector& dx,
                                                 const Vector& dlambda) const {
  // ∇_λ M = −μ(λ⁺ − λ).
  return MeritGradient().dot(dx) - mu_ * (lambda_plus_ - lambda_).dot(dlambda);
}

double PdalMinimizer::ProjectedDirectionalDerivative(
    const Vector& dx, const Vector& dlambda) const {
  Vector moved = dx;
  HoldAtBounds(&moved);
  return MeritDirectionalDerivative(moved, dlambda);
}

bool PdalMinimizer::ComputeSecondOrderCorrection(
    KktSolver* kkt, const Vector& c, const Vector& c_full, const Vector& dx,
    Vector* correction, Vector* correction_dlambda) const {
  const Vector error = c_full - c - evaluator_->jacobian() * dx;
  Vector r_lambda = Vector::Zero(m_);
  bool curved = false;
  for (int i = 0; i < m_; ++i) {
    if (!active_[i]) continue;
    r_lambda[i] = error[i];
    curved = curved || error[i] != 0.0;
  }
  if (!curved) return false;
  // The system factored for the step differs from this one at most in the
  // rows the active-set rounds changed, so GMRES needs a few iterations.
  if (!kkt->SolveWithLastFactorization(evaluator_->hessian(), NewtonJacobian(),
                                       active_, mu_, Vector::Zero(n_),
                                       r_lambda, kSecondOrderGmresIterations,
                                       correction, correction_dlambda)) {
    return false;
  }
  ZeroBindingRows(correction);
  return correction->allFinite() && InfNorm(*correction) <= InfNorm(dx);
}

bool PdalMinimizer::SearchAlongStep(KktSolver* kkt, const Vector& c,
                                    const Vector& dx, const Vector& dlambda,
                                    StepInfo* step) {
  // With hard bounds the search runs along the projected path, which
  // EnsureProjectedDescent made a descent path; the test keeps the
  // unprojected slope, the stricter one (with the projected slope the
  // swing-up at N = 100 took 279 iterations instead of 178).
  const double directional_derivative = MeritDirectionalDerivative(dx, dlambda);
  const double merit0 = Merit(evaluator_->cost(), c, lambda_, x_);

  x_trial_.resize(x_.size());
  Vector c_trial;
  // Why the last rejected trial was rejected, for the failure message.
  std::string trial_error;
  // The correction d of the curved path x ⊕ (α dx + α² d), λ + α dλ +
  // α² dλ_d; empty on the straight path.
  Vector correction, correction_dlambda;
  auto path_step = [&](double alpha) {
    Vector scaled_step = alpha * dx;
    if (correction.size() > 0) scaled_step += (alpha * alpha) * correction;
    return scaled_step;
  };
  // The merit at the last trial, which is the accepted one on success.
  double trial_merit = 0.0;
  auto merit_at = [&](double alpha) {
    double cost_trial = 0.0;
    const Vector scaled_step = path_step(alpha);
    if (!evaluator_->Plus(x_.data(), scaled_step.data(), x_trial_.data())) {
      trial_error = "Plus gave a non-finite or invalid point";
      return std::numeric_limits<double>::infinity();
    }
    // The search runs along the projected path Π_box(x + α dx).
    if (hard_bounds_) bounds_.Project(&x_trial_);
    if (!evaluator_->EvaluateValues(x_trial_.data(), &cost_trial, &c_trial,
                                    &trial_error)) {
      return std::numeric_limits<double>::infinity();
    }
    lambda_trial_ = lambda_ + alpha * dlambda;
    if (correction.size() > 0) {
      lambda_trial_ += (alpha * alpha) * correction_dlambda;
    }
    trial_merit = Merit(cost_trial, c_trial, lambda_trial_, x_trial_);
    return trial_merit;
  };
  // Second-order correction: when the full step fails, usually because the
  // constraints curve away from their linearisation (the Maratos effect),
  // the search bends the path by α² d, which cancels that curvature's
  // error at α = 1 and keeps the slope at α = 0. The swing-up at N = 1000
  // crawled for 3000 iterations at steps of 10⁻³ with violations of the
  // full step 10³ times the linearised ones (docs/algorithm.md).
  std::function<bool()> bend;
  if (options_.expert.max_num_second_order_corrections > 0 && m_ > 0 &&
      !projector_.has_penalties() && projector_.dense_blocks().empty()) {
    // Each bend adds the correction of the error left at the last corrected
    // full step, as IPOPT's repeated second-order corrections do.
    bend = [&] {
      Vector more, more_dlambda;
      if (!ComputeSecondOrderCorrection(kkt, c, c_trial, dx, &more,
                                        &more_dlambda)) {
        return false;
      }
      if (correction.size() == 0) {
        correction = std::move(more);
        correction_dlambda = std::move(more_dlambda);
      } else {
        correction += more;
        correction_dlambda += more_dlambda;
      }
      return true;
    };
  }
  LineSearchOptions line_search_options;
  line_search_options.armijo_c1 = options_.line_search_sufficient_function_decrease;
  line_search_options.min_contraction = options_.max_line_search_step_contraction;
  line_search_options.max_contraction = options_.min_line_search_step_contraction;
  line_search_options.min_step_size = options_.min_line_search_step_size;
  line_search_options.max_bends = options_.expert.max_num_second_order_corrections;
  // Nonmonotone test (Grippo, Lampariello and Lucidi): compare with the
  // largest merit of the last few iterations of this subproblem, so that
  // full Newton steps along curved constraints are not cut short.
  double reference = -std::numeric_limits<double>::infinity();
  if (!monotone_search_) {
    for (double merit : recent_merits_) reference = std::max(reference, merit);
  }
  const LineSearchResult search =
      ArmijoBacktracking(line_search_options, merit0, directional_derivative,
                         reference, merit_at, bend);
  if (options_.expert.line_search_nonmonotone_memory > 0) {
    recent_merits_.push_back(merit0);
    if (static_cast<int>(recent_merits_.size()) >
        options_.expert.line_search_nonmonotone_memory) {
      recent_merits_.pop_front();
    }
  }
  // Without augmented-Lagrangian rows the nonmonotone test has no curved
  // constraint to let full steps through, and an increase it accepts on a
  // step the box cuts comes from the projection's kink: after one such
  // increase the subproblem goes on with the monotone test (parking-garage
  // ±0.05 m, where such increases alternated with decreases for 25
  // iterations: 89 → 54 iterations; TP 2 24 → 8; docs/benchmarks.md).
  if (only_hard_bound_rows_ && !monotone_search_ && search.step_size > 0.0 &&
      trial_merit > merit0) {
    Vector full_step(x_.size());
    monotone_search_ =
        evaluator_->Plus(x_.data(), dx.data(), full_step.data()) &&
        bounds_.Project(&full_step);
  }
  summary_->num_line_search_evaluations += search.num_evaluations;
  step->line_search_evaluations = search.num_evaluations;
  if (search.step_size == 0.0) {
    Terminate(TerminationType::FAILURE,
              "Line search failed: every trial point down to step " +
                  std::to_string(options_.min_line_search_step_size) +
                  " failed to evaluate or was not finite (last: " +
                  trial_error + ").");
    return false;
  }
  step->step_size = search.step_size;
  step->step_norm = InfNorm(path_step(search.step_size));
  return true;
}

void PdalMinimizer::UpdateRegularizationFloor(const StepInfo& step) {
  // Like Levenberg–Marquardt's damping: a step cut short means the model
  // is trusted too far, and the smallest δ with the right inertia left a
  // nearly flat direction along which the constraints curve. A larger δ
  // bends the next steps towards the merit's gradient instead of cutting
  // them. Only with constraint rows, where that curvature enters the merit
  // through 1/μ; without, the line search is the cost's own. Not with
  // penalties either: there a short step is a kink of the prox, and the
  // floor made the coupled lasso test cycle.
  if (m_ == 0 || projector_.has_penalties()) return;
  if (step.step_size < kShortStepSize) {
    regularization_floor_ =
        std::max(kMinStepRegularization, kFloorGrowth * step.regularization);
  } else if (step.step_size == 1.0) {
    regularization_floor_ /= kFloorDecay;
    if (regularization_floor_ < kMinStepRegularization) {
      regularization_floor_ = 0.0;
    }
  }
}

bool PdalMinimizer::RetreatAlongStep(const Vector& x_old,
                                     const Vector& lambda_old, const Vector& dx,
                                     const Vector& dlambda, StepInfo* step,
                                     std::string* error) {
  for (double alpha = 0.5 * step->step_size;; alpha *= 0.5) {
    // Below the smallest step, the current iterate is the last try.
    if (alpha < options_.min_line_search_step_size) alpha = 0.0;
    const Vector scaled_step = alpha * dx;
    if (evaluator_->Plus(x_old.data(), scaled_step.data(), x_.data())) {
      if (hard_bounds_) bounds_.Project(&x_);
      lambda_ = lambda_old + alpha * dlambda;
      if (Evaluate(error)) {
        step->step_size = alpha;
        step->step_norm = alpha * InfNorm(dx);
        return true;
      }
    }
    if (alpha == 0.0) return false;
  }
}

void PdalMinimizer::WriteQuasiNewtonHessian() {
  Evaluator::SparseMatrix* h = evaluator_->mutable_hessian();
  for (int col = 0; col < h->outerSize(); ++col) {
    for (Evaluator::SparseMatrix::InnerIterator it(*h, col); it; ++it) {
      it.valueRef() = bfgs_(it.row(), col);
    }
  }
}

void PdalMinimizer::UpdateQuasiNewton(const Vector& s, const Vector& y) {
  // Powell's damping keeps the model positive definite.
  const Vector bs = bfgs_ * s;
  const double sbs = s.dot(bs);
  const double sy = s.dot(y);
  if (!(sbs > 0.0)) return;
  double theta = 1.0;
  if (sy < 0.2 * sbs) theta = 0.8 * sbs / (sbs - sy);
  const Vector r = theta * y + (1.0 - theta) * bs;
  const double sr = s.dot(r);
  if (!(sr > 0.0)) return;
  bfgs_ += r * r.transpose() / sr - bs * bs.transpose() / sbs;
}

void PdalMinimizer::Run(const Vector& x0, const Vector& lambda0,
                        MinimizerResult* result) {
  // Start inside the parameter bounds (Euclidean variables), where the
  // functions are meant to be evaluated.
  x_ = x0;
  bounds_.Project(&x_);
  x_e_ = x_;
  lambda_ = lambda0;
  lambda_e_ = lambda0;
  hard_bounds_ = options_.hard_parameter_bounds && !bounds_.empty();
  only_hard_bound_rows_ =
      hard_bounds_ && m_ == static_cast<int>(bounds_.coordinates().size());
  if (hard_bounds_) {
    for (const BoundProjection::Coordinate& k : bounds_.coordinates()) {
      lambda_[k.row] = 0.0;
      lambda_e_[k.row] = 0.0;
    }
  }
  mu_ = options_.mu_init;
  ResetTolerances();
  if (quasi_newton_) bfgs_ = Eigen::MatrixXd::Identity(n_, n_);

  KktSolverOptions kkt_options;
  kkt_options.type = solver_type_;
  kkt_options.min_regularization = options_.expert.min_regularization;
  kkt_options.max_regularization = options_.expert.max_regularization;
  kkt_options.regularization_increase_factor =
      options_.expert.regularization_increase_factor;
  kkt_options.max_num_refinement_steps = options_.expert.max_num_refinement_steps;
  std::string error;
  std::unique_ptr<KktSolver> kkt = KktSolver::Create(
      kkt_options, evaluator_->hessian(), evaluator_->jacobian(), &error);
  if (kkt == nullptr) {
    Terminate(TerminationType::FAILURE, "Linear solver setup failed: " + error);
    return;
  }
  if (!Evaluate(&error)) {
    Terminate(TerminationType::FAILURE,
              "Evaluation at the initial point failed: " + error);
    return;
  }
  if (!ScaleObjective(&error) || !ScaleConstraints(&error)) {
    Terminate(TerminationType::FAILURE,
              "Evaluation at the initial point failed: " + error);
    return;
  }
  summary_->initial_cost =
      Objective(evaluator_->cost(), evaluator_->constraints());
  if (quasi_newton_) WriteQuasiNewtonHessian();

  StepInfo step;
  double previous_iteration_end = Now();
  int outer_iterations = 0;
  double previous_cost = 0.0;
  for (int iteration = 0;; ++iteration) {
    UpdateShiftedConstraints();
    // A copy: line-search trials overwrite the evaluator's values.
    const Vector c = evaluator_->constraints();
    const double violation = projector_.Violation(c);
    const double user_violation = evaluator_->constraint_scales().size() == 0
                                      ? violation
                                      : projector_.Violation(UserConstraints(c));
    // Two multiplier estimates certify optimality: λ⁺ = Π_N(c + μλ_e)/μ and
    // the dual iterate λ. λ⁺ is exact in the limit but carries the rounding
    // error of c amplified by 1/μ, which dominates once μ is tiny; λ is
    // smooth. Report the better certificate; both are checked in full.
    // With hard bounds each estimate takes the bound multipliers that match
    // it.
    Vector plus_estimate = lambda_plus_;
    Vector iterate_estimate = lambda_;
    FillBoundMultipliers(&plus_estimate);
    FillBoundMultipliers(&iterate_estimate);
    const Vector* certificate = &plus_estimate;
    KktResiduals kkt_residuals = ComputeKktResiduals(c, plus_estimate);
    if (m_ > 0) {
      const KktResiduals with_iterate =
          ComputeKktResiduals(c, iterate_estimate);
      auto scaled = [&](const KktResiduals& r) {
        return std::max(r.dual / options_.dual_tolerance,
                        r.complementarity / options_.primal_tolerance);
      };
      if (scaled(with_iterate) < scaled(kkt_residuals)) {
        certificate = &iterate_estimate;
        kkt_residuals = with_iterate;
      }
    }
    const double now = Now();
    const IterationSummary row =
        RecordIteration(iteration, outer_iterations, c, user_violation,
                        kkt_residuals, step, now, &previous_iteration_end);
    result->x = x_;
    result->multipliers = UserMultipliers(*certificate);

    if (user_violation <= options_.primal_tolerance &&
        kkt_residuals.complementarity <= options_.primal_tolerance &&
        kkt_residuals.dual <= options_.dual_tolerance) {
      Converge("Primal and dual infeasibility below tolerance.", row);
      break;
    }
    // Ceres's rule, where it means the same: with no constraint row, or
    // only hard bounds (every iterate in the box, no penalty), the cost is
    // the merit. Only full steps count, since a step the line search cut
    // short changes the cost little for another reason.
    const double cost = evaluator_->cost();
    const double cost_change = std::abs(previous_cost - cost);
    if ((m_ == 0 || only_hard_bound_rows_) &&
        options_.function_tolerance > 0.0 && iteration > 0 &&
        step.step_size == 1.0 &&
        cost_change <= options_.function_tolerance * std::abs(previous_cost)) {
      const double relative_change =
          previous_cost == 0.0 ? 0.0 : cost_change / std::abs(previous_cost);
      Converge("Function tolerance reached: |cost change| / |cost| = " +
                   std::to_string(relative_change) +
                   " <= function_tolerance.",
               row);
      break;
    }
    previous_cost = cost;
    if (StopRequested(row, now)) break;
    if (m_ > 0) {
      Vector normal;
      projector_.ProjectOnNormalCone(c, &normal);
      if (infeasibility_.Update(mu_, user_violation, evaluator_->jacobian(),
                                normal, ViolationGradient(normal))) {
        Terminate(TerminationType::INFEASIBLE, infeasibility_.message());
        break;
      }
    }
    last_step_norm_ = step.step_norm;
    if (!UpdateOuterLoop(c, violation, &outer_iterations)) break;

    Vector dx, dlambda;
    if (!ComputeNewtonStep(kkt.get(), &dx, &dlambda, &step)) break;
    RefineActiveSet(kkt.get(), &dx, &dlambda);
    EnsureProjectedDescent(&dx, &dlambda);
    if (!SearchAlongStep(kkt.get(), c, dx, dlambda, &step)) break;
    UpdateRegularizationFloor(step);

    Vector gradient_old;
    Eigen::SparseMatrix<double> jacobian_old;
    if (quasi_newton_) {
      gradient_old = evaluator_->gradient();
      jacobian_old = evaluator_->jacobian();
    }
    const Vector x_old = x_;
    const Vector lambda_old = lambda_;
    x_ = x_trial_;
    lambda_ = lambda_trial_;
    if (!Evaluate(&error) &&
        !RetreatAlongStep(x_old, lambda_old, dx, dlambda, &step, &error)) {
      Terminate(TerminationType::FAILURE,
                "Derivative evaluation failed at every point tried along "
                "the step, and again at the current iterate: " +
                    error);
      break;
    }
    if (quasi_newton_) {
      Vector s(n_);
      evaluator_->Minus(x_.data(), x_old.data(), s.data());
      Vector y = evaluator_->gradient() - gradient_old;
      if (m_ > 0) {
        y.noalias() +=
            (evaluator_->jacobian() - jacobian_old).transpose() * lambda_;
      }
      UpdateQuasiNewton(s, y);
      WriteQuasiNewtonHessian();
    }
  }
  summary_->num_outer_iterations = outer_iterations;
  summary_->linear_solver_time_in_seconds = linear_solver_time_;
}

}  // namespace

void Minimize(const Solver::Options& options,
              LinearSolverType linear_solver_type, const Program& program,
              Evaluator* evaluator, const Eigen::VectorXd& x0,
              const Eigen::VectorXd& lambda0, double start_time_in_seconds,
              Solver::Summary* summary, MinimizerResult* result) {
  PdalMinimizer minimizer(options, linear_solver_type, program, evaluator,
                          start_time_in_seconds, summary);
  minimizer.Run(x0, lambda0, result);
}

}  // namespace proxnlp::internal
