// Tests of the gradient-based NLP scaling: the objective scale s =
// max/‖∇F‖∞ and the row scales d_i = max/‖∇c_i‖∞ (only rows of scalable
// sets, only above the threshold), when neither applies, and the
// conversions between the user's and the scaled problem's quantities.

#include "nlp_scaling.h"

#include <limits>

#include "Eigen/SparseCore"
#include "gtest/gtest.h"
#include "minimizer_test_utils.h"
#include "proxnlp/constraint_set.h"

namespace proxnlp::internal::test {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Rows: an equality block (0, 1), an inequality (2), a BoxSet block (3, not
// invariant under row scaling) and the parameter bound x₀ ≤ 5 (4). The
// functions are never evaluated: Compute reads ∇F and J as given.
class NlpScalingTest : public ::testing::Test {
 protected:
  void SetUp() override {
    test_.ceres_problem().AddResidualBlock(OffsetResidual<2>({0.0, 0.0}),
                                           nullptr, x_);
    Problem& problem = test_.problem();
    problem.AddEqualityConstraintBlock(
        AffineFunction<2, 2>({1.0, 0.0, 0.0, 1.0}, {0.0, 0.0}), x_);
    problem.AddInequalityConstraintBlock(
        AffineFunction<1, 2>({1.0, 0.0}, {0.0}), x_);
    problem.AddConstraintBlock(AffineFunction<1, 2>({1.0, 0.0}, {0.0}),
                               new BoxSet({0.0}, {1.0}), x_);
    test_.ceres_problem().SetParameterUpperBound(x_, 0, 5.0);
    test_.Build();
    ASSERT_EQ(test_.m(), 5);
    // Row maxima 500, 50, 1000, 1000, 1000.
    MatrixXd j(5, 2);
    j << 500, -20, 50, 10, -1000, 0, 1000, 0, 1000, 0;
    jacobian_ = j.sparseView();
  }
  NlpScaling Compute(const NlpScalingOptions& options,
                     bool has_penalties = false) const {
    return NlpScaling::Compute(options, test_.program(), has_penalties,
                               gradient_, jacobian_);
  }

  double x_[2] = {0.0, 0.0};
  TestProblem test_;
  VectorXd gradient_ = Eigen::Vector2d(-400.0, 30.0);
  Eigen::SparseMatrix<double> jacobian_;
};

TEST_F(NlpScalingTest, ScalesTheObjectiveAndTheSteepScalableRows) {
  NlpScalingOptions options;
  options.objective_max_gradient = 100.0;
  options.constraint_max_gradient = 100.0;
  const NlpScaling scaling = Compute(options);
  EXPECT_DOUBLE_EQ(scaling.objective_scale(), 0.25);
  // The equality's first row and the inequality; not the BoxSet's row, the
  // bound's, or the row under the threshold.
  const VectorXd expected = (VectorXd(5) << 0.2, 1.0, 0.1, 1.0, 1.0).finished();
  ASSERT_EQ(scaling.constraint_scales().size(), 5);
  EXPECT_TRUE(Near(scaling.constraint_scales(), expected, 1e-16));
  EXPECT_EQ(scaling.num_scaled_constraints(), 2);
  EXPECT_DOUBLE_EQ(scaling.min_constraint_scale(), 0.1);
}

TEST_F(NlpScalingTest, WhatDisablesEach) {
  NlpScalingOptions options;
  options.objective_max_gradient = 100.0;
  options.constraint_max_gradient = 0.0;
  NlpScaling scaling = Compute(options);
  EXPECT_DOUBLE_EQ(scaling.objective_scale(), 0.25);
  EXPECT_EQ(scaling.constraint_scales().size(), 0);
  EXPECT_EQ(scaling.num_scaled_constraints(), 0);
  EXPECT_EQ(scaling.min_constraint_scale(), 1.0);
  // Not with penalties; not when ‖∇F‖∞ is under the threshold.
  EXPECT_EQ(Compute(options, /*has_penalties=*/true).objective_scale(), 1.0);
  options.objective_max_gradient = 400.0;
  EXPECT_EQ(Compute(options).objective_scale(), 1.0);
  // Thresholds above every row, and a non-finite row gradient.
  options.constraint_max_gradient = 1000.0;
  EXPECT_EQ(Compute(options).constraint_scales().size(), 0);
  jacobian_.coeffRef(2, 0) = kInfinity;
  options.constraint_max_gradient = 600.0;
  EXPECT_EQ(Compute(options).constraint_scales().size(), 0);

  EXPECT_TRUE(NlpScaling::MayApply(NlpScalingOptions(), test_.program()));
  options.objective_max_gradient = 0.0;
  options.constraint_max_gradient = 0.0;
  EXPECT_FALSE(NlpScaling::MayApply(options, test_.program()));
}

TEST(NlpScaling, NothingWithoutConstraintRows) {
  double x[2] = {0.0, 0.0};
  TestProblem test;
  test.ceres_problem().AddResidualBlock(OffsetResidual<2>({0.0, 0.0}), nullptr,
                                        x);
  test.Build();
  NlpScalingOptions options;
  options.objective_max_gradient = 1.0;
  EXPECT_FALSE(NlpScaling::MayApply(options, test.program()));
  const NlpScaling scaling = NlpScaling::Compute(
      options, test.program(), false, Eigen::Vector2d(1e3, 0.0),
      Eigen::SparseMatrix<double>(0, 2));
  EXPECT_EQ(scaling.objective_scale(), 1.0);
  EXPECT_EQ(scaling.constraint_scales().size(), 0);
}

TEST_F(NlpScalingTest, ConversionsBetweenUnits) {
  NlpScalingOptions options;
  options.objective_max_gradient = 100.0;
  const NlpScaling scaling = Compute(options);
  const VectorXd d = (VectorXd(5) << 0.2, 1.0, 0.1, 1.0, 1.0).finished();
  const VectorXd lambda =
      (VectorXd(5) << 1.0, -2.0, 3.0, 0.5, -0.25).finished();
  // s λ / d and back.
  const VectorXd scaled = scaling.ToScaledMultipliers(lambda);
  EXPECT_TRUE(Near(scaled, 0.25 * lambda.cwiseQuotient(d), 1e-15));
  EXPECT_TRUE(Near(scaling.ToUserMultipliers(scaled), lambda, 1e-15));
  EXPECT_TRUE(
      Near(scaling.ToScaledMultipliers(scaling.ToUserMultipliers(lambda)),
           lambda, 1e-15));
  // Scaled rows d c back to c; s F back to F; a dual tolerance to s times.
  EXPECT_TRUE(
      Near(scaling.ToUserConstraints(d.cwiseProduct(lambda)), lambda, 1e-15));
  EXPECT_DOUBLE_EQ(scaling.ToUserObjective(0.25 * 8.0), 8.0);
  EXPECT_DOUBLE_EQ(scaling.ToScaledDual(1e-6), 0.25e-6);
  // Without scaling every conversion is the identity.
  const NlpScaling none;
  EXPECT_EQ(none.ToScaledMultipliers(lambda), lambda);
  EXPECT_EQ(none.ToUserMultipliers(lambda), lambda);
  EXPECT_EQ(none.ToUserConstraints(lambda), lambda);
}

}  // namespace
}  // namespace proxnlp::internal::test
