// Tests of HardBounds: what the hard-bound rows of c, Π_N and λ become, the
// bound multipliers read off the Lagrangian gradient, the box tests on
// directions, the binding set and its corrections from the step (release,
// fix, no cycling, fixed variables), and the projection.

#include "hard_bounds.h"

#include <algorithm>
#include <limits>
#include <vector>

#include "Eigen/SparseCore"
#include "gtest/gtest.h"
#include "minimizer_test_utils.h"

namespace proxnlp::internal::test {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// x ∈ R³ with an equality (row 0) and the bounds x₀ ∈ [0, 1] (row 1),
// x₁ ≥ −1 (row 2) and x₂ = 0.5 through equal bounds (row 3).
class HardBoundsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    test_.ceres_problem().AddResidualBlock(OffsetResidual<3>({0.0, 0.0, 0.0}),
                                           nullptr, x_);
    test_.problem().AddEqualityConstraintBlock(
        AffineFunction<1, 3>({1.0, 1.0, 1.0}, {1.0}), x_);
    ceres::Problem& ceres_problem = test_.ceres_problem();
    ceres_problem.SetParameterLowerBound(x_, 0, 0.0);
    ceres_problem.SetParameterUpperBound(x_, 0, 1.0);
    ceres_problem.SetParameterLowerBound(x_, 1, -1.0);
    ceres_problem.SetParameterLowerBound(x_, 2, 0.5);
    ceres_problem.SetParameterUpperBound(x_, 2, 0.5);
    test_.Build(/*hard_bounds=*/true);
    const auto& coordinates = test_.bounds().box().coordinates();
    ASSERT_EQ(coordinates.size(), 3u);
    for (int k = 0; k < 3; ++k) {
      ASSERT_EQ(coordinates[k].tangent, k);
      ASSERT_EQ(coordinates[k].row, k + 1);
    }
    ASSERT_EQ(coordinates[1].upper, kInfinity);
  }

  static VectorXd V(double a, double b, double c) {
    return (VectorXd(3) << a, b, c).finished();
  }
  static VectorXd V(double a, double b, double c, double d) {
    return (VectorXd(4) << a, b, c, d).finished();
  }
  // The Jacobian of (x₀ + x₁ + x₂ − 1, x₀, x₁, x₂).
  static Eigen::SparseMatrix<double> Jacobian() {
    MatrixXd dense(4, 3);
    dense << 1, 1, 1, 1, 0, 0, 0, 1, 0, 0, 0, 1;
    return dense.sparseView();
  }
  HardBounds& bounds() { return test_.bounds(); }

  double x_[3] = {0.5, 0.0, 0.5};
  TestProblem test_;
};

TEST_F(HardBoundsTest, ClearRowsAndZeroRowsTouchOnlyTheBoundRows) {
  EXPECT_TRUE(bounds().enabled());
  EXPECT_FALSE(bounds().only_bound_rows());
  std::vector<bool> active(4, true);
  VectorXd normal = V(1, 2, 3, 4);
  bounds().ClearRows(&active, &normal);
  EXPECT_EQ(active, std::vector<bool>({true, false, false, false}));
  EXPECT_EQ(normal, V(1, 0, 0, 0));
  VectorXd lambda = V(5, 6, 7, 8);
  bounds().ZeroRows(&lambda);
  EXPECT_EQ(lambda, V(5, 0, 0, 0));

  // Soft bounds are augmented-Lagrangian rows like the others.
  const HardBounds soft(test_.program(), /*enabled=*/false);
  EXPECT_FALSE(soft.enabled());
  active.assign(4, true);
  normal = V(1, 2, 3, 4);
  lambda = V(5, 6, 7, 8);
  soft.ClearRows(&active, &normal);
  soft.ZeroRows(&lambda);
  EXPECT_EQ(active, std::vector<bool>(4, true));
  EXPECT_EQ(normal, V(1, 2, 3, 4));
  EXPECT_EQ(lambda, V(5, 6, 7, 8));
}

TEST_F(HardBoundsTest, FillMultipliersCancelsTheGradientInTheNormalCone) {
  // x₀ at its lower bound, x₁ inside, x₂ at its (equal) bounds. With the
  // equality's λ = 0.5, ∇F + Jᵀλ = (2.5, 1.5, −2.5): x₀ and x₂ are pushed
  // out of the box, x₁ is free.
  const VectorXd x = V(0.0, 0.3, 0.5);
  const VectorXd gradient = V(2.0, 1.0, -3.0);
  VectorXd lambda = V(0.5, 9.0, 9.0, 9.0);
  bounds().FillMultipliers(x, gradient, Jacobian(), &lambda);
  EXPECT_EQ(lambda, V(0.5, -2.5, 0.0, 2.5));
  // They cancel the gradient on the coordinates at a bound ...
  const VectorXd lagrangian = gradient + Jacobian().transpose() * lambda;
  EXPECT_EQ(lagrangian, V(0.0, 1.5, 0.0));
  // ... and lie in the normal cone of the box: Π_box(x + λ) = x.
  for (const auto& k : bounds().box().coordinates()) {
    EXPECT_EQ(std::clamp(x[k.ambient] + lambda[k.row], k.lower, k.upper),
              x[k.ambient])
        << "row " << k.row;
  }

  // A gradient pushing x₀ inwards, and x₁ at its lower bound pushed out.
  lambda = V(0.5, 9.0, 9.0, 9.0);
  bounds().FillMultipliers(V(0.0, -1.0, 0.5), V(-3.0, 1.0, -3.0), Jacobian(),
                           &lambda);
  EXPECT_EQ(lambda, V(0.5, 0.0, -1.5, 2.5));
}

TEST_F(HardBoundsTest, DirectionsAtTheBounds) {
  const auto& k = bounds().box().coordinates();
  const VectorXd x = V(0.0, 0.3, 0.5);
  // At the lower bound only a decrease leaves; inside nothing does; at
  // equal bounds both directions do.
  EXPECT_TRUE(HardBounds::PointsOut(k[0], x, -1.0));
  EXPECT_FALSE(HardBounds::PointsOut(k[0], x, 1.0));
  EXPECT_FALSE(HardBounds::PointsOut(k[1], x, -1.0));
  EXPECT_TRUE(HardBounds::PointsOut(k[2], x, -1.0));
  EXPECT_TRUE(HardBounds::PointsOut(k[2], x, 1.0));
  EXPECT_FALSE(HardBounds::PointsOut(k[0], x, 0.0));
  // At the upper bound only an increase leaves.
  EXPECT_TRUE(HardBounds::PointsOut(k[0], V(1.0, 0.3, 0.5), 1.0));
  EXPECT_FALSE(HardBounds::PointsOut(k[0], V(1.0, 0.3, 0.5), -1.0));

  VectorXd direction = V(-1.0, -2.0, 3.0);
  bounds().HoldAtBounds(x, &direction);
  EXPECT_EQ(direction, V(0.0, -2.0, 0.0));
  direction = V(1.0, -2.0, 0.0);
  bounds().HoldAtBounds(x, &direction);
  EXPECT_EQ(direction, V(1.0, -2.0, 0.0));

  // A gradient g is blocked where −g leaves.
  VectorXd gradient = V(1.0, 2.0, -3.0);
  bounds().BlockGradient(x, &gradient);
  EXPECT_EQ(gradient, V(0.0, 2.0, 0.0));

  EXPECT_TRUE(bounds().PushesOutOfBox(x, V(-0.1, 0.0, 0.0)));
  EXPECT_FALSE(bounds().PushesOutOfBox(x, V(0.1, -5.0, 0.0)));
  const HardBounds soft(test_.program(), /*enabled=*/false);
  EXPECT_FALSE(soft.PushesOutOfBox(x, V(-0.1, 0.0, 0.0)));
}

TEST_F(HardBoundsTest, BindingSetFromTheMeritGradient) {
  // x₀ at its lower bound pushed out (−g₀ < 0), x₁ at its lower bound
  // pushed inwards, x₂ fixed.
  const VectorXd x = V(0.0, -1.0, 0.5);
  bounds().ComputeBindingSet(x, V(1.0, -1.0, 2.0));
  EXPECT_EQ(bounds().binding(), std::vector<int>({0, 2}));
  std::vector<bool> fixed;
  bounds().FixedTangents(3, &fixed);
  EXPECT_EQ(fixed, std::vector<bool>({true, false, true}));
  VectorXd v = V(4.0, 5.0, 6.0);
  bounds().ZeroBindingCoordinates(&v);
  EXPECT_EQ(v, V(0.0, 5.0, 0.0));
  // Inside the box nothing binds, whatever the gradient.
  bounds().ComputeBindingSet(V(0.5, 0.0, 0.5), V(1.0, 1.0, 0.0));
  EXPECT_TRUE(bounds().binding().empty());
}

TEST_F(HardBoundsTest, ReleasedThenFixedAtMostOnce) {
  const VectorXd x = V(0.0, -1.0, 0.5);
  bounds().ComputeBindingSet(x, V(1.0, -1.0, 2.0));
  ASSERT_EQ(bounds().binding(), std::vector<int>({0, 2}));
  // The predicted gradient points into the box at x₀ (and x₂, which is
  // fixed for good): x₀ is released.
  const VectorXd inwards = V(-1.0, 0.0, -5.0);
  const VectorXd stays = V(0.0, 0.5, 0.0);
  EXPECT_TRUE(bounds().UpdateBindingSetFromStep(x, stays, &inwards));
  EXPECT_EQ(bounds().binding(), std::vector<int>({2}));
  // The step then carries x₀ out of the box: fixed again.
  const VectorXd out = V(-0.2, 0.5, 0.0);
  EXPECT_TRUE(bounds().UpdateBindingSetFromStep(x, out, &inwards));
  EXPECT_EQ(bounds().binding(), std::vector<int>({0, 2}));
  // Not released a second time: the re-solves cannot cycle.
  EXPECT_FALSE(bounds().UpdateBindingSetFromStep(x, stays, &inwards));
  EXPECT_EQ(bounds().binding(), std::vector<int>({0, 2}));
  EXPECT_FALSE(bounds().UpdateBindingSetFromStep(x, out, &inwards));
  EXPECT_EQ(bounds().binding(), std::vector<int>({0, 2}));
}

TEST_F(HardBoundsTest, FixedByTheStepAndNotReleased) {
  const VectorXd x = V(0.0, -1.0, 0.5);
  bounds().ComputeBindingSet(x, V(1.0, -1.0, 2.0));
  // Without a prediction nothing is released; x₁, free at its bound, is
  // fixed when the step carries it below −1.
  const VectorXd down = V(0.3, -0.5, 0.0);
  EXPECT_TRUE(bounds().UpdateBindingSetFromStep(x, down, nullptr));
  EXPECT_EQ(bounds().binding(), std::vector<int>({0, 1, 2}));
  // Once fixed by the step it stays, even with a prediction pointing in
  // (x₀'s still points out).
  const VectorXd inwards = V(1.0, -1.0, -1.0);
  EXPECT_FALSE(bounds().UpdateBindingSetFromStep(x, down, &inwards));
  EXPECT_EQ(bounds().binding(), std::vector<int>({0, 1, 2}));
}

TEST_F(HardBoundsTest, AFixedVariableIsNeverReleased) {
  const VectorXd x = V(0.5, 0.0, 0.5);
  for (double direction : {-1.0, 1.0}) {
    bounds().ComputeBindingSet(x, V(0.0, 0.0, direction));
    ASSERT_EQ(bounds().binding(), std::vector<int>({2}));
    for (double prediction : {-1.0, 1.0}) {
      const VectorXd predicted = V(0.0, 0.0, prediction);
      EXPECT_FALSE(
          bounds().UpdateBindingSetFromStep(x, V(0.0, 0.0, 0.0), &predicted));
      EXPECT_EQ(bounds().binding(), std::vector<int>({2}));
    }
  }
}

TEST_F(HardBoundsTest, ProjectClampsOnlyWhenEnabled) {
  VectorXd x = V(-0.5, -3.0, 0.7);
  EXPECT_TRUE(bounds().Project(&x));
  EXPECT_EQ(x, V(0.0, -1.0, 0.5));
  EXPECT_FALSE(bounds().Project(&x));
  x = V(-0.5, -3.0, 0.7);
  const HardBounds soft(test_.program(), /*enabled=*/false);
  EXPECT_FALSE(soft.Project(&x));
  EXPECT_EQ(x, V(-0.5, -3.0, 0.7));
}

TEST(HardBounds, OnlyBoundRowsAndNoBounds) {
  double x[2] = {0.0, 0.0};
  TestProblem bounded;
  bounded.ceres_problem().AddResidualBlock(OffsetResidual<2>({1.0, 1.0}),
                                           nullptr, x);
  bounded.ceres_problem().SetParameterUpperBound(x, 0, 0.5);
  bounded.Build(/*hard_bounds=*/true);
  EXPECT_TRUE(bounded.bounds().enabled());
  EXPECT_TRUE(bounded.bounds().only_bound_rows());

  // Nothing to hold: the option alone does not make bounds hard.
  double y[2] = {0.0, 0.0};
  TestProblem free;
  free.ceres_problem().AddResidualBlock(OffsetResidual<2>({1.0, 1.0}), nullptr,
                                        y);
  free.Build(/*hard_bounds=*/true);
  EXPECT_FALSE(free.bounds().enabled());
  EXPECT_FALSE(free.bounds().only_bound_rows());
}

}  // namespace
}  // namespace proxnlp::internal::test
