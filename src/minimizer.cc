#include "minimizer.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>

#include "active_set_refinement.h"
#include "bcl_outer_loop.h"
#include "block_violations.h"
#include "constraint_projector.h"
#include "hard_bounds.h"
#include "inf_norm.h"
#include "infeasibility_detector.h"
#include "kkt_residuals.h"
#include "line_search.h"
#include "merit_function.h"
#include "merit_watchdog.h"
#include "newton_step.h"
#include "quasi_newton.h"
#include "robust_loss_hessian.h"
#include "step_search.h"
#include "subproblem_stall.h"
#include "termination.h"

namespace proxnlp::internal {
namespace {

using Vector = Eigen::VectorXd;
using SparseMatrix = Eigen::SparseMatrix<double>;

// A step of at most this × max(1, ‖x‖∞) counts as not moving x.
constexpr double kStalledStepRatio =
    16.0 * std::numeric_limits<double>::epsilon();
// Derivatives that fail where the values succeed are stepped around by the
// retreat (StepSearch::Retreat). A retreat that keeps at most this fraction
// of the accepted step has found next to nothing that evaluates along it...
constexpr double kHopelessRetreatRatio = 1e-3;
// ...and this many such iterations in a row end the solve: the next steps
// would only repeat the search (docs/options_and_statuses.md, FAILURE).
constexpr int kMaxHopelessRetreats = 3;
// Outer updates at one iterate (a subproblem already solved for the new
// multipliers may be updated again at once); the cap keeps μ = μ_min from
// looping.
constexpr int kMaxOuterUpdatesPerIteration = 8;
// The steps after a watched rise of the merit that may bring it below its
// value before the rise (merit_watchdog.h).
constexpr int kWatchedStepsAfterARise = 2;

std::string FormatViolation(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.2e", value);
  return buffer;
}

class PdalMinimizer {
 public:
  PdalMinimizer(const MinimizerOptions& options, const Program& program,
                Evaluator* evaluator, KktSolver* kkt, const NlpScaling& scaling,
                double start_time)
      : options_(options),
        program_(program),
        evaluator_(evaluator),
        scaling_(scaling),
        m_(program.num_constraints),
        projector_(program),
        bounds_(program, options.hard_parameter_bounds),
        merit_(&projector_, *evaluator, bounds_, options.rho),
        newton_(options.newton_step, kkt, &projector_, &bounds_, merit_,
                evaluator->hessian_diagonal(), m_),
        search_(options.step_search, evaluator, merit_),
        termination_(options.termination, start_time),
        infeasibility_(options.infeasibility),
        stall_(options.outer_loop.max_num_stalled_inner_iterations),
        watchdog_(kWatchedStepsAfterARise, program.num_ambient, m_) {
    SizeWorkspaces(kkt);
  }

  void Run(const Vector& x0, const Vector& lambda0, bool start_evaluated,
           Solver::Summary* summary, MinimizerResult* result);

 private:
  bool Evaluate(std::string* error) {
    return evaluator_->EvaluateDerivatives(iterate_.x.data(), iterate_.lambda,
                                           error);
  }
  // F(x) + Σ h_b(c_b) over penalty blocks, in the user's units.
  double Objective(double scaled_cost, const Vector& c) const {
    const double cost = scaling_.ToUserObjective(scaled_cost);
    return projector_.has_penalties() ? cost + projector_.Penalty(c) : cost;
  }
  // JᵀΠ_N(c), the gradient of ½‖Π_N(c)‖², without the components hard
  // bounds block.
  // Into a buffer that the next call overwrites (as WithBoundMultipliers
  // does its own): an iteration allocates nothing.
  const Vector& ViolationGradient(const Vector& normal) {
    violation_gradient_.noalias() = evaluator_->jacobian().transpose() * normal;
    bounds_.BlockGradient(iterate_.x, &violation_gradient_);
    return violation_gradient_;
  }
  // The iterate with the bound multipliers that match λ.
  const Vector& WithBoundMultipliers(const Vector& lambda) {
    filled_multipliers_ = lambda;
    bounds_.FillMultipliers(iterate_.x, evaluator_->gradient(),
                            evaluator_->jacobian(), &filled_multipliers_);
    return filled_multipliers_;
  }

  // Gives the iteration's vectors (and the KKT solver's GMRES) their sizes
  // before the first iteration, so that no iteration allocates them.
  void SizeWorkspaces(KktSolver* kkt);

  // Whether a rise from the iterate is watched (merit_watchdog.h): without
  // rows, or with augmented-Lagrangian rows none of which is active, where
  // the merit is the cost. Not when every row is a hard bound: those are
  // never in the active set, and their problems have the search's own rule
  // for rises across the box (step_search.cc).
  bool WatchesRises() const {
    if (m_ == 0) return true;
    if (bounds_.only_bound_rows()) return false;
    for (bool active : iterate_.shifted.active) {
      if (active) return false;
    }
    return true;
  }

  // The BCL updates at the current iterate while its subproblem is solved
  // (to ω, or, while the constraints are not met to primal_tolerance, by
  // Ceres's function tolerance for `last_step`, the step that led here).
  // False (after ending the solve) when the problem is found infeasible.
  bool UpdateSubproblem(const Vector& c, double violation,
                        bool constraints_met, const StepInfo& last_step);

  const MinimizerOptions& options_;
  const Program& program_;
  Evaluator* const evaluator_;
  const NlpScaling& scaling_;
  const int m_;
  ConstraintProjector projector_;
  HardBounds bounds_;
  MeritFunction merit_;
  NewtonStep newton_;
  StepSearch search_;
  Termination termination_;
  InfeasibilityDetector infeasibility_;
  SubproblemStall stall_;
  MeritWatchdog watchdog_;
  // Subproblems started (μ or λ_e changed), for the merit's value after the
  // outer loop's update.
  int num_subproblems_ = 0;
  std::unique_ptr<BclOuterLoop> outer_;
  std::unique_ptr<QuasiNewtonModel> quasi_newton_;
  Iterate iterate_;
  // The best iterate recorded (Termination::best_row) and its certifying
  // multipliers in the user's units, returned when the solve ends on a
  // failure or a stall.
  Vector best_x_;
  Vector best_multipliers_;
  // Consecutive iterations whose retreat kept at most
  // kHopelessRetreatRatio of the step.
  int num_hopeless_retreats_ = 0;
  // The weight of the robust losses' curvature in H (EXACT).
  LossCurvatureDamping loss_curvature_;
  // The iteration's vectors, members so that an iteration allocates
  // nothing once the sizes are known (the kernels it calls keep their own
  // workspaces likewise): the constraints at the iterate (a copy, since
  // line-search trials overwrite the evaluator's), their user-unit copy and
  // normal-cone projections, the certificate, the step, the previous
  // iterate, and the buffers of the helpers above.
  Vector c_;
  Vector user_c_;
  Vector normal_;
  Vector user_normal_;
  KktCertificate certificate_;
  KktWorkspace kkt_workspace_;
  ActiveSetWorkspace active_set_workspace_;
  Vector dx_;
  Vector dlambda_;
  Vector x_old_;
  Vector lambda_old_;
  Vector estimate_;
  Vector violation_gradient_;
  Vector filled_multipliers_;
  // Quasi-Newton only: the Newton step's copy of the model, the previous
  // derivatives and the secant pair.
  SparseMatrix quasi_newton_hessian_;
  Vector gradient_old_;
  SparseMatrix jacobian_old_;
  Vector secant_s_;
  Vector secant_y_;
};

void PdalMinimizer::SizeWorkspaces(KktSolver* kkt) {
  const int n = program_.num_tangent;
  const int m = m_;
  for (Vector* v : {&dx_, &violation_gradient_}) v->resize(n);
  for (Vector* v : {&c_, &user_c_, &normal_, &user_normal_, &dlambda_,
                    &lambda_old_, &estimate_, &filled_multipliers_,
                    &certificate_.multipliers}) {
    v->resize(m);
  }
  x_old_.resize(program_.num_ambient);
  KktWorkspace& kkt_workspace = kkt_workspace_;
  kkt_workspace.lagrangian_gradient.resize(n);
  for (Vector* v : {&kkt_workspace.user_c, &kkt_workspace.user_lambda,
                    &kkt_workspace.projected,
                    &kkt_workspace.iterate_estimate}) {
    v->resize(m);
  }
  ActiveSetWorkspace& active = active_set_workspace_;
  for (Vector* v : {&active.first_dx, &active.r_x, &active.round_dx,
                    &active.h_dx}) {
    v->resize(n);
  }
  for (Vector* v : {&active.first_dlambda, &active.shift, &active.predicted,
                    &active.normal, &active.plus, &active.r_lambda,
                    &active.residual_multipliers, &active.round_dlambda,
                    &active.j_dx}) {
    v->resize(m);
  }
  active.model_active.reserve(m);
  active.next_active.reserve(m);
  // The GMRES of the active-set rounds (at most 2 × the changes allowed)
  // and of the second-order correction; beyond kMaxPresizedGmresSize
  // unknowns its basis is left to grow on first use, since it would hold
  // dozens of vectors of that size.
  constexpr int kMaxPresizedGmresSize = 4096;
  const int max_gmres_iterations =
      std::max(2 * options_.newton_step.max_num_active_set_changes, 10);
  if (m > 0 && n + m <= kMaxPresizedGmresSize) {
    kkt->ReserveLastFactorizationSolves(n, m, max_gmres_iterations);
  }
}

bool PdalMinimizer::UpdateSubproblem(const Vector& c, double violation,
                                     bool constraints_met,
                                     const StepInfo& last_step) {
  const double last_step_norm = last_step.step_norm;
  for (int update = 0; m_ > 0 && update < kMaxOuterUpdatesPerIteration;
       ++update) {
    // A step that no longer moves x means the subproblem is solved as well
    // as rounding allows (λ⁺ carries c's rounding error times 1/μ, which
    // can exceed ω): go on with the outer update rather than repeat it.
    const bool stalled =
        update == 0 && last_step_norm > 0.0 &&
        last_step_norm <=
            kStalledStepRatio * std::max(1.0, InfNorm(iterate_.x));
    const Subproblem& subproblem = outer_->subproblem();
    // λ⁺ certifies the subproblem only once the dual iterate has caught up
    // with it. Near a solution the dual iterate λ of the Newton steps is the
    // sharper estimate (it is SQP's multiplier as μ → 0): when it meets ω,
    // take it for λ_e, and the next steps are SQP-like steps on the original
    // problem. Not in a first subproblem still far from feasible, and not at
    // μ_min, where only λ⁺'s correction c/μ still moves the violation. Only
    // for indicator sets with diagonal Π_N: on a penalty's rows or a cone's,
    // λ need not lie in the set's normal cone. Not with the proximal term
    // either, whose centre x_e would then move with every such update
    // (docs/algorithm.md, "The outer loop").
    const bool dual_iterate_estimate =
        update == 0 && !outer_->at_mu_min() && !(options_.rho > 0.0) &&
        !projector_.has_penalties() && projector_.dense_blocks().empty() &&
        (outer_->num_outer_iterations() > 0 || violation <= outer_->mu());
    const double stationarity = InfNorm(merit_.LagrangianGradient(
        subproblem, WithBoundMultipliers(iterate_.shifted.lambda_plus),
        iterate_.x));
    // While the constraints are not met, a full step that changed the cost
    // and the merit by no more than Ceres's function tolerance, as the model
    // predicted, has solved the subproblem to the relative accuracy the
    // final test asks for (termination.h): an absolute ω would ask an
    // objective of size 10⁵ for digits its rounding does not hold, and the
    // outer loop, not the subproblem, has the violation left to remove.
    // That accuracy is enough for the cost, not always for the multipliers,
    // to which the merit is insensitive as μ → 0: once the constraints are
    // met, ω alone decides.
    const bool relatively_solved =
        update == 0 && !constraints_met &&
        StepMeetsFunctionToleranceWithConstraints(
            last_step, evaluator_->cost() + last_step.cost_decrease,
            evaluator_->cost(), options_.termination.function_tolerance);
    const bool solved =
        stalled || relatively_solved || stationarity <= outer_->omega();
    const double dual_iterate_stationarity =
        !solved && dual_iterate_estimate
            ? InfNorm(merit_.LagrangianGradient(
                  subproblem, WithBoundMultipliers(iterate_.lambda),
                  iterate_.x))
            : std::numeric_limits<double>::infinity();
    const bool use_dual_iterate =
        dual_iterate_estimate && dual_iterate_stationarity < stationarity;
    // A subproblem whose stationarity (of the estimate the update may use)
    // has hovered just above ω for a while is solved as well as its steps
    // can solve it: the outer update goes on (subproblem_stall.h).
    const bool hovering =
        !solved && update == 0 && stall_.enabled() &&
        stall_.Update(use_dual_iterate ? dual_iterate_stationarity
                                       : stationarity,
                      outer_->omega());
    if (!solved && !hovering &&
        !(dual_iterate_estimate &&
          dual_iterate_stationarity <= outer_->omega())) {
      return true;
    }
    if (!solved && use_dual_iterate) {
      iterate_.shifted.lambda_plus = iterate_.lambda;
    }
    Vector& estimate = estimate_;
    estimate = iterate_.shifted.lambda_plus;
    switch (outer_->Update(projector_, c, estimate, iterate_.x)) {
      case BclOuterLoop::Outcome::kAccepted:
      case BclOuterLoop::Outcome::kMultipliersUpdated:
      case BclOuterLoop::Outcome::kMultipliersUpdatedAtPenaltyFloor:
        iterate_.lambda = estimate;
        break;
      case BclOuterLoop::Outcome::kPenaltyIncreased:
        break;
      case BclOuterLoop::Outcome::kAtPenaltyFloor: {
        // μ cannot shrink: if the violation is stationary for
        // ½‖c − Π_C(c)‖², no feasible point is reachable from here.
        // Only clearly above the tolerance: a violation near it is a
        // nearly solved problem, whose iterate the solve should return.
        Vector& normal = normal_;
        projector_.ProjectOnNormalCone(c, &normal);
        Vector& user_normal = user_normal_;
        scaling_.ToUserConstraints(c, &user_c_);
        projector_.ProjectOnNormalCone(user_c_, &user_normal);
        const double user_violation = InfNorm(user_normal);
        // The gradient of ½‖Π_N(c)‖² is JᵀΠ_N(c), small wherever the
        // violation is: below a violation of 1 the test is relative to it,
        // so that a nearly feasible iterate (a small violation, still above
        // a tighter primal_tolerance, under a looser dual_tolerance) is not
        // declared stationary for the violation while J has full rank.
        if (infeasibility_.ClearlyInfeasible(user_violation) &&
            InfNorm(ViolationGradient(normal)) <=
                options_.outer_loop.dual_tolerance *
                    std::min(1.0, InfNorm(normal))) {
          termination_.End(
              TerminationType::INFEASIBLE,
              "Converged to a stationary point of the constraint violation "
              "that is not feasible (violation " +
                  FormatViolation(user_violation) + "): " +
                  LargestViolationsText(program_, user_normal) + ".");
          return false;
        }
        return true;
      }
    }
    // The merit function changed with μ or λ_e.
    search_.StartSubproblem();
    watchdog_.Cancel();
    ++num_subproblems_;
    stall_.Reset();
    merit_.Shift(outer_->subproblem(), evaluator_->constraints(),
                 &iterate_.shifted);
  }
  return true;
}

void PdalMinimizer::Run(const Vector& x0, const Vector& lambda0,
                        bool start_evaluated, Solver::Summary* summary,
                        MinimizerResult* result) {
  iterate_.x = x0;
  iterate_.lambda = lambda0;
  outer_ = std::make_unique<BclOuterLoop>(options_.outer_loop, lambda0, x0);
  if (options_.update_state_every_iteration) {
    termination_.set_before_callbacks(
        [this] { ScatterState(program_, iterate_.x.data()); });
  }
  double initial_cost = -1.0;
  std::string error;
  if (!start_evaluated && !Evaluate(&error)) {
    termination_.End(TerminationType::FAILURE,
                     "Evaluation at the initial point failed: " + error);
  } else {
    initial_cost = Objective(evaluator_->cost(), evaluator_->constraints());
    if (options_.quasi_newton) {
      quasi_newton_ = std::make_unique<QuasiNewtonModel>(evaluator_->hessian());
    }
  }

  StepInfo step;
  for (int iteration = 0; !termination_.ended(); ++iteration) {
    // The iterate, its certificate and its log row.
    const Subproblem& subproblem = outer_->subproblem();
    merit_.Shift(subproblem, evaluator_->constraints(), &iterate_.shifted);
    // A copy: line-search trials overwrite the evaluator's values.
    c_ = evaluator_->constraints();
    const Vector& c = c_;
    const double violation = projector_.Violation(c);
    double user_violation = violation;
    if (scaling_.constraint_scales().size() > 0) {
      scaling_.ToUserConstraints(c, &user_c_);
      user_violation = projector_.Violation(user_c_);
    }
    const KktCertificate& certificate = certificate_;
    ChooseKktCertificate(*evaluator_, projector_, scaling_, bounds_,
                         iterate_.x, c, iterate_.shifted.lambda_plus,
                         iterate_.lambda, options_.termination.primal_tolerance,
                         options_.termination.dual_tolerance, &kkt_workspace_,
                         &certificate_);
    IterateReport report;
    report.iteration = iteration;
    report.outer_iteration = outer_->num_outer_iterations();
    report.cost = Objective(evaluator_->cost(), c);
    report.merit = merit_.Value(subproblem, evaluator_->cost(), c,
                                iterate_.lambda, iterate_.x);
    double merit = report.merit;
    report.violation = user_violation;
    report.kkt = certificate.residuals;
    report.mu = subproblem.mu;
    report.x_norm = InfNorm(iterate_.x);
    report.step = step;
    termination_.Record(report);
    result->x = iterate_.x;
    scaling_.ToUserMultipliers(certificate.multipliers, &result->multipliers);
    if (termination_.last_is_best()) {
      best_x_ = result->x;
      best_multipliers_ = result->multipliers;
    }

    // Does it end the solve?
    if (termination_.Converged(evaluator_->cost(),
                               m_ == 0 || bounds_.only_bound_rows()) ||
        termination_.StopRequested()) {
      break;
    }
    if (m_ > 0) {
      Vector& normal = normal_;
      projector_.ProjectOnNormalCone(c, &normal);
      if (infeasibility_.Update(subproblem.mu, user_violation,
                                evaluator_->jacobian(), normal,
                                ViolationGradient(normal))) {
        Vector& user_normal = user_normal_;
        scaling_.ToUserConstraints(c, &user_c_);
        projector_.ProjectOnNormalCone(user_c_, &user_normal);
        termination_.End(TerminationType::INFEASIBLE,
                         infeasibility_.message() + " " +
                             LargestViolationsText(program_, user_normal) +
                             ".");
        break;
      }
    }

    // A watched rise that the steps since have not undone: back to the
    // point before it, and monotone from there.
    if (watchdog_.Check(merit) == MeritWatchdog::Verdict::kReturn) {
      iterate_.x = watchdog_.saved_x();
      iterate_.lambda = watchdog_.saved_lambda();
      if (!Evaluate(&error)) {
        termination_.Fail(
            "Derivative evaluation failed at an iterate it had succeeded at "
            "before: " +
            error);
        break;
      }
      search_.UseMonotoneTest();
      merit_.Shift(subproblem, evaluator_->constraints(), &iterate_.shifted);
      merit = merit_.Value(subproblem, evaluator_->cost(),
                           evaluator_->constraints(), iterate_.lambda,
                           iterate_.x);
    }

    // The outer loop, then the Newton step of the subproblem.
    const int subproblems_before = num_subproblems_;
    if (!UpdateSubproblem(
            c, violation,
            user_violation <= options_.termination.primal_tolerance, step)) {
      break;
    }
    const Subproblem& current = outer_->subproblem();
    if (num_subproblems_ != subproblems_before) {
      merit = merit_.Value(current, evaluator_->cost(), c, iterate_.lambda,
                           iterate_.x);
    }
    Vector& dx = dx_;
    Vector& dlambda = dlambda_;
    // The step modifies its H in place: the evaluator's, which the next
    // evaluation rewrites, or a copy of the quasi-Newton model, which lives
    // on.
    SparseMatrix* model_hessian = evaluator_->mutable_hessian();
    if (quasi_newton_) {
      quasi_newton_hessian_ = quasi_newton_->hessian();
      model_hessian = &quasi_newton_hessian_;
    }
    if (!newton_.Compute(current, iterate_, model_hessian, &dx, &dlambda, &step,
                         &error)) {
      termination_.Fail(error);
      break;
    }
    RefineActiveSet(options_.newton_step, &newton_, merit_, current, iterate_,
                    &dx, &dlambda, &active_set_workspace_);
    newton_.EnsureProjectedDescent(current, iterate_, &dx, &dlambda);

    // The search along it, and the move.
    const double cost = evaluator_->cost();
    if (!search_.Search(newton_, current, iterate_, c, dx, dlambda, &step,
                        &error)) {
      termination_.Fail(error);
      break;
    }
    newton_.UpdateRegularizationFloor(step);
    // A rise beyond rounding (the monotone test accepts the ones below it),
    // from an iterate whose merit is its cost.
    if (step.merit_decrease < -RoundingSlack(merit) && WatchesRises()) {
      watchdog_.Watch(iterate_.x, iterate_.lambda, merit);
    }
    if (quasi_newton_) {
      gradient_old_ = evaluator_->gradient();
      jacobian_old_ = evaluator_->jacobian();
    }
    const Vector& x_old = x_old_;
    const Vector& lambda_old = lambda_old_;
    x_old_ = iterate_.x;
    lambda_old_ = iterate_.lambda;
    iterate_.x = search_.trial_x();
    iterate_.lambda = search_.trial_lambda();
    if (evaluator_->has_loss_curvature()) {
      loss_curvature_.Update(step.step_size, step.merit_decrease,
                             step.cost_decrease, cost);
      evaluator_->set_loss_curvature_weight(loss_curvature_.weight());
    }
    const double accepted_step_size = step.step_size;
    if (Evaluate(&error)) {
      num_hopeless_retreats_ = 0;
    } else {
      if (!search_.Retreat(x_old, lambda_old, dx, dlambda, &step, &iterate_.x,
                           &iterate_.lambda, &error)) {
        termination_.Fail(
            "Derivative evaluation failed at every point tried along the "
            "step, and again at the current iterate: " +
            error);
        break;
      }
      // The error is the last failure the retreat met, which names the
      // block.
      num_hopeless_retreats_ =
          step.step_size <= kHopelessRetreatRatio * accepted_step_size
              ? num_hopeless_retreats_ + 1
              : 0;
      if (num_hopeless_retreats_ >= kMaxHopelessRetreats) {
        termination_.Fail(
            "Derivative evaluation failed at an accepted point: " + error +
            " (" + std::to_string(num_hopeless_retreats_) +
            " iterations in a row, no point along the step beyond " +
            FormatViolation(kHopelessRetreatRatio) +
            " of it had derivatives that evaluate).");
        break;
      }
    }
    if (quasi_newton_) {
      Vector& s = secant_s_;
      s.resize(program_.num_tangent);
      evaluator_->Minus(iterate_.x.data(), x_old.data(), s.data());
      Vector& y = secant_y_;
      y = evaluator_->gradient() - gradient_old_;
      if (m_ > 0) {
        y.noalias() += (evaluator_->jacobian() - jacobian_old_).transpose() *
                       iterate_.lambda;
      }
      quasi_newton_->Update(s, y);
    }
  }
  if (termination_.returns_best()) {
    result->x = best_x_;
    result->multipliers = best_multipliers_;
  }
  termination_.WriteSummary(initial_cost, outer_->num_outer_iterations(),
                            search_.num_evaluations(), newton_.statistics(),
                            summary);
}

}  // namespace

void Minimize(const MinimizerOptions& options, const Program& program,
              Evaluator* evaluator, KktSolver* kkt, const NlpScaling& scaling,
              const Eigen::VectorXd& x0, const Eigen::VectorXd& lambda0,
              bool start_evaluated, double start_time_in_seconds,
              Solver::Summary* summary, MinimizerResult* result) {
  PdalMinimizer minimizer(options, program, evaluator, kkt, scaling,
                          start_time_in_seconds);
  minimizer.Run(x0, lambda0, start_evaluated, summary, result);
}

}  // namespace proxnlp::internal
