#include "minimizer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "kkt_solver.h"
#include "line_search_interpolation.h"

namespace proxnlp::internal {
namespace {

using Vector = Eigen::VectorXd;

double Now() {
  return std::chrono::duration<double>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

double InfNorm(const Vector& v) {
  return v.size() == 0 ? 0.0 : v.lpNorm<Eigen::Infinity>();
}

class PdalMinimizer {
 public:
  PdalMinimizer(const Solver::Options& options, LinearSolverType solver_type,
                const Program& program, Evaluator* evaluator,
                double start_time, Solver::Summary* summary)
      : options_(options),
        solver_type_(solver_type),
        program_(program),
        evaluator_(evaluator),
        start_time_(start_time),
        summary_(summary),
        n_(program.num_tangent),
        m_(program.num_constraints) {}

  void Run(const Vector& x0, const Vector& lambda0, MinimizerResult* result);

 private:
  // Π_C, Π_N and the active set of the constraint vector, block by block.
  void Project(const Vector& z, Vector* projection) const {
    projection->resize(m_);
    for (const FunctionBlock& block : program_.constraint_blocks) {
      block.set->Project(z.data() + block.row_offset, block.num_rows,
                         projection->data() + block.row_offset);
    }
  }
  void ProjectOnNormalCone(const Vector& z, Vector* normal) const {
    normal->resize(m_);
    for (const FunctionBlock& block : program_.constraint_blocks) {
      block.set->ProjectOnNormalCone(z.data() + block.row_offset,
                                     block.num_rows,
                                     normal->data() + block.row_offset);
    }
  }
  void ComputeActiveSet(const Vector& z, std::vector<bool>* active) const {
    active->assign(m_, false);
    std::unique_ptr<bool[]> buffer(new bool[std::max(1, m_)]);
    for (const FunctionBlock& block : program_.constraint_blocks) {
      block.set->ComputeActiveSet(z.data() + block.row_offset, block.num_rows,
                                  buffer.get() + block.row_offset);
    }
    for (int i = 0; i < m_; ++i) (*active)[i] = buffer[i];
  }

  // ‖c − Π_C(c)‖∞.
  double Violation(const Vector& c) const {
    Vector normal;
    ProjectOnNormalCone(c, &normal);
    return InfNorm(normal);
  }

  // pdAL merit at (F, c, λ) for the current μ and λ_e.
  double Merit(double cost, const Vector& c, const Vector& lambda,
               const Vector& x) const {
    Vector normal;
    ProjectOnNormalCone(c + mu_ * lambda_e_, &normal);
    double merit = cost + (0.5 / mu_) * normal.squaredNorm() +
                   (0.5 / mu_) * (normal - mu_ * lambda).squaredNorm();
    if (options_.rho > 0.0) merit += 0.5 * options_.rho * ProxDistance(x);
    return merit;
  }

  double ProxDistance(const Vector& x) const {
    Vector delta(n_);
    if (!evaluator_->Minus(x.data(), x_e_.data(), delta.data())) {
      return std::numeric_limits<double>::infinity();
    }
    return delta.squaredNorm();
  }

  // From the evaluation at x_: s = c + μλ_e, λ⁺ = Π_N(s)/μ, active set.
  void UpdateShiftedConstraints() {
    const Vector& c = evaluator_->constraints();
    shifted_ = c + mu_ * lambda_e_;
    ProjectOnNormalCone(shifted_, &normal_);
    lambda_plus_ = normal_ / mu_;
    ComputeActiveSet(shifted_, &active_);
  }

  // ‖∇F + Jᵀλ‖∞ (without the proximal term: this is the original
  // problem's) and ‖c − Π_C(c + λ)‖∞.
  void KktResiduals(const Vector& c, const Vector& lambda, double* dual,
                    double* complementarity) const {
    Vector g = evaluator_->gradient();
    if (m_ > 0) g.noalias() += evaluator_->jacobian().transpose() * lambda;
    *dual = InfNorm(g);
    Vector projected;
    Project(c + lambda, &projected);
    *complementarity = InfNorm(c - projected);
  }

  // ∇F + Jᵀλ (+ the proximal term).
  Vector LagrangianGradient(const Vector& lambda) const {
    Vector g = evaluator_->gradient();
    if (m_ > 0) g.noalias() += evaluator_->jacobian().transpose() * lambda;
    if (options_.rho > 0.0) {
      Vector delta(n_);
      evaluator_->Minus(x_.data(), x_e_.data(), delta.data());
      g += options_.rho * delta;
    }
    return g;
  }

  void ResetTolerances() {
    eta_ = std::max(options_.eta_init * std::pow(mu_, 0.1),
                    options_.primal_tolerance);
    omega_ = std::max(options_.omega_init * mu_, options_.dual_tolerance);
  }

  // BFGS: writes the dense model into the Hessian's (full lower) pattern.
  void WriteQuasiNewtonHessian() {
    Evaluator::SparseMatrix* h = evaluator_->mutable_hessian();
    for (int col = 0; col < h->outerSize(); ++col) {
      for (Evaluator::SparseMatrix::InnerIterator it(*h, col); it; ++it) {
        it.valueRef() = bfgs_(it.row(), col);
      }
    }
  }
  void UpdateQuasiNewton(const Vector& s, const Vector& y) {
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

  bool Evaluate(std::string* error) {
    return evaluator_->EvaluateDerivatives(x_.data(), lambda_, error);
  }

  void Terminate(TerminationType type, const std::string& message) {
    summary_->termination_type = type;
    summary_->message = message;
  }

  const Solver::Options& options_;
  LinearSolverType solver_type_;
  const Program& program_;
  Evaluator* evaluator_;
  double start_time_;
  Solver::Summary* summary_;
  const int n_;
  const int m_;

  Vector x_, x_e_;
  Vector lambda_, lambda_e_, lambda_plus_;
  Vector shifted_, normal_;
  std::vector<bool> active_;
  double mu_ = 0.0;
  double eta_ = 0.0;
  double omega_ = 0.0;
  // Constraint progress measure at the last outer iteration.
  double last_progress_ = std::numeric_limits<double>::infinity();
  Eigen::MatrixXd bfgs_;
};

void PdalMinimizer::Run(const Vector& x0, const Vector& lambda0,
                        MinimizerResult* result) {
  x_ = x0;
  x_e_ = x0;
  lambda_ = lambda0;
  lambda_e_ = lambda0;
  mu_ = options_.mu_init;
  ResetTolerances();
  const bool quasi_newton =
      options_.hessian_approximation == HessianApproximation::BFGS;
  if (quasi_newton) bfgs_ = Eigen::MatrixXd::Identity(n_, n_);

  KktSolverOptions kkt_options;
  kkt_options.type = solver_type_;
  kkt_options.min_regularization = options_.min_regularization;
  kkt_options.max_regularization = options_.max_regularization;
  kkt_options.regularization_increase_factor =
      options_.regularization_increase_factor;
  kkt_options.max_num_refinement_steps = options_.max_num_refinement_steps;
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
  summary_->initial_cost = evaluator_->cost();
  if (quasi_newton) WriteQuasiNewtonHessian();

  double linear_solver_time = 0.0;
  double last_step_size = 0.0, last_step_norm = 0.0, last_regularization = 0.0;
  int last_line_search_evaluations = 0;
  double previous_iteration_end = Now();
  Vector lambda_result = lambda_;
  int outer_iterations = 0;
  bool done = false;

  for (int iteration = 0; !done; ++iteration) {
    UpdateShiftedConstraints();
    // A copy: line-search trials overwrite the evaluator's values.
    const Vector c = evaluator_->constraints();
    const double violation = Violation(c);
    // Two multiplier estimates certify optimality: λ⁺ = Π_N(c + μλ_e)/μ and
    // the dual iterate λ. λ⁺ is exact in the limit but carries the rounding
    // error of c amplified by 1/μ, which dominates once μ is tiny; λ is
    // smooth. Report the better certificate; both are checked in full.
    const Vector* certificate = &lambda_plus_;
    double dual = 0.0, complementarity = 0.0;
    KktResiduals(c, lambda_plus_, &dual, &complementarity);
    if (m_ > 0) {
      double dual_iterate = 0.0, complementarity_iterate = 0.0;
      KktResiduals(c, lambda_, &dual_iterate, &complementarity_iterate);
      if (std::max(dual_iterate / options_.dual_tolerance,
                   complementarity_iterate / options_.primal_tolerance) <
          std::max(dual / options_.dual_tolerance,
                   complementarity / options_.primal_tolerance)) {
        certificate = &lambda_;
        dual = dual_iterate;
        complementarity = complementarity_iterate;
      }
    }

    IterationSummary row;
    row.iteration = iteration;
    row.outer_iteration = outer_iterations;
    row.cost = evaluator_->cost();
    row.merit = Merit(row.cost, c, lambda_, x_);
    row.primal_infeasibility = violation;
    row.dual_infeasibility = dual;
    row.step_norm = last_step_norm;
    row.step_size = last_step_size;
    row.regularization = last_regularization;
    row.mu = mu_;
    row.line_search_evaluations = last_line_search_evaluations;
    const double now = Now();
    row.iteration_time_in_seconds = now - previous_iteration_end;
    row.cumulative_time_in_seconds = now - start_time_;
    previous_iteration_end = now;
    summary_->iterations.push_back(row);
    summary_->num_iterations = iteration;
    summary_->final_cost = row.cost;
    summary_->primal_infeasibility = violation;
    summary_->dual_infeasibility = dual;
    summary_->complementarity = complementarity;
    summary_->final_mu = mu_;
    result->x = x_;
    result->multipliers = *certificate;

    if (options_.minimizer_progress_to_stdout) {
      if (iteration == 0) {
        std::printf(
            "iter      cost         primal      dual        mu        "
            "step      reg       outer  time\n");
      }
      std::printf(
          "%4d  % .6e  %.2e  %.2e  %.2e  %.2e  %.2e  %4d  %.2e\n",
          iteration, row.cost, violation, dual, mu_, row.step_size,
          row.regularization, outer_iterations, row.cumulative_time_in_seconds);
    }

    if (violation <= options_.primal_tolerance &&
        complementarity <= options_.primal_tolerance &&
        dual <= options_.dual_tolerance) {
      Terminate(TerminationType::CONVERGENCE,
                "Primal and dual infeasibility below tolerance.");
      break;
    }
    bool stop_by_callback = false;
    for (IterationCallback* callback : options_.callbacks) {
      const CallbackReturnType answer = (*callback)(row);
      if (answer == ceres::SOLVER_ABORT) {
        Terminate(TerminationType::USER_FAILURE,
                  "User callback returned SOLVER_ABORT.");
        stop_by_callback = true;
        break;
      }
      if (answer == ceres::SOLVER_TERMINATE_SUCCESSFULLY) {
        Terminate(TerminationType::USER_SUCCESS,
                  "User callback returned SOLVER_TERMINATE_SUCCESSFULLY.");
        stop_by_callback = true;
        break;
      }
    }
    if (stop_by_callback) break;
    if (iteration >= options_.max_num_iterations) {
      Terminate(TerminationType::NO_CONVERGENCE,
                "Maximum number of iterations reached.");
      break;
    }
    if (now - start_time_ >= options_.max_solver_time_in_seconds) {
      Terminate(TerminationType::NO_CONVERGENCE,
                "Maximum solver time reached.");
      break;
    }

    // BCL outer update once the subproblem is solved to ω.
    for (int update = 0; m_ > 0 && update < 8; ++update) {
      const double inner = InfNorm(LagrangianGradient(lambda_plus_));
      if (inner > omega_) break;
      ++outer_iterations;
      Vector projected_shift;
      Project(c + mu_ * lambda_plus_, &projected_shift);
      const double progress = InfNorm(c - projected_shift);
      const double previous_progress = last_progress_;
      last_progress_ = progress;
      if (progress <= eta_) {
        lambda_e_ = lambda_plus_;
        lambda_ = lambda_plus_;
        eta_ = std::max(eta_ * std::pow(mu_, options_.eta_exponent),
                        options_.primal_tolerance);
        omega_ = std::max(omega_ * std::pow(mu_, options_.omega_exponent),
                          options_.dual_tolerance);
        x_e_ = x_;
      } else if (progress <=
                 options_.mu_keep_progress_ratio * previous_progress) {
        // The constraints improved fast at this μ: the multiplier update is
        // working, so keep μ (shrinking it only worsens conditioning) and
        // keep the tolerances.
        lambda_e_ = lambda_plus_;
        lambda_ = lambda_plus_;
        x_e_ = x_;
      } else {
        if (mu_ <= options_.mu_min) {
          // μ cannot shrink: if the violation is stationary for ½‖c − Π_C(c)‖²,
          // no feasible point is reachable from here.
          Vector normal;
          ProjectOnNormalCone(c, &normal);
          const double stationarity =
              m_ > 0 ? InfNorm(evaluator_->jacobian().transpose() * normal)
                     : 0.0;
          if (stationarity <= options_.dual_tolerance) {
            Terminate(TerminationType::INFEASIBLE,
                      "Converged to a stationary point of the constraint "
                      "violation that is not feasible (violation " +
                          std::to_string(violation) + ").");
            done = true;
          }
          break;
        }
        mu_ = std::max(mu_ * options_.mu_update_factor, options_.mu_min);
        ResetTolerances();
      }
      UpdateShiftedConstraints();
    }
    if (done) break;

    // Newton step on the pdAL optimality system.
    Vector r_x = evaluator_->gradient();
    Vector lambda_active = lambda_;
    for (int i = 0; i < m_; ++i) {
      if (!active_[i]) lambda_active[i] = 0.0;
    }
    if (m_ > 0) r_x.noalias() += evaluator_->jacobian().transpose() * lambda_active;
    if (options_.rho > 0.0) {
      Vector delta(n_);
      evaluator_->Minus(x_.data(), x_e_.data(), delta.data());
      r_x += options_.rho * delta;
      Evaluator::SparseMatrix* h = evaluator_->mutable_hessian();
      for (int index : evaluator_->hessian_diagonal()) {
        h->valuePtr()[index] += options_.rho;
      }
    }
    const Vector r_lambda = mu_ * (lambda_plus_ - lambda_);
    Vector dx, dlambda;
    KktSolveStats stats;
    const double linear_start = Now();
    const bool solved =
        kkt->Solve(evaluator_->hessian(), evaluator_->jacobian(), active_, mu_,
                   r_x, r_lambda, &dx, &dlambda, &stats, &error);
    linear_solver_time += Now() - linear_start;
    summary_->num_factorizations += stats.num_factorizations;
    if (!solved) {
      Terminate(TerminationType::FAILURE,
                "Numerical breakdown in the linear solver: " + error);
      break;
    }
    last_regularization = stats.regularization;

    // Armijo backtracking on the merit along (dx, dλ).
    Vector lambda_gradient_weights = 2.0 * lambda_plus_ - lambda_;
    for (int i = 0; i < m_; ++i) {
      if (!active_[i]) lambda_gradient_weights[i] = lambda_plus_[i];
    }
    Vector merit_gradient = evaluator_->gradient();
    if (m_ > 0) {
      merit_gradient.noalias() +=
          evaluator_->jacobian().transpose() * lambda_gradient_weights;
    }
    if (options_.rho > 0.0) {
      Vector delta(n_);
      evaluator_->Minus(x_.data(), x_e_.data(), delta.data());
      merit_gradient += options_.rho * delta;
    }
    const double directional_derivative =
        merit_gradient.dot(dx) - mu_ * (lambda_plus_ - lambda_).dot(dlambda);
    const double merit0 = Merit(evaluator_->cost(), c, lambda_, x_);

    Vector x_trial(x_.size()), lambda_trial(m_), c_trial;
    double alpha = 1.0;
    double accepted_alpha = 0.0;
    double previous_alpha = -1.0, previous_phi = 0.0;
    int evaluations = 0;
    for (;;) {
      ++evaluations;
      double cost_trial = 0.0;
      double phi = std::numeric_limits<double>::infinity();
      const Vector step = alpha * dx;
      if (evaluator_->Plus(x_.data(), step.data(), x_trial.data()) &&
          evaluator_->EvaluateValues(x_trial.data(), &cost_trial, &c_trial,
                                     nullptr)) {
        lambda_trial = lambda_ + alpha * dlambda;
        phi = Merit(cost_trial, c_trial, lambda_trial, x_trial);
      }
      const bool finite = std::isfinite(phi);
      // Near a solution the decrease is below the rounding error of the
      // merit itself; a test without this slack rejects good steps there.
      const double rounding_slack =
          10.0 * std::numeric_limits<double>::epsilon() * std::abs(merit0);
      if (finite && (directional_derivative >= 0.0 ||
                     phi <= merit0 +
                                options_.armijo_c1 * alpha *
                                    directional_derivative +
                                rounding_slack)) {
        accepted_alpha = alpha;
        break;
      }
      if (finite && alpha <= options_.min_step_size) {
        // The merit is flat to rounding along the step: take it.
        accepted_alpha = alpha;
        break;
      }
      if (alpha <= options_.min_step_size) break;
      double interpolated = -1.0;
      if (finite && directional_derivative < 0.0) {
        interpolated =
            previous_alpha < 0.0
                ? QuadraticInterpolationMinimizer(merit0,
                                                  directional_derivative,
                                                  alpha, phi)
                : CubicInterpolationMinimizer(merit0, directional_derivative,
                                              previous_alpha, previous_phi,
                                              alpha, phi);
        previous_alpha = alpha;
        previous_phi = phi;
      } else {
        // A failed or non-finite trial carries no model information.
        previous_alpha = -1.0;
      }
      alpha = SafeguardedStep(interpolated, alpha,
                              options_.line_search_min_contraction,
                              options_.line_search_max_contraction);
    }
    summary_->num_line_search_evaluations += evaluations;
    last_line_search_evaluations = evaluations;
    if (accepted_alpha == 0.0) {
      Terminate(TerminationType::FAILURE,
                "Line search failed: every trial point down to step " +
                    std::to_string(options_.min_step_size) +
                    " failed to evaluate or was not finite.");
      break;
    }
    last_step_size = accepted_alpha;
    last_step_norm = accepted_alpha * InfNorm(dx);

    Vector gradient_old;
    Eigen::SparseMatrix<double> jacobian_old;
    if (quasi_newton) {
      gradient_old = evaluator_->gradient();
      jacobian_old = evaluator_->jacobian();
    }
    const Vector x_old = x_;
    x_ = x_trial;
    lambda_ = lambda_trial;
    if (!Evaluate(&error)) {
      Terminate(TerminationType::FAILURE,
                "Derivative evaluation failed at an accepted point: " + error);
      x_ = x_old;
      break;
    }
    if (quasi_newton) {
      Vector s(n_);
      evaluator_->Minus(x_.data(), x_old.data(), s.data());
      Vector y = evaluator_->gradient() - gradient_old;
      if (m_ > 0) {
        y.noalias() += (evaluator_->jacobian() - jacobian_old).transpose() *
                       lambda_;
      }
      UpdateQuasiNewton(s, y);
      WriteQuasiNewtonHessian();
    }
  }
  summary_->num_outer_iterations = outer_iterations;
  summary_->linear_solver_time_in_seconds = linear_solver_time;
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
