// Tests particular to SE2Manifold: the turn is added as is, and Minus takes
// the principal relative heading near ±π. What it shares with the other
// Lie groups (Ceres's manifold invariants, the matrix exponential, the
// Jacobians, use in plain Ceres) is in lie_group_manifold_test.cc.

#include "proxnlp/se2_manifold.h"

#include <random>

#include "Eigen/Core"
#include "gtest/gtest.h"
#include "lie_group_test_utils.h"

namespace proxnlp {
namespace {

using Traits = testing::SE2Traits;
using testing::kPi;
using testing::RandomVector;

TEST(SE2Manifold, PlusAddsTheTurnAsIs) {
  std::mt19937 rng(5);
  const Eigen::Vector3d x(1.0, 2.0, 0.4);
  for (double turn : Traits::ExpStepAngles()) {
    Eigen::Vector3d delta = RandomVector(3, 1.0, &rng);
    delta[2] = turn;
    // No wrapping, so Plus(x, 0) = x.
    EXPECT_DOUBLE_EQ(Traits::Plus(x, delta)[2], x[2] + turn);
  }
}

TEST(SE2Manifold, MinusTakesThePrincipalRelativeHeading) {
  const Eigen::Vector3d x(0.0, 0.0, 3.0);
  // Headings 3 and −3 are 2π − 6 ≈ 0.283 apart the short way.
  const Eigen::Vector3d y(0.0, 0.0, -3.0);
  EXPECT_NEAR(Traits::Minus(y, x)[2], 2.0 * kPi - 6.0, 1e-15);
  // Relative turns just below π either way map back onto themselves.
  for (double turn : {kPi - 1e-9, -(kPi - 1e-9)}) {
    const Eigen::Vector3d delta(0.4, -0.3, turn);
    EXPECT_LT((Traits::Minus(Traits::Plus(x, delta), x) - delta).norm(), 1e-12);
  }
}

}  // namespace
}  // namespace proxnlp
