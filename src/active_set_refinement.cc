#include "active_set_refinement.h"

#include <vector>

namespace proxnlp::internal {

void RefineActiveSet(const NewtonStepOptions& options, NewtonStep* newton,
                     const MeritFunction& merit, const Subproblem& subproblem,
                     const Iterate& iterate, Eigen::VectorXd* dx,
                     Eigen::VectorXd* dlambda, ActiveSetWorkspace* workspace) {
  using Vector = Eigen::VectorXd;
  ActiveSetWorkspace local;
  ActiveSetWorkspace& w = workspace != nullptr ? *workspace : local;
  ConstraintProjector& projector = merit.projector();
  const HardBounds& bounds = merit.bounds();
  const std::vector<bool>& active = iterate.shifted.active;
  const int m = static_cast<int>(active.size());
  const int max_rounds = options.max_num_active_set_iterations;
  if (max_rounds <= 0 || m == 0 || !projector.dense_blocks().empty()) return;
  const double mu = subproblem.mu;
  const NewtonSystem& system = newton->system();
  const Eigen::SparseMatrix<double>& jacobian =
      system.jacobian(merit.evaluator().jacobian());
  KktSolver* kkt = newton->kkt();

  w.first_dx = *dx;
  w.first_dlambda = *dlambda;
  std::vector<bool>& model_active = w.model_active;
  model_active = active;
  bool refined = false;
  for (int round = 1; round <= max_rounds; ++round) {
    Vector& shift = w.shift;
    shift.noalias() = jacobian * *dx;
    Vector& predicted = w.predicted;
    predicted = iterate.shifted.shifted + shift;
    std::vector<bool>& next_active = w.next_active;
    projector.ComputeProxActiveSet(predicted, mu, &next_active);
    Vector& normal = w.normal;
    projector.ProxResidual(predicted, mu, &normal);
    bounds.ClearRows(&next_active, &normal);
    if (next_active == model_active) break;
    model_active.swap(next_active);
    int changed = 0;
    for (int i = 0; i < m; ++i) changed += model_active[i] != active[i];
    if (changed > options.max_num_active_set_changes) break;
    Vector& r_x = w.r_x;
    Vector& r_lambda = w.r_lambda;
    w.plus = normal / mu;
    ComputeNewtonResiduals(merit, subproblem, iterate, model_active, w.plus,
                           shift, &r_x, &r_lambda, &w.residual_multipliers);
    bounds.ZeroBindingCoordinates(&r_x);
    // k changed rows are a change of rank ≤ 2k of the matrix the solver
    // has factored, so GMRES preconditioned by that factor solves the round
    // in at most 2k + 1 products (exact arithmetic), with no new
    // factorisation (a refactorisation per round cost more than it saved
    // on the pose graphs). When GMRES does not converge (the change is
    // ill-conditioned against the factor: small μ, rows of very different
    // scales), the round is factored anew: without, the step keeps the
    // iterate's active set, runs through the rows it crosses, and the line
    // search cuts it to a sliver (docs/algorithm.md, "Active-set rounds").
    Vector& round_dx = w.round_dx;
    Vector& round_dlambda = w.round_dlambda;
    if (!kkt->SolveWithLastFactorization(
            system.hessian(), jacobian, model_active, mu, r_x, r_lambda,
            changed + options.max_num_active_set_changes, &round_dx,
            &round_dlambda) &&
        !newton->SolveForActiveSet(subproblem, model_active, r_x, r_lambda,
                                   &round_dx, &round_dlambda)) {
      break;
    }
    // GMRES checks no inertia: the model must at least curve upwards along
    // the step, (H + δI + J_AᵀJ_A/μ) positive on dx. GMRES leaves the
    // binding coordinates at rounding level; they are fixed.
    bounds.ZeroBindingCoordinates(&round_dx);
    Vector& j_dx = w.j_dx;
    j_dx.noalias() = jacobian * round_dx;
    w.h_dx.noalias() =
        system.hessian().selfadjointView<Eigen::Lower>() * round_dx;
    double curvature =
        round_dx.dot(w.h_dx) +
        kkt->last_factorization_regularization() * round_dx.squaredNorm();
    for (int i = 0; i < m; ++i) {
      if (model_active[i]) curvature += j_dx[i] * j_dx[i] / mu;
    }
    if (!(curvature > 0.0)) break;
    // With hard bounds the round must not push a coordinate at its bound
    // out of the box: the projection would hold it and bend the step the
    // binding set was chosen for (the search then crawls).
    if (bounds.PushesOutOfBox(iterate.x, round_dx)) break;
    *dx = round_dx;
    *dlambda = round_dlambda;
    refined = true;
  }
  // The line search needs a descent direction, which the step from the
  // current active set is by the inertia correction; a model step on a
  // nonconvex piece need not be.
  if (refined &&
      !(merit.DirectionalDerivative(subproblem, iterate.shifted, iterate.lambda,
                                    iterate.x, *dx, *dlambda) < 0.0)) {
    *dx = w.first_dx;
    *dlambda = w.first_dlambda;
  }
}

}  // namespace proxnlp::internal
