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
#include "merit_function.h"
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
        stall_(options.outer_loop.max_num_stalled_inner_iterations) {}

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
  Vector ViolationGradient(const Vector& normal) const {
    Vector gradient = evaluator_->jacobian().transpose() * normal;
    bounds_.BlockGradient(iterate_.x, &gradient);
    return gradient;
  }
  // The iterate with the bound multipliers that match λ.
  Vector WithBoundMultipliers(const Vector& lambda) const {
    Vector filled = lambda;
    bounds_.FillMultipliers(iterate_.x, evaluator_->gradient(),
                            evaluator_->jacobian(), &filled);
    return filled;
  }

  // The BCL updates at the current iterate while its subproblem is solved
  // to ω. False (after ending the solve) when the problem is found
  // infeasible.
  bool UpdateSubproblem(const Vector& c, double violation,
                        double last_step_norm);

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
};

bool PdalMinimizer::UpdateSubproblem(const Vector& c, double violation,
                                     double last_step_norm) {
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
    const bool solved = stalled || stationarity <= outer_->omega();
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
    const Vector estimate = iterate_.shifted.lambda_plus;
    switch (outer_->Update(projector_, c, estimate, iterate_.x)) {
      case BclOuterLoop::Outcome::kAccepted:
      case BclOuterLoop::Outcome::kMultipliersUpdated:
        iterate_.lambda = estimate;
        break;
      case BclOuterLoop::Outcome::kPenaltyIncreased:
        break;
      case BclOuterLoop::Outcome::kAtPenaltyFloor: {
        // μ cannot shrink: if the violation is stationary for
        // ½‖c − Π_C(c)‖², no feasible point is reachable from here.
        // Only clearly above the tolerance: a violation near it is a
        // nearly solved problem, whose iterate the solve should return.
        Vector normal;
        projector_.ProjectOnNormalCone(c, &normal);
        Vector user_normal;
        projector_.ProjectOnNormalCone(scaling_.ToUserConstraints(c),
                                       &user_normal);
        const double user_violation = InfNorm(user_normal);
        if (infeasibility_.ClearlyInfeasible(user_violation) &&
            InfNorm(ViolationGradient(normal)) <=
                options_.outer_loop.dual_tolerance) {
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
    const Vector c = evaluator_->constraints();
    const double violation = projector_.Violation(c);
    const double user_violation =
        scaling_.constraint_scales().size() == 0
            ? violation
            : projector_.Violation(scaling_.ToUserConstraints(c));
    const KktCertificate certificate = ChooseKktCertificate(
        *evaluator_, projector_, scaling_, bounds_, iterate_.x, c,
        iterate_.shifted.lambda_plus, iterate_.lambda,
        options_.termination.primal_tolerance,
        options_.termination.dual_tolerance);
    IterateReport report;
    report.iteration = iteration;
    report.outer_iteration = outer_->num_outer_iterations();
    report.cost = Objective(evaluator_->cost(), c);
    report.merit = merit_.Value(subproblem, evaluator_->cost(), c,
                                iterate_.lambda, iterate_.x);
    report.violation = user_violation;
    report.kkt = certificate.residuals;
    report.mu = subproblem.mu;
    report.x_norm = InfNorm(iterate_.x);
    report.step = step;
    termination_.Record(report);
    result->x = iterate_.x;
    result->multipliers = scaling_.ToUserMultipliers(certificate.multipliers);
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
      Vector normal;
      projector_.ProjectOnNormalCone(c, &normal);
      if (infeasibility_.Update(subproblem.mu, user_violation,
                                evaluator_->jacobian(), normal,
                                ViolationGradient(normal))) {
        Vector user_normal;
        projector_.ProjectOnNormalCone(scaling_.ToUserConstraints(c),
                                       &user_normal);
        termination_.End(TerminationType::INFEASIBLE,
                         infeasibility_.message() + " " +
                             LargestViolationsText(program_, user_normal) +
                             ".");
        break;
      }
    }

    // The outer loop, then the Newton step of the subproblem.
    if (!UpdateSubproblem(c, violation, step.step_norm)) break;
    const Subproblem& current = outer_->subproblem();
    Vector dx, dlambda;
    const SparseMatrix& model_hessian =
        quasi_newton_ ? quasi_newton_->hessian() : evaluator_->hessian();
    if (!newton_.Compute(current, iterate_, model_hessian, &dx, &dlambda, &step,
                         &error)) {
      termination_.Fail(error);
      break;
    }
    RefineActiveSet(options_.newton_step, &newton_, merit_, current, iterate_,
                    &dx, &dlambda);
    newton_.EnsureProjectedDescent(current, iterate_, &dx, &dlambda);

    // The search along it, and the move.
    const double cost = evaluator_->cost();
    if (!search_.Search(newton_, current, iterate_, c, dx, dlambda, &step,
                        &error)) {
      termination_.Fail(error);
      break;
    }
    newton_.UpdateRegularizationFloor(step);
    Vector gradient_old;
    SparseMatrix jacobian_old;
    if (quasi_newton_) {
      gradient_old = evaluator_->gradient();
      jacobian_old = evaluator_->jacobian();
    }
    const Vector x_old = iterate_.x;
    const Vector lambda_old = iterate_.lambda;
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
      Vector s(program_.num_tangent);
      evaluator_->Minus(iterate_.x.data(), x_old.data(), s.data());
      Vector y = evaluator_->gradient() - gradient_old;
      if (m_ > 0) {
        y.noalias() += (evaluator_->jacobian() - jacobian_old).transpose() *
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
