// Tests of Solver::Options::IsValid.

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "proxnlp/solver.h"

namespace proxnlp {
namespace {

using ::testing::HasSubstr;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

class NoOpCallback : public IterationCallback {
 public:
  CallbackReturnType operator()(const IterationSummary&) override {
    return ceres::SOLVER_CONTINUE;
  }
};

TEST(SolverOptions, DefaultsAreValid) {
  Solver::Options options;
  std::string error = "untouched";
  EXPECT_TRUE(options.IsValid(&error));
  EXPECT_EQ(error, "untouched");
  EXPECT_TRUE(options.IsValid(nullptr));
}

TEST(SolverOptions, BoundaryValuesThatAreAllowed) {
  NoOpCallback callback;
  Solver::Options options;
  options.max_num_iterations = 0;
  options.max_solver_time_in_seconds = 0.0;
  options.expert.max_dense_kkt_size = 0;
  options.expert.max_num_refinement_steps = 0;
  options.rho = 0.0;
  options.mu_init = options.expert.mu_min;
  options.expert.max_regularization = options.expert.min_regularization;
  options.max_line_search_step_contraction = 0.3;
  options.min_line_search_step_contraction = 0.3;
  options.max_solver_time_in_seconds = kInf;
  options.callbacks = {&callback, &callback};
  options.hessian_approximation = HessianApproximation::BFGS;
  options.linear_solver_type = LinearSolverType::DENSE_LDLT;
  std::string error;
  EXPECT_TRUE(options.IsValid(&error)) << error;
  options.linear_solver_type = LinearSolverType::AUTO;
  EXPECT_TRUE(options.IsValid(&error)) << error;
  options.hessian_approximation = HessianApproximation::GAUSS_NEWTON;
  options.linear_solver_type = LinearSolverType::SPARSE_LDLT;
  EXPECT_TRUE(options.IsValid(&error)) << error;
}

struct BrokenRule {
  std::string description;
  std::function<void(Solver::Options*)> breaks;
  // The whole message expected.
  std::string message;
};

std::vector<BrokenRule> BrokenRules() {
  using O = Solver::Options;
  const std::string p = "Solver::Options::";
  return {
      {"max_num_iterations", [](O* o) { o->max_num_iterations = -1; },
       p + "max_num_iterations = -1 must be non-negative."},
      {"max_solver_time", [](O* o) { o->max_solver_time_in_seconds = -2.5; },
       p + "max_solver_time_in_seconds = -2.5 must be non-negative."},
      {"primal_tolerance zero", [](O* o) { o->primal_tolerance = 0.0; },
       p + "primal_tolerance = 0 must be positive."},
      {"primal_tolerance NaN", [](O* o) { o->primal_tolerance = kNaN; },
       p + "primal_tolerance = nan must be positive."},
      {"dual_tolerance", [](O* o) { o->dual_tolerance = -1e-6; },
       p + "dual_tolerance = -1e-06 must be positive."},
      {"hessian enum",
       [](O* o) {
         o->hessian_approximation = static_cast<HessianApproximation>(7);
       },
       p + "hessian_approximation = 7 is not a HessianApproximation."},
      {"linear solver enum",
       [](O* o) { o->linear_solver_type = static_cast<LinearSolverType>(9); },
       p + "linear_solver_type = 9 is not a LinearSolverType."},
      {"BFGS with sparse",
       [](O* o) {
         o->hessian_approximation = HessianApproximation::BFGS;
         o->linear_solver_type = LinearSolverType::SPARSE_LDLT;
       },
       p + "linear_solver_type = SPARSE_LDLT cannot be used with "
           "hessian_approximation = BFGS; use AUTO or DENSE_LDLT."},
      {"max_dense_kkt_size", [](O* o) { o->expert.max_dense_kkt_size = -3; },
       p + "expert.max_dense_kkt_size = -3 must be non-negative."},
      {"num_threads", [](O* o) { o->num_threads = 0; },
       p + "num_threads = 0 must be at least 1."},
      {"min_regularization", [](O* o) { o->expert.min_regularization = 0.0; },
       p + "expert.min_regularization = 0 must be positive."},
      {"max_regularization", [](O* o) { o->expert.max_regularization = 1e-9; },
       p + "expert.max_regularization = 1e-09 must be at least "
           "Solver::Options::expert.min_regularization = 1e-08."},
      {"regularization_increase_factor",
       [](O* o) { o->expert.regularization_increase_factor = 1.0; },
       p + "expert.regularization_increase_factor = 1 must be greater than 1."},
      {"max_num_refinement_steps",
       [](O* o) { o->expert.max_num_refinement_steps = -1; },
       p + "expert.max_num_refinement_steps = -1 must be non-negative."},
      {"mu_min", [](O* o) { o->expert.mu_min = -1.0; },
       p + "expert.mu_min = -1 must be positive."},
      {"mu_init below mu_min", [](O* o) { o->mu_init = 1e-10; },
       p + "mu_init = 1e-10 must be at least Solver::Options::expert.mu_min = "
           "1e-09."},
      {"warm_start_mu_init below mu_min",
       [](O* o) { o->warm_start_mu_init = 1e-10; },
       p + "warm_start_mu_init = 1e-10 must be at least "
           "Solver::Options::expert.mu_min = 1e-09."},
      {"mu_init infinite", [](O* o) { o->mu_init = kInf; },
       p + "mu_init = inf must be finite."},
      {"mu_update_factor one", [](O* o) { o->expert.mu_update_factor = 1.0; },
       p + "expert.mu_update_factor = 1 must be in the open interval (0, 1)."},
      {"mu_update_factor zero", [](O* o) { o->expert.mu_update_factor = 0.0; },
       p + "expert.mu_update_factor = 0 must be in the open interval (0, 1)."},
      {"parameter_tolerance negative",
       [](O* o) { o->parameter_tolerance = -1e-8; },
       p + "parameter_tolerance = -1e-08 must be non-negative."},
      {"gradient_tolerance negative",
       [](O* o) { o->gradient_tolerance = -1e-10; },
       p + "gradient_tolerance = -1e-10 must be non-negative."},
      {"function_tolerance negative",
       [](O* o) { o->function_tolerance = -1.0; },
       p + "function_tolerance = -1 must be non-negative."},
      {"objective_scaling_max_gradient negative",
       [](O* o) { o->expert.objective_scaling_max_gradient = -1.0; },
       p + "expert.objective_scaling_max_gradient = -1 must be non-negative."},
      {"constraint_scaling_max_gradient negative",
       [](O* o) { o->expert.constraint_scaling_max_gradient = -1.0; },
       p + "expert.constraint_scaling_max_gradient = -1 must be non-negative."},
      {"mu_success_factor zero",
       [](O* o) { o->expert.mu_success_factor = 0.0; },
       p + "expert.mu_success_factor = 0 must be positive."},
      {"mu_success_factor above one",
       [](O* o) { o->expert.mu_success_factor = 1.5; },
       p + "expert.mu_success_factor = 1.500000 must be at most 1."},
      {"line_search_nonmonotone_memory negative",
       [](O* o) { o->expert.line_search_nonmonotone_memory = -1; },
       p + "expert.line_search_nonmonotone_memory = -1 must be non-negative."},
      {"max_num_second_order_corrections negative",
       [](O* o) { o->expert.max_num_second_order_corrections = -1; },
       p + "expert.max_num_second_order_corrections = -1 must be "
           "non-negative."},
      {"max_step_to_iterate_ratio zero",
       [](O* o) { o->expert.max_step_to_iterate_ratio = 0.0; },
       p + "expert.max_step_to_iterate_ratio = 0 must be positive."},
      {"min_step_regularization infinite",
       [](O* o) { o->expert.min_step_regularization = kInf; },
       p + "expert.min_step_regularization = inf must be finite."},
      {"regularization_floor_drop_ratio zero",
       [](O* o) { o->expert.regularization_floor_drop_ratio = 0.0; },
       p + "expert.regularization_floor_drop_ratio = 0 must be positive."},
      {"max_num_active_set_changes negative",
       [](O* o) { o->expert.max_num_active_set_changes = -1; },
       p + "expert.max_num_active_set_changes = -1 must be non-negative."},
      {"max_num_binding_set_resolves negative",
       [](O* o) { o->expert.max_num_binding_set_resolves = -2; },
       p + "expert.max_num_binding_set_resolves = -2 must be non-negative."},
      {"max_num_stalled_inner_iterations negative",
       [](O* o) { o->expert.max_num_stalled_inner_iterations = -1; },
       p + "expert.max_num_stalled_inner_iterations = -1 must be "
           "non-negative."},
      {"mu_keep_progress_ratio negative",
       [](O* o) { o->expert.mu_keep_progress_ratio = -0.5; },
       p + "expert.mu_keep_progress_ratio = -0.5 must be non-negative."},
      {"mu_keep_progress_ratio one",
       [](O* o) { o->expert.mu_keep_progress_ratio = 1.0; },
       p + "expert.mu_keep_progress_ratio = 1.000000 must be less than 1."},
      {"rho negative", [](O* o) { o->rho = -0.5; },
       p + "rho = -0.5 must be non-negative."},
      {"rho infinite", [](O* o) { o->rho = kInf; },
       p + "rho = inf must be finite."},
      {"eta_init", [](O* o) { o->expert.eta_init = 0.0; },
       p + "expert.eta_init = 0 must be positive."},
      {"omega_init", [](O* o) { o->expert.omega_init = -1.0; },
       p + "expert.omega_init = -1 must be positive."},
      {"eta_exponent", [](O* o) { o->expert.eta_exponent = 0.0; },
       p + "expert.eta_exponent = 0 must be positive."},
      {"omega_exponent", [](O* o) { o->expert.omega_exponent = -1.0; },
       p + "expert.omega_exponent = -1 must be positive."},
      {"line_search_sufficient_function_decrease half",
       [](O* o) { o->line_search_sufficient_function_decrease = 0.5; },
       p + "line_search_sufficient_function_decrease = 0.5 must be in the open "
           "interval (0, 0.5)."},
      {"line_search_sufficient_function_decrease zero",
       [](O* o) { o->line_search_sufficient_function_decrease = 0.0; },
       p + "line_search_sufficient_function_decrease = 0 must be in the open "
           "interval (0, 0.5)."},
      {"min_contraction zero",
       [](O* o) { o->max_line_search_step_contraction = 0.0; },
       p + "max_line_search_step_contraction = 0 must be in the open interval "
           "(0, 1)."},
      {"max_contraction one",
       [](O* o) { o->min_line_search_step_contraction = 1.0; },
       p + "min_line_search_step_contraction = 1 must be in the open interval "
           "(0, 1)."},
      {"contraction order",
       [](O* o) {
         o->max_line_search_step_contraction = 0.6;
         o->min_line_search_step_contraction = 0.4;
       },
       p + "min_line_search_step_contraction = 0.4 must be at least "
           "Solver::Options::max_line_search_step_contraction = 0.6."},
      {"min_line_search_step_size zero",
       [](O* o) { o->min_line_search_step_size = 0.0; },
       p + "min_line_search_step_size = 0 must be in the open interval (0, "
           "1)."},
      {"min_line_search_step_size one",
       [](O* o) { o->min_line_search_step_size = 1.0; },
       p + "min_line_search_step_size = 1 must be in the open interval (0, "
           "1)."},
      {"null callback",
       [](O* o) {
         static NoOpCallback callback;
         o->callbacks = {&callback, nullptr};
       },
       p + "callbacks[1] is null."},
  };
}

TEST(SolverOptions, EachBrokenRuleIsNamed) {
  for (const BrokenRule& rule : BrokenRules()) {
    SCOPED_TRACE(rule.description);
    Solver::Options options;
    rule.breaks(&options);
    std::string error;
    EXPECT_FALSE(options.IsValid(&error));
    EXPECT_EQ(error, rule.message);
    EXPECT_FALSE(options.IsValid(nullptr));
  }
}

TEST(SolverOptions, ReportsTheFirstBrokenRule) {
  Solver::Options options;
  options.num_threads = 0;
  options.expert.mu_min = -1.0;
  std::string error;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("num_threads"));
  EXPECT_THAT(error, ::testing::Not(HasSubstr("mu_min")));
}

}  // namespace
}  // namespace proxnlp
