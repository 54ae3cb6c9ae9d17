// Tests of the preprocessor: AUTO resolved by size, the starting point moved
// into the bounds and the starting multipliers (bound rows 0, scaled with
// the constraints), every Solver::Options field translated to its place in
// MinimizerOptions, and invalid input reported as Solve reports it.

#include "preprocessor.h"

#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "minimizer_test_utils.h"
#include "proxnlp/solver.h"

namespace proxnlp::internal::test {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

class NoOpCallback : public IterationCallback {
 public:
  CallbackReturnType operator()(const IterationSummary&) override {
    return ceres::SOLVER_CONTINUE;
  }
};

// min ½‖x − (2, −1)‖² s.t. a(x₀ + x₁ − 1) = 0, with x₀ ≤ 1 and x₁ ≥ 0:
// n = 2, m = 3 (the equality, then the two bound rows).
class PreprocessorTest : public ::testing::Test {
 protected:
  void Build(double a = 1.0) {
    test_.ceres_problem().AddResidualBlock(OffsetResidual<2>({2.0, -1.0}),
                                           nullptr, x_);
    line_ = test_.problem().AddEqualityConstraintBlock(
        AffineFunction<1, 2>({a, a}, {a}), x_);
    test_.ceres_problem().SetParameterUpperBound(x_, 0, 1.0);
    test_.ceres_problem().SetParameterLowerBound(x_, 1, 0.0);
  }
  bool Preprocess(const Solver::Options& options) {
    summary_ = Solver::Summary();
    error_.clear();
    preprocessed_ = std::make_unique<PreprocessedProblem>();
    return internal::Preprocess(options, &test_.problem(), preprocessed_.get(),
                                &summary_, &error_);
  }

  double x_[2] = {5.0, -5.0};
  TestProblem test_;
  ConstraintBlockId line_ = nullptr;
  std::unique_ptr<PreprocessedProblem> preprocessed_;
  Solver::Summary summary_;
  std::string error_;
};

TEST_F(PreprocessorTest, ResolvesAutoBySize) {
  Build();
  Solver::Options options;
  options.expert.max_dense_kkt_size = 5;  // n + m
  ASSERT_TRUE(Preprocess(options)) << error_;
  EXPECT_EQ(preprocessed_->linear_solver_type, LinearSolverType::DENSE_LDLT);
  EXPECT_EQ(summary_.linear_solver_type_used, LinearSolverType::DENSE_LDLT);
  options.expert.max_dense_kkt_size = 4;
  ASSERT_TRUE(Preprocess(options)) << error_;
  EXPECT_EQ(preprocessed_->linear_solver_type,
            LinearSolverType::SPARSE_CHOLESKY);
  EXPECT_EQ(summary_.linear_solver_type_used,
            LinearSolverType::SPARSE_CHOLESKY);
  // The BFGS model is dense whatever the size; a choice is kept.
  options.hessian_approximation = HessianApproximation::BFGS;
  ASSERT_TRUE(Preprocess(options)) << error_;
  EXPECT_EQ(preprocessed_->linear_solver_type, LinearSolverType::DENSE_LDLT);
  options.hessian_approximation = HessianApproximation::EXACT;
  options.linear_solver_type = LinearSolverType::SPARSE_LDLT;
  ASSERT_TRUE(Preprocess(options)) << error_;
  EXPECT_EQ(preprocessed_->linear_solver_type, LinearSolverType::SPARSE_LDLT);
}

// A warm start (multipliers given) starts μ at ‖c(x0)‖∞ / ‖λ0‖∞, clamped to
// [warm_start_mu_init, mu_init]; a cold one at mu_init.
TEST_F(PreprocessorTest, WarmStartsStartTheMuTheStartsFeasibilityAllows) {
  Build();
  Solver::Options options;
  ASSERT_TRUE(Preprocess(options)) << error_;
  EXPECT_FALSE(summary_.warm_start);
  EXPECT_EQ(preprocessed_->options.outer_loop.mu_init, options.mu_init);

  test_.problem().SetMultipliers(line_, {2.0});
  // x0 = (1, 0) after the bounds: c(x0) = 0, the floor.
  ASSERT_TRUE(Preprocess(options)) << error_;
  EXPECT_TRUE(summary_.warm_start);
  EXPECT_EQ(preprocessed_->options.outer_loop.mu_init,
            options.warm_start_mu_init);
  // c(x0) = 1e-3 at (1, 0.001): μ0 = 1e-3 / 2.
  x_[0] = 1.0;
  x_[1] = 1e-3;
  ASSERT_TRUE(Preprocess(options)) << error_;
  EXPECT_NEAR(preprocessed_->options.outer_loop.mu_init, 5e-4, 1e-15);
  // c(x0) = −0.5 at (0.5, 0): μ0 = 0.25, clamped to mu_init.
  x_[0] = 0.5;
  x_[1] = 0.0;
  ASSERT_TRUE(Preprocess(options)) << error_;
  EXPECT_EQ(preprocessed_->options.outer_loop.mu_init, options.mu_init);
}

TEST_F(PreprocessorTest, StartsInsideTheBoundsWithTheUsersMultipliers) {
  Build();
  test_.problem().SetMultipliers(line_, {2.0});
  for (bool hard : {true, false}) {
    SCOPED_TRACE(hard ? "hard bounds" : "soft bounds");
    Solver::Options options;
    options.hard_parameter_bounds = hard;
    ASSERT_TRUE(Preprocess(options)) << error_;
    EXPECT_EQ(preprocessed_->x0, Eigen::Vector2d(1.0, 0.0));
    EXPECT_EQ(preprocessed_->user_state, Eigen::Vector2d(5.0, -5.0));
    EXPECT_EQ(x_[0], 5.0);
    EXPECT_EQ(x_[1], -5.0);
    // The bound rows start at 0; no row is steep enough to scale.
    EXPECT_EQ(preprocessed_->lambda0, Eigen::Vector3d(2.0, 0.0, 0.0));
    EXPECT_EQ(preprocessed_->options.hard_parameter_bounds, hard);
    EXPECT_EQ(summary_.num_constraints, 3);
    EXPECT_EQ(summary_.num_bound_constraints, 2);
  }
}

TEST_F(PreprocessorTest, ScalesTheStartingMultipliersWithTheConstraints) {
  // A row of gradient 1000: d = 100/1000, and the user's λ = 2 is the
  // scaled row's 20. With objective scaling s = max/‖∇F(x₀)‖∞ too,
  // λ0 = s λ / d.
  Build(/*a=*/1000.0);
  test_.problem().SetMultipliers(line_, {2.0});
  Solver::Options options;
  ASSERT_TRUE(Preprocess(options)) << error_;
  EXPECT_NEAR(preprocessed_->lambda0[0], 20.0, 1e-12);
  EXPECT_EQ(summary_.num_scaled_constraints, 1);
  EXPECT_DOUBLE_EQ(summary_.min_constraint_scale, 0.1);
  EXPECT_EQ(summary_.objective_scale, 1.0);
  // The evaluator works on the scaled row: 0.1 · 1000 (1 + 0 − 1) at x0 =
  // (1, 0) is 0, and at (2, 0) it is 100.
  const Eigen::Vector2d x(2.0, 0.0);
  double cost = 0.0;
  VectorXd c;
  ASSERT_TRUE(
      preprocessed_->structure->evaluator->EvaluateValues(x.data(), &cost, &c,
                                                          &error_));
  EXPECT_NEAR(c[0], 100.0, 1e-12);

  // ∇F(x0) = (1, 0) − (2, −1) = (−1, 1).
  options.expert.objective_scaling_max_gradient = 0.5;
  options.dual_tolerance = 1e-4;
  ASSERT_TRUE(Preprocess(options)) << error_;
  EXPECT_DOUBLE_EQ(summary_.objective_scale, 0.5);
  EXPECT_NEAR(preprocessed_->lambda0[0], 0.5 * 2.0 / 0.1, 1e-12);
  EXPECT_EQ(preprocessed_->lambda0.tail(2), Eigen::Vector2d(0.0, 0.0));
  // ω's floor is the dual tolerance on the scaled objective.
  EXPECT_DOUBLE_EQ(preprocessed_->options.outer_loop.scaled_dual_tolerance,
                   0.5e-4);
  EXPECT_EQ(preprocessed_->options.outer_loop.dual_tolerance, 1e-4);
}

TEST(TranslateMinimizerOptions, EveryFieldLandsInItsPlace) {
  NoOpCallback callback;
  Solver::Options o;
  o.max_num_iterations = 17;
  o.max_solver_time_in_seconds = 3.5;
  o.primal_tolerance = 1e-7;
  o.dual_tolerance = 2e-7;
  o.function_tolerance = 1e-9;
  o.gradient_tolerance = 1e-11;
  o.hessian_approximation = HessianApproximation::BFGS;
  o.hard_parameter_bounds = false;
  o.mu_init = 0.5;
  o.expert.mu_min = 1e-7;
  o.rho = 0.125;
  o.line_search_sufficient_function_decrease = 0.01;
  o.max_line_search_step_contraction = 0.05;
  o.min_line_search_step_contraction = 0.7;
  o.min_line_search_step_size = 1e-9;
  o.minimizer_progress_to_stdout = true;
  o.update_state_every_iteration = true;
  o.callbacks = {&callback};
  Solver::Options::Expert& e = o.expert;
  e.max_regularization = 1e9;
  e.max_step_to_iterate_ratio = 77.0;
  e.min_step_regularization = 3e-3;
  e.max_num_active_set_iterations = 9;
  e.max_num_active_set_changes = 31;
  e.max_num_binding_set_resolves = 13;
  e.mu_update_factor = 0.07;
  e.mu_success_factor = 0.2;
  e.mu_keep_progress_ratio = 0.6;
  e.eta_init = 0.9;
  e.omega_init = 4.0;
  e.eta_exponent = 0.8;
  e.omega_exponent = 1.2;
  e.line_search_nonmonotone_memory = 7;
  e.max_num_second_order_corrections = 3;
  const MinimizerOptions defaults;
  const MinimizerOptions out = TranslateMinimizerOptions(o, NlpScaling());

  const OuterLoopOptions& outer = out.outer_loop;
  EXPECT_EQ(outer.mu_init, 0.5);
  EXPECT_EQ(outer.mu_min, 1e-7);
  EXPECT_EQ(outer.mu_update_factor, 0.07);
  EXPECT_EQ(outer.mu_success_factor, 0.2);
  EXPECT_EQ(outer.mu_keep_progress_ratio, 0.6);
  EXPECT_EQ(outer.eta_init, 0.9);
  EXPECT_EQ(outer.omega_init, 4.0);
  EXPECT_EQ(outer.eta_exponent, 0.8);
  EXPECT_EQ(outer.omega_exponent, 1.2);
  EXPECT_EQ(outer.primal_tolerance, 1e-7);
  EXPECT_EQ(outer.scaled_dual_tolerance, 2e-7);
  EXPECT_EQ(outer.dual_tolerance, 2e-7);
  EXPECT_EQ(outer.rho, 0.125);

  const NewtonStepOptions& newton = out.newton_step;
  EXPECT_EQ(newton.rho, 0.125);
  EXPECT_EQ(newton.max_step_to_iterate_ratio, 77.0);
  EXPECT_EQ(newton.min_step_regularization, 3e-3);
  EXPECT_EQ(newton.max_regularization, 1e9);
  EXPECT_EQ(newton.max_num_active_set_iterations, 9);
  EXPECT_EQ(newton.max_num_active_set_changes, 31);
  EXPECT_EQ(newton.max_num_binding_set_resolves, 13);

  // Ceres's names: max_line_search_step_contraction is the smallest
  // fraction a backtracking step may keep, min_… the largest.
  const StepSearchOptions& search = out.step_search;
  EXPECT_EQ(search.line_search.armijo_c1, 0.01);
  EXPECT_EQ(search.line_search.min_contraction, 0.05);
  EXPECT_EQ(search.line_search.max_contraction, 0.7);
  EXPECT_EQ(search.line_search.min_step_size, 1e-9);
  EXPECT_EQ(search.line_search.max_bends, 3);
  EXPECT_EQ(search.nonmonotone_memory, 7);

  const TerminationOptions& termination = out.termination;
  EXPECT_EQ(termination.max_num_iterations, 17);
  EXPECT_EQ(termination.max_solver_time_in_seconds, 3.5);
  EXPECT_EQ(termination.primal_tolerance, 1e-7);
  EXPECT_EQ(termination.dual_tolerance, 2e-7);
  EXPECT_EQ(termination.function_tolerance, 1e-9);
  EXPECT_EQ(termination.gradient_tolerance, 1e-11);
  EXPECT_TRUE(termination.progress_to_stdout);
  EXPECT_EQ(termination.callbacks,
            std::vector<IterationCallback*>({&callback}));

  EXPECT_EQ(out.infeasibility.primal_tolerance, 1e-7);
  EXPECT_EQ(out.infeasibility.mu_min, 1e-7);
  // The detector's own constants have no Solver option.
  EXPECT_EQ(out.infeasibility.relative_stationarity_tolerance,
            defaults.infeasibility.relative_stationarity_tolerance);
  EXPECT_EQ(out.rho, 0.125);
  EXPECT_FALSE(out.hard_parameter_bounds);
  EXPECT_TRUE(out.quasi_newton);
  EXPECT_TRUE(out.update_state_every_iteration);
}

TEST_F(PreprocessorTest, InvalidInputIsReportedAsSolveReportsIt) {
  Build();
  Solver::Options options;
  options.mu_init = 1e-12;  // below mu_min
  EXPECT_FALSE(Preprocess(options));
  EXPECT_THAT(error_, StartsWith("Invalid options: "));
  EXPECT_THAT(error_, HasSubstr("mu_init"));
  Solver::Summary summary;
  Solve(options, &test_.problem(), &summary);
  EXPECT_EQ(summary.termination_type, TerminationType::FAILURE);
  EXPECT_EQ(summary.message, error_);
}

TEST(Preprocessor, InvalidProblemsAreReportedAsSolveReportsThem) {
  // A block given the wrong number of parameter blocks (Problem::IsValid),
  // and inconsistent bounds (found when the Program is built).
  double x[2] = {0.0, 0.0};
  double y[1] = {0.0};
  TestProblem wrong_blocks;
  wrong_blocks.ceres_problem().AddResidualBlock(OffsetResidual<2>({0.0, 0.0}),
                                                nullptr, x);
  wrong_blocks.problem().AddEqualityConstraintBlock(
      AffineFunction<1, 2>({1.0, 1.0}, {1.0}), x, y);
  double z[2] = {0.0, 0.0};
  TestProblem bad_bounds;
  bad_bounds.ceres_problem().AddResidualBlock(OffsetResidual<2>({0.0, 0.0}),
                                              nullptr, z);
  bad_bounds.ceres_problem().SetParameterLowerBound(z, 1, 3.0);
  bad_bounds.ceres_problem().SetParameterUpperBound(z, 1, 2.0);
  for (TestProblem* test : {&wrong_blocks, &bad_bounds}) {
    PreprocessedProblem preprocessed;
    Solver::Summary summary;
    std::string error;
    EXPECT_FALSE(Preprocess(Solver::Options(), &test->problem(), &preprocessed,
                            &summary, &error));
    EXPECT_THAT(error, StartsWith("Invalid problem: "));
    Solve(Solver::Options(), &test->problem(), &summary);
    EXPECT_EQ(summary.termination_type, TerminationType::FAILURE);
    EXPECT_EQ(summary.message, error);
  }
}

}  // namespace
}  // namespace proxnlp::internal::test
