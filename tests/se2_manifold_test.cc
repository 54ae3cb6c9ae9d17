// Tests particular to SE2Manifold: Plus returns the principal heading, so
// Ceres's manifold invariants hold at random headings in [−π, π], and Minus
// takes the principal relative heading near ±π. What it shares with the
// other Lie groups (Ceres's manifold invariants at chosen angles, the matrix
// exponential, the Jacobians, use in plain Ceres) is in
// lie_group_manifold_test.cc.

#include "proxnlp/se2_manifold.h"

#include <cmath>
#include <random>

#include "Eigen/Core"
#include "gtest/gtest.h"
#include "lie_group_test_utils.h"

namespace proxnlp {
namespace {

using ceres::Vector;
using testing::ExpectManifoldInvariants;
using Traits = testing::SE2Traits;
using testing::kPi;
using testing::RandomVector;

TEST(SE2Manifold, PlusWrapsTheHeadingIntoMinusPiPi) {
  std::mt19937 rng(5);
  const Eigen::Vector3d x(1.0, 2.0, 0.4);
  for (double turn : Traits::ExpStepAngles()) {
    Eigen::Vector3d delta = RandomVector(3, 1.0, &rng);
    delta[2] = turn;
    const double heading = Traits::Plus(x, delta)[2];
    EXPECT_LE(std::abs(heading), kPi);
    EXPECT_NEAR(std::remainder(heading - (x[2] + turn), 2.0 * kPi), 0.0, 1e-15);
  }
  // A principal heading is kept as it is, so Plus(x, 0) = x; one outside
  // [−π, π] is wrapped.
  EXPECT_EQ(Traits::Plus(x, Eigen::Vector3d::Zero()), x);
  const Eigen::Vector3d at_pi(0.0, 0.0, kPi);
  EXPECT_EQ(Traits::Plus(at_pi, Eigen::Vector3d::Zero()), at_pi);
  EXPECT_NEAR(
      Traits::Plus(Eigen::Vector3d(0.0, 0.0, 7.0), Eigen::Vector3d::Zero())[2],
      7.0 - 2.0 * kPi, 1e-15);
}

// Ceres's invariants, which Plus without the wrap broke whenever the
// relative heading of two principal headings exceeded π (Plus(x,
// Minus(y, x)) then returned y's heading ± 2π).
TEST(SE2Manifold, InvariantsHoldAtRandomPrincipalHeadings) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> heading(-kPi, kPi);
  const SE2Manifold manifold;
  for (int trial = 0; trial < 200; ++trial) {
    Vector x = RandomVector(3, 1.0, &rng);
    Vector y = RandomVector(3, 1.0, &rng);
    Vector delta = RandomVector(3, 1.0, &rng);
    x[2] = heading(rng);
    y[2] = heading(rng);
    delta[2] = 0.999 * heading(rng);
    ExpectManifoldInvariants(manifold, x, delta, y, 1e-9);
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
