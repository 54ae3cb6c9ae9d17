// proxnlp: range checks of Solver::Options.

#include <cmath>
#include <cstdio>
#include <string>

#include "proxnlp/solver.h"
#include "proxnlp/types.h"

namespace proxnlp {
namespace {

// Collects the first broken rule. Every check is written so that a NaN fails
// it (comparisons with NaN are false), hence the `!(value > bound)` forms.
class OptionChecker {
 public:
  explicit OptionChecker(std::string* error) : error_(error) {}

  bool ok() const { return ok_; }

  void Positive(const char* name, double value) {
    if (!(value > 0.0)) Fail(name, Num(value), "must be positive");
  }
  void Positive(const char* name, int value) {
    if (!(value > 0)) Fail(name, std::to_string(value), "must be positive");
  }
  void NonNegative(const char* name, double value) {
    if (!(value >= 0.0)) Fail(name, Num(value), "must be non-negative");
  }
  void NonNegative(const char* name, int value) {
    if (!(value >= 0)) {
      Fail(name, std::to_string(value), "must be non-negative");
    }
  }
  void AtLeast(const char* name, int value, int bound) {
    if (!(value >= bound)) {
      Fail(name, std::to_string(value),
           "must be at least " + std::to_string(bound));
    }
  }
  void Finite(const char* name, double value) {
    if (!std::isfinite(value)) Fail(name, Num(value), "must be finite");
  }
  // lower < value < upper.
  void InOpenInterval(const char* name, double value, double lower,
                      double upper) {
    if (!(value > lower && value < upper)) {
      Fail(name, Num(value),
           "must be in the open interval (" + Num(lower) + ", " + Num(upper) +
               ")");
    }
  }
  void GreaterThan(const char* name, double value, double bound) {
    if (!(value > bound)) {
      Fail(name, Num(value), "must be greater than " + Num(bound));
    }
  }
  // value >= other, where `other` is another field.
  void AtLeastField(const char* name, double value, const char* other_name,
                    double other) {
    if (!(value >= other)) {
      Fail(name, Num(value),
           std::string("must be at least Solver::Options::") + other_name +
               " = " + Num(other));
    }
  }
  // Any other rule; `message` is the whole sentence after the prefix.
  void Require(bool condition, const std::string& message) {
    if (!condition && ok_) {
      ok_ = false;
      if (error_ != nullptr) *error_ = "Solver::Options::" + message;
    }
  }

 private:
  static std::string Num(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%g", value);
    return buffer;
  }

  // Only the first failure is reported: later rules often follow from it.
  void Fail(const char* name, const std::string& value,
            const std::string& rule) {
    Require(false, std::string(name) + " = " + value + " " + rule + ".");
  }

  std::string* error_;
  bool ok_ = true;
};

bool IsKnown(HessianApproximation type) {
  return type == HessianApproximation::GAUSS_NEWTON ||
         type == HessianApproximation::EXACT ||
         type == HessianApproximation::BFGS;
}

bool IsKnown(LinearSolverType type) {
  return type == LinearSolverType::AUTO ||
         type == LinearSolverType::DENSE_LDLT ||
         type == LinearSolverType::SPARSE_LDLT ||
         type == LinearSolverType::SPARSE_CHOLESKY ||
         type == LinearSolverType::SPARSE_SCHUR;
}

}  // namespace

bool Solver::Options::IsValid(std::string* error) const {
  OptionChecker check(error);

  // Termination. A zero iteration or time budget is allowed: it evaluates
  // the starting point only.
  check.NonNegative("max_num_iterations", max_num_iterations);
  check.NonNegative("max_solver_time_in_seconds", max_solver_time_in_seconds);
  check.Positive("primal_tolerance", primal_tolerance);
  check.Positive("dual_tolerance", dual_tolerance);
  check.NonNegative("function_tolerance", function_tolerance);
  check.Finite("function_tolerance", function_tolerance);
  check.NonNegative("parameter_tolerance", parameter_tolerance);
  check.Finite("parameter_tolerance", parameter_tolerance);
  check.NonNegative("gradient_tolerance", gradient_tolerance);
  check.Finite("gradient_tolerance", gradient_tolerance);

  // Newton step.
  check.Require(IsKnown(hessian_approximation),
                "hessian_approximation = " +
                    std::to_string(static_cast<int>(hessian_approximation)) +
                    " is not a HessianApproximation.");
  check.Require(IsKnown(linear_solver_type),
                "linear_solver_type = " +
                    std::to_string(static_cast<int>(linear_solver_type)) +
                    " is not a LinearSolverType.");
  // The BFGS model is a dense n×n matrix; a sparse factorisation of it would
  // only add cost.
  check.Require(hessian_approximation != HessianApproximation::BFGS ||
                    linear_solver_type == LinearSolverType::AUTO ||
                    linear_solver_type == LinearSolverType::DENSE_LDLT,
                std::string("linear_solver_type = ") +
                    ToString(linear_solver_type) +
                    " cannot be used with hessian_approximation = BFGS; use "
                    "AUTO or DENSE_LDLT.");
  check.AtLeast("num_threads", num_threads, 1);

  // Augmented Lagrangian.
  check.Finite("mu_init", mu_init);
  check.Positive("expert.mu_min", expert.mu_min);
  check.AtLeastField("mu_init", mu_init, "expert.mu_min", expert.mu_min);
  check.Finite("warm_start_mu_init", warm_start_mu_init);
  check.AtLeastField("warm_start_mu_init", warm_start_mu_init, "expert.mu_min",
                     expert.mu_min);
  check.NonNegative("rho", rho);
  check.Finite("rho", rho);

  // Line search. c1 < 1/2 so that a full Newton step is accepted near a
  // solution, where the merit is close to quadratic.
  check.InOpenInterval("line_search_sufficient_function_decrease",
                       line_search_sufficient_function_decrease, 0.0, 0.5);
  check.InOpenInterval("max_line_search_step_contraction",
                       max_line_search_step_contraction, 0.0, 1.0);
  check.InOpenInterval("min_line_search_step_contraction",
                       min_line_search_step_contraction, 0.0, 1.0);
  check.AtLeastField(
      "min_line_search_step_contraction", min_line_search_step_contraction,
      "max_line_search_step_contraction", max_line_search_step_contraction);
  // A step is at most 1, so a minimum of 1 or more would never backtrack.
  check.InOpenInterval("min_line_search_step_size", min_line_search_step_size,
                       0.0, 1.0);

  // Output.
  for (size_t i = 0; i < callbacks.size(); ++i) {
    check.Require(callbacks[i] != nullptr,
                  "callbacks[" + std::to_string(i) + "] is null.");
  }

  // Expert options, named with their "expert." prefix.
  const Expert& e = expert;
  check.NonNegative("expert.objective_scaling_max_gradient",
                    e.objective_scaling_max_gradient);
  check.Finite("expert.objective_scaling_max_gradient",
               e.objective_scaling_max_gradient);
  check.NonNegative("expert.constraint_scaling_max_gradient",
                    e.constraint_scaling_max_gradient);
  check.Finite("expert.constraint_scaling_max_gradient",
               e.constraint_scaling_max_gradient);
  check.NonNegative("expert.max_dense_kkt_size", e.max_dense_kkt_size);
  check.Positive("expert.min_regularization", e.min_regularization);
  check.AtLeastField("expert.max_regularization", e.max_regularization,
                     "expert.min_regularization", e.min_regularization);
  check.GreaterThan("expert.regularization_increase_factor",
                    e.regularization_increase_factor, 1.0);
  check.NonNegative("expert.max_num_refinement_steps",
                    e.max_num_refinement_steps);
  check.Positive("expert.max_step_to_iterate_ratio",
                 e.max_step_to_iterate_ratio);
  check.Positive("expert.min_step_regularization", e.min_step_regularization);
  check.Finite("expert.min_step_regularization", e.min_step_regularization);
  check.Positive("expert.regularization_floor_drop_ratio",
                 e.regularization_floor_drop_ratio);
  check.NonNegative("expert.max_num_active_set_iterations",
                    e.max_num_active_set_iterations);
  check.NonNegative("expert.max_num_active_set_changes",
                    e.max_num_active_set_changes);
  check.NonNegative("expert.max_num_binding_set_resolves",
                    e.max_num_binding_set_resolves);
  check.InOpenInterval("expert.mu_update_factor", e.mu_update_factor, 0.0, 1.0);
  check.Positive("expert.mu_success_factor", e.mu_success_factor);
  check.Require(
      e.mu_success_factor <= 1.0,
      "expert.mu_success_factor = " + std::to_string(e.mu_success_factor) +
          " must be at most 1.");
  check.NonNegative("expert.mu_keep_progress_ratio", e.mu_keep_progress_ratio);
  check.Require(e.mu_keep_progress_ratio < 1.0,
                "expert.mu_keep_progress_ratio = " +
                    std::to_string(e.mu_keep_progress_ratio) +
                    " must be less than 1.");
  check.Positive("expert.eta_init", e.eta_init);
  check.Finite("expert.eta_init", e.eta_init);
  check.Positive("expert.omega_init", e.omega_init);
  check.Finite("expert.omega_init", e.omega_init);
  // With μ < 1 a positive exponent makes the tolerances shrink on success.
  check.Positive("expert.eta_exponent", e.eta_exponent);
  check.Positive("expert.omega_exponent", e.omega_exponent);
  check.NonNegative("expert.line_search_nonmonotone_memory",
                    e.line_search_nonmonotone_memory);
  check.NonNegative("expert.max_num_stalled_inner_iterations",
                    e.max_num_stalled_inner_iterations);
  check.NonNegative("expert.max_num_second_order_corrections",
                    e.max_num_second_order_corrections);
  return check.ok();
}

}  // namespace proxnlp
