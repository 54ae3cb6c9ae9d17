#include "newton_step.h"

#include <algorithm>

#include "inf_norm.h"
#include "wall_time.h"

namespace proxnlp::internal {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

// Regularization memory (UpdateRegularizationFloor): after a step the line
// search cut below kShortStepSize, the next Newton systems start from δ ≥
// max(min_step_regularization, kFloorGrowth × the cut step's δ); each full
// step divides that floor by kFloorDecay, and below min_step_regularization
// it is dropped; a full step that decreased the merit by at least
// regularization_floor_drop_ratio times the model's prediction drops it at
// once.
constexpr double kShortStepSize = 0.1;
constexpr double kFloorGrowth = 2.0;
constexpr double kFloorDecay = 10.0;

}  // namespace

NewtonStep::NewtonStep(const NewtonStepOptions& options, KktSolver* kkt,
                       ConstraintProjector* projector, HardBounds* bounds,
                       const MeritFunction& merit,
                       const std::vector<int>& diagonal, int num_constraints)
    : options_(options),
      kkt_(kkt),
      projector_(projector),
      bounds_(bounds),
      merit_(merit),
      system_(diagonal),
      num_constraints_(num_constraints) {
  // The workspace at its sizes now, so that no iteration allocates it.
  const int n = static_cast<int>(diagonal.size());
  const int m = num_constraints;
  for (Vector* v : {&r_x_, &first_dx_, &predicted_, &fixed_r_x_}) {
    v->resize(n);
  }
  for (Vector* v : {&r_lambda_, &zero_shift_, &residual_multipliers_,
                    &first_dlambda_, &active_dlambda_}) {
    v->resize(m);
  }
  fixed_tangents_.reserve(n);
  first_binding_.reserve(n);
  if (bounds->enabled()) system_.ReserveMask(merit.evaluator().jacobian());
}

bool NewtonStep::Compute(const Subproblem& subproblem, const Iterate& iterate,
                         SparseMatrix* model_hessian, Vector* dx,
                         Vector* dlambda, StepInfo* step,
                         std::string* failure) {
  system_.Reset(model_hessian);
  if (options_.rho > 0.0) system_.AddToDiagonal(options_.rho);
  // The same right-hand sides serve every solve of this step; r_x is also
  // the Lagrangian gradient the re-solves below predict from.
  Vector& r_x = r_x_;
  Vector& r_lambda = r_lambda_;
  zero_shift_.setZero(num_constraints_);
  ComputeNewtonResiduals(merit_, subproblem, iterate, iterate.shifted.active,
                         iterate.shifted.lambda_plus, zero_shift_, &r_x,
                         &r_lambda, &residual_multipliers_);
  KktSolveStats stats;
  // The regularization floor is counted as extra regularization, so that
  // re-solves that restore the unmasked H restore it too.
  double extra_regularization = regularization_floor_;
  if (!bounds_->enabled()) {
    if (regularization_floor_ > 0.0) {
      system_.AddToDiagonal(regularization_floor_);
    }
    if (!SolveForBindingSet(subproblem, iterate, r_x, r_lambda, dx, dlambda,
                            &stats, &extra_regularization, failure)) {
      return false;
    }
    step->regularization = stats.regularization + extra_regularization;
    return true;
  }
  bounds_->ComputeBindingSet(
      iterate.x,
      merit_.Gradient(subproblem, iterate.shifted, iterate.lambda, iterate.x));
  unmasked_hessian_ = system_.hessian();
  const SparseMatrix& unmasked_hessian = unmasked_hessian_;
  if (regularization_floor_ > 0.0) system_.AddToDiagonal(regularization_floor_);
  const SparseMatrix& jacobian = merit_.evaluator().jacobian();
  bounds_->FixedTangents(static_cast<int>(r_x.size()), &fixed_tangents_);
  system_.Mask(fixed_tangents_, jacobian);
  if (!SolveForBindingSet(subproblem, iterate, r_x, r_lambda, dx, dlambda,
                          &stats, &extra_regularization, failure)) {
    return false;
  }
  // The binding set read off the gradient misses what the step itself
  // shows: a coordinate at its bound that the step pushes out (its
  // projection would then distort the step of the others), and, when the
  // model is convex (no inertia correction) and without cone blocks, a
  // fixed coordinate whose predicted Lagrangian gradient points into the
  // box (the step would rather move it inwards). Such steps are re-solved
  // with the corrected set (docs/algorithm.md, "Hard bounds").
  first_dx_ = *dx;
  first_dlambda_ = *dlambda;
  first_binding_ = bounds_->binding();
  const double first_extra_regularization = extra_regularization;
  bool resolved = false;
  for (int resolve = 0; resolve < options_.max_num_binding_set_resolves;
       ++resolve) {
    Vector& predicted = predicted_;
    const bool release = projector_->dense_blocks().empty() &&
                         stats.regularization + extra_regularization == 0.0;
    if (release) {
      predicted = r_x;
      predicted.noalias() +=
          unmasked_hessian.selfadjointView<Eigen::Lower>() * *dx;
      if (num_constraints_ > 0) {
        Vector& active_dlambda = active_dlambda_;
        active_dlambda = *dlambda;
        for (int i = 0; i < num_constraints_; ++i) {
          if (!iterate.shifted.active[i]) active_dlambda[i] = 0.0;
        }
        predicted.noalias() += jacobian.transpose() * active_dlambda;
      }
    }
    if (!bounds_->UpdateBindingSetFromStep(iterate.x, *dx,
                                           release ? &predicted : nullptr)) {
      break;
    }
    Remask(unmasked_hessian, extra_regularization);
    if (!SolveForBindingSet(subproblem, iterate, r_x, r_lambda, dx, dlambda,
                            &stats, &extra_regularization, failure)) {
      return false;
    }
    resolved = true;
  }
  // A re-solved step must still descend along the projected path; the
  // first one does (the binding set makes it so, Bertsekas 1982).
  if (resolved && !(merit_.ProjectedDirectionalDerivative(
                        subproblem, iterate.shifted, iterate.lambda, iterate.x,
                        *dx, *dlambda) < 0.0)) {
    *dx = first_dx_;
    *dlambda = first_dlambda_;
    bounds_->set_binding(first_binding_);
    extra_regularization = first_extra_regularization;
    Remask(unmasked_hessian, extra_regularization);
  }
  step->regularization = stats.regularization + extra_regularization;
  return true;
}

void NewtonStep::Remask(const SparseMatrix& hessian, double regularization) {
  system_.RestoreValues(hessian);
  if (regularization > 0.0) system_.AddToDiagonal(regularization);
  bounds_->FixedTangents(static_cast<int>(hessian.cols()), &fixed_tangents_);
  system_.Mask(fixed_tangents_, merit_.evaluator().jacobian());
}

bool NewtonStep::SolveForBindingSet(const Subproblem& subproblem,
                                    const Iterate& iterate, const Vector& r_x,
                                    const Vector& r_lambda, Vector* dx,
                                    Vector* dlambda, KktSolveStats* stats,
                                    double* extra_regularization,
                                    std::string* failure) {
  // A block with a dense Π_N Jacobian P = S² enters with rows S J (see
  // docs/algorithm.md): the condensed system is then H + Jᵀ P J/μ.
  const SparseMatrix* jacobian =
      &system_.jacobian(merit_.evaluator().jacobian());
  if (!projector_->dense_blocks().empty()) {
    scaled_jacobian_ = *jacobian;
    if (!projector_->ScaleDenseRows(&scaled_jacobian_)) {
      *failure =
          "Internal error: a constraint block's Jacobian rows do not share "
          "one column pattern.";
      return false;
    }
    jacobian = &scaled_jacobian_;
  }
  Vector& fixed_r_x = fixed_r_x_;
  fixed_r_x = r_x;
  bounds_->ZeroBindingCoordinates(&fixed_r_x);
  if (!SolveWithStepLimit(subproblem, iterate, *jacobian, fixed_r_x, r_lambda,
                          dx, dlambda, stats, extra_regularization, failure)) {
    return false;
  }
  ++(stats->used_condensed_system ? statistics_.num_condensed_linear_solves
                                  : statistics_.num_full_kkt_linear_solves);
  // The solver's dual unknown w on a dense block is in S-coordinates:
  // dλ = (λ⁺ − λ) + S(w − (λ⁺ − λ)), i.e. P J dx/μ + λ⁺ − λ.
  for (const ConstraintProjector::DenseBlock& block :
       projector_->dense_blocks()) {
    const Vector gap = (iterate.shifted.lambda_plus - iterate.lambda)
                           .segment(block.row_offset, block.size);
    auto d = dlambda->segment(block.row_offset, block.size);
    d = gap + block.square_root * (Vector(d) - gap);
  }
  return true;
}

bool NewtonStep::SolveWithStepLimit(
    const Subproblem& subproblem, const Iterate& iterate,
    const SparseMatrix& jacobian, const Vector& r_x, const Vector& r_lambda,
    Vector* dx, Vector* dlambda, KktSolveStats* stats,
    double* extra_regularization, std::string* failure) {
  // The smallest δ that gives the right inertia can leave K(δ) nearly
  // singular, and the step then dwarfs the iterate: the line search would
  // cut it to a sliver and the iterates crawl. Such a step is re-solved
  // with a larger δ (added to H here, on top of the solver's own), which
  // bends it towards the steepest-descent direction, like a trust region.
  const double step_limit =
      options_.max_step_to_iterate_ratio * std::max(1.0, InfNorm(iterate.x));
  for (;;) {
    std::string error;
    const double start = WallTimeInSeconds();
    const bool solved =
        kkt_->Solve(system_.hessian(), jacobian, iterate.shifted.active,
                    subproblem.mu, r_x, r_lambda, dx, dlambda, stats, &error);
    statistics_.time_in_seconds += WallTimeInSeconds() - start;
    statistics_.num_factorizations += stats->num_factorizations;
    if (!solved) {
      *failure = "Numerical breakdown in the linear solver: " + error;
      return false;
    }
    const double delta = stats->regularization + *extra_regularization;
    if (InfNorm(*dx) <= step_limit ||
        10.0 * delta > options_.max_regularization) {
      return true;
    }
    const double increase =
        std::max(10.0 * delta, options_.min_step_regularization) -
        *extra_regularization;
    system_.AddToDiagonal(increase);
    *extra_regularization += increase;
  }
}

bool NewtonStep::SolveForActiveSet(const Subproblem& subproblem,
                                   const std::vector<bool>& active,
                                   const Vector& r_x, const Vector& r_lambda,
                                   Vector* dx, Vector* dlambda) {
  KktSolveStats stats;
  std::string error;
  const double start = WallTimeInSeconds();
  const bool solved = kkt_->Solve(
      system_.hessian(), system_.jacobian(merit_.evaluator().jacobian()),
      active, subproblem.mu, r_x, r_lambda, dx, dlambda, &stats, &error);
  statistics_.time_in_seconds += WallTimeInSeconds() - start;
  statistics_.num_factorizations += stats.num_factorizations;
  if (solved) {
    ++(stats.used_condensed_system ? statistics_.num_condensed_linear_solves
                                   : statistics_.num_full_kkt_linear_solves);
  }
  return solved;
}

void NewtonStep::EnsureProjectedDescent(const Subproblem& subproblem,
                                        const Iterate& iterate, Vector* dx,
                                        Vector* dlambda) const {
  // Rare, but without it a step that does not descend along the projected
  // path makes the search cycle (docs/algorithm.md, "Hard bounds").
  if (!bounds_->enabled() || merit_.ProjectedDirectionalDerivative(
                                 subproblem, iterate.shifted, iterate.lambda,
                                 iterate.x, *dx, *dlambda) < 0.0) {
    return;
  }
  *dx =
      -merit_.Gradient(subproblem, iterate.shifted, iterate.lambda, iterate.x);
  bounds_->HoldAtBounds(iterate.x, dx);
  *dlambda = iterate.shifted.lambda_plus - iterate.lambda;
}

void NewtonStep::UpdateRegularizationFloor(const StepInfo& step) {
  // A step cut short means the model is trusted too far, and the smallest δ
  // with the right inertia left a nearly flat direction along which the
  // constraints curve. A larger δ bends the next steps towards the merit's
  // gradient instead of cutting them. Only with constraint rows, where that
  // curvature enters the merit through 1/μ; without, the line search is the
  // cost's own. Not with penalties either: there a short step is a kink of
  // the prox, and the floor made the coupled lasso test cycle.
  if (num_constraints_ == 0 || projector_->has_penalties()) return;
  if (step.step_size < kShortStepSize) {
    regularization_floor_ = std::max(options_.min_step_regularization,
                                     kFloorGrowth * step.regularization);
  } else if (step.step_size == 1.0) {
    // As Levenberg–Marquardt reads its damping off the ratio of actual to
    // predicted decrease: a ratio well above 1 means the merit barely
    // curves along the step (a linear objective along rows not yet active,
    // say), whose length the floor's δ alone set, so each ÷10 only lets
    // the next step grow tenfold towards what the merit allows.
    const double predicted_decrease = -0.5 * step.merit_slope;
    const bool nearly_linear =
        predicted_decrease > 0.0 &&
        step.merit_decrease >=
            options_.regularization_floor_drop_ratio * predicted_decrease;
    regularization_floor_ /= kFloorDecay;
    if (nearly_linear ||
        regularization_floor_ < options_.min_step_regularization) {
      regularization_floor_ = 0.0;
    }
  }
}

}  // namespace proxnlp::internal
