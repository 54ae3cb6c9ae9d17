#include "step_search.h"

#include <algorithm>
#include <limits>
#include <utility>

#include "inf_norm.h"
#include "line_search.h"

namespace proxnlp::internal {
namespace {

// GMRES iterations of the second-order correction's solve: the system
// factored for the step differs from this one at most in the rows the
// active-set rounds changed.
constexpr int kSecondOrderGmresIterations = 10;

}  // namespace

StepSearch::StepSearch(const StepSearchOptions& options, Evaluator* evaluator,
                       const MeritFunction& merit)
    : options_(options), evaluator_(evaluator), merit_(merit) {
  // The workspace at its sizes now, so that no iteration allocates it.
  const auto n = evaluator->gradient().size();
  const auto m = evaluator->constraints().size();
  for (Vector* v : {&correction_, &more_, &scaled_step_, &zero_r_x_}) {
    v->resize(n);
  }
  for (Vector* v : {&trial_lambda_, &c_trial_, &correction_dlambda_,
                    &more_dlambda_, &linearization_error_,
                    &correction_r_lambda_}) {
    v->resize(m);
  }
  if (options_.nonmonotone_memory > 0) {
    recent_merits_.assign(options_.nonmonotone_memory, 0.0);
  }
}

void StepSearch::StartSubproblem() {
  num_recent_merits_ = 0;
  oldest_recent_merit_ = 0;
  monotone_ = false;
}

void StepSearch::Remember(double merit) {
  const int capacity = options_.nonmonotone_memory;
  if (capacity <= 0) return;
  if (static_cast<int>(recent_merits_.size()) != capacity) {
    recent_merits_.assign(capacity, 0.0);
    num_recent_merits_ = 0;
    oldest_recent_merit_ = 0;
  }
  if (num_recent_merits_ < capacity) {
    recent_merits_[(oldest_recent_merit_ + num_recent_merits_) % capacity] =
        merit;
    ++num_recent_merits_;
  } else {
    recent_merits_[oldest_recent_merit_] = merit;
    oldest_recent_merit_ = (oldest_recent_merit_ + 1) % capacity;
  }
}

bool StepSearch::ComputeSecondOrderCorrection(
    const NewtonStep& newton, const Subproblem& subproblem,
    const Iterate& iterate, const Vector& c, const Vector& c_full,
    const Vector& dx, Vector* correction, Vector* correction_dlambda) {
  Vector& error = linearization_error_;
  error = c_full - c;
  error.noalias() -= evaluator_->jacobian() * dx;
  const int m = static_cast<int>(c.size());
  Vector& r_lambda = correction_r_lambda_;
  r_lambda.setZero(m);
  bool curved = false;
  for (int i = 0; i < m; ++i) {
    if (!iterate.shifted.active[i]) continue;
    r_lambda[i] = error[i];
    curved = curved || error[i] != 0.0;
  }
  if (!curved) return false;
  zero_r_x_.setZero(dx.size());
  const NewtonSystem& system = newton.system();
  if (!newton.kkt()->SolveWithLastFactorization(
          system.hessian(), system.jacobian(evaluator_->jacobian()),
          iterate.shifted.active, subproblem.mu, zero_r_x_, r_lambda,
          kSecondOrderGmresIterations, correction, correction_dlambda)) {
    return false;
  }
  merit_.bounds().ZeroBindingCoordinates(correction);
  return correction->allFinite() && InfNorm(*correction) <= InfNorm(dx);
}

bool StepSearch::Search(const NewtonStep& newton, const Subproblem& subproblem,
                        const Iterate& iterate, const Vector& c,
                        const Vector& dx, const Vector& dlambda, StepInfo* step,
                        std::string* failure) {
  const HardBounds& bounds = merit_.bounds();
  const ConstraintProjector& projector = merit_.projector();
  const Vector& x = iterate.x;
  const Vector& lambda = iterate.lambda;
  // With hard bounds the search runs along the projected path, which
  // EnsureProjectedDescent made a descent path; the test keeps the
  // unprojected slope, the stricter one (docs/algorithm.md).
  const double directional_derivative = merit_.DirectionalDerivative(
      subproblem, iterate.shifted, lambda, x, dx, dlambda);
  const double merit0 =
      merit_.Value(subproblem, evaluator_->cost(), c, lambda, x);

  trial_x_.resize(x.size());
  Vector& c_trial = c_trial_;
  // Why the last rejected trial was rejected, for the failure message.
  std::string trial_error;
  // The correction d of the curved path x ⊕ (α dx + α² d), λ + α dλ +
  // α² dλ_d, when has_correction_; the straight path otherwise.
  has_correction_ = false;
  Vector& correction = correction_;
  Vector& correction_dlambda = correction_dlambda_;
  // α dx + α² d into scaled_step_.
  auto path_step = [&](double alpha) -> const Vector& {
    scaled_step_ = alpha * dx;
    if (has_correction_) scaled_step_ += (alpha * alpha) * correction;
    return scaled_step_;
  };
  // The merit and F at the last trial, which is the accepted one on success.
  double trial_merit = 0.0;
  double trial_cost = 0.0;
  const double cost0 = evaluator_->cost();
  auto merit_at = [&](double alpha) {
    double cost_trial = 0.0;
    const Vector& scaled_step = path_step(alpha);
    if (!evaluator_->Plus(x.data(), scaled_step.data(), trial_x_.data())) {
      trial_error = "Plus gave a non-finite or invalid point";
      return std::numeric_limits<double>::infinity();
    }
    // The search runs along the projected path Π_box(x + α dx).
    bounds.Project(&trial_x_);
    if (!evaluator_->EvaluateValues(trial_x_.data(), &cost_trial, &c_trial,
                                    &trial_error)) {
      return std::numeric_limits<double>::infinity();
    }
    trial_lambda_ = lambda + alpha * dlambda;
    if (has_correction_) {
      trial_lambda_ += (alpha * alpha) * correction_dlambda;
    }
    trial_merit =
        merit_.Value(subproblem, cost_trial, c_trial, trial_lambda_, trial_x_);
    trial_cost = cost_trial;
    return trial_merit;
  };
  // Second-order correction: when the full step fails, usually because the
  // constraints curve away from their linearisation (the Maratos effect),
  // the search bends the path by α² d, which cancels that curvature's
  // error at α = 1 and keeps the slope at α = 0. Each bend adds the
  // correction of the error left at the last corrected full step, as
  // IPOPT's repeated second-order corrections do.
  const bool may_bend = options_.line_search.max_bends > 0 && c.size() > 0 &&
                        !projector.has_penalties() &&
                        projector.dense_blocks().empty();
  auto bend = [&] {
    if (!may_bend) return false;
    if (!ComputeSecondOrderCorrection(newton, subproblem, iterate, c, c_trial,
                                      dx, &more_, &more_dlambda_)) {
      return false;
    }
    if (!has_correction_) {
      correction = more_;
      correction_dlambda = more_dlambda_;
      has_correction_ = true;
    } else {
      correction += more_;
      correction_dlambda += more_dlambda_;
    }
    return true;
  };
  // Nonmonotone test (Grippo, Lampariello and Lucidi): compare with the
  // largest merit of the last few iterations of this subproblem, so that
  // full Newton steps along curved constraints, or across a far start's
  // bad region, are not cut short. From an iterate without an active row
  // the minimizer watches each rise (merit_watchdog.h) and may switch to
  // the monotone test.
  double reference = -std::numeric_limits<double>::infinity();
  if (!monotone_) {
    for (int k = 0; k < num_recent_merits_; ++k) {
      reference = std::max(reference, recent_merits_[k]);
    }
  }
  const LineSearchResult search =
      ArmijoBacktracking(options_.line_search, merit0, directional_derivative,
                         reference, merit_at, bend);
  Remember(merit0);
  // Without augmented-Lagrangian rows the nonmonotone test has no curved
  // constraint to let full steps through, and an increase it accepts on a
  // step the box cuts comes from the projection's kink: after one such
  // increase the subproblem goes on with the monotone test
  // (docs/algorithm.md, "The line search").
  if (bounds.only_bound_rows() && !monotone_ && search.step_size > 0.0 &&
      trial_merit > merit0) {
    Vector& full_step = scaled_step_;
    full_step.resize(x.size());
    monotone_ = evaluator_->Plus(x.data(), dx.data(), full_step.data()) &&
                bounds.Project(&full_step);
  }
  num_evaluations_ += search.num_evaluations;
  step->line_search_evaluations = search.num_evaluations;
  if (search.step_size == 0.0) {
    *failure = "Line search failed: every trial point down to step " +
               std::to_string(options_.line_search.min_step_size) +
               " failed to evaluate or was not finite (last: " + trial_error +
               ").";
    return false;
  }
  step->step_size = search.step_size;
  step->step_norm = InfNorm(path_step(search.step_size));
  step->merit_decrease = merit0 - trial_merit;
  step->cost_decrease = cost0 - trial_cost;
  step->merit_slope = directional_derivative;
  return true;
}

bool StepSearch::Retreat(const Vector& x_old, const Vector& lambda_old,
                         const Vector& dx, const Vector& dlambda,
                         StepInfo* step, Vector* x, Vector* lambda,
                         std::string* error) {
  for (double alpha = 0.5 * step->step_size;; alpha *= 0.5) {
    // Below the smallest step, the current iterate is the last try.
    if (alpha < options_.line_search.min_step_size) alpha = 0.0;
    scaled_step_ = alpha * dx;
    if (evaluator_->Plus(x_old.data(), scaled_step_.data(), x->data())) {
      merit_.bounds().Project(x);
      *lambda = lambda_old + alpha * dlambda;
      if (evaluator_->EvaluateDerivatives(x->data(), *lambda, error)) {
        step->step_size = alpha;
        step->step_norm = alpha * InfNorm(dx);
        return true;
      }
    }
    if (alpha == 0.0) return false;
  }
}

}  // namespace proxnlp::internal
