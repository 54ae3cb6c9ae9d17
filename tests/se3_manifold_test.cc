// Tests particular to SE3Manifold: the coupling of translation and rotation
// that the product SO(3) × R³ lacks, and Log inverting Exp across the
// series switch and through rotation angle π. What it shares with the
// other Lie groups (Ceres's manifold invariants, the matrix exponential,
// the Jacobians, use in plain Ceres) is in lie_group_manifold_test.cc.

#include "proxnlp/se3_manifold.h"

#include <cmath>
#include <random>

#include "Eigen/Core"
#include "gtest/gtest.h"
#include "lie_group_test_utils.h"

namespace proxnlp {
namespace {

using Traits = testing::SE3Traits;
using testing::kPi;
using testing::QuaternionWithAngle;
using testing::RandomVector;
using Vector6 = Traits::Tangent;
using Vector7 = Traits::Point;

TEST(SE3Manifold, TranslationIsCoupledToRotationUnlikeTheProduct) {
  // From the identity, a pure-translation tangent ρ with a quarter turn about
  // z moves along an arc: V(ω)ρ, not ρ as SO(3) × R³ would.
  Vector6 delta;
  delta << 1.0, 0.0, 0.0, 0.0, 0.0, kPi / 2.0;
  const Vector7 moved = Traits::Plus(Traits::Identity(), delta);
  // V ρ = (sin φ/φ, (1 − cos φ)/φ, 0) for φ = π/2.
  EXPECT_NEAR(moved[0], 2.0 / kPi, 1e-15);
  EXPECT_NEAR(moved[1], 2.0 / kPi, 1e-15);
  EXPECT_NEAR(moved[2], 0.0, 1e-15);
  // And the translation step is taken in the body frame.
  const Vector7 turned =
      Traits::Pose(Eigen::Vector3d(1.0, 2.0, 3.0),
                   Eigen::Vector4d(0.0, 0.0, std::sqrt(0.5), std::sqrt(0.5)));
  Vector6 forward;
  forward << 1.0, 0.0, 0.0, 0.0, 0.0, 0.0;
  const Vector7 stepped = Traits::Plus(turned, forward);
  EXPECT_NEAR(stepped[0], 1.0, 1e-15);
  EXPECT_NEAR(stepped[1], 3.0, 1e-15);
}

TEST(SE3Manifold, LogInvertsExpAcrossTheSeriesSwitchAndThroughPi) {
  std::mt19937 rng(37);
  const Vector7 x =
      Traits::Pose(RandomVector(3, 1.0, &rng), QuaternionWithAngle(0.8, &rng));
  for (double step_angle :
       {1e-300, 1e-12, 0.0099999, 0.0100001, kPi - 1e-9, kPi + 1e-9, 6.0}) {
    const Vector6 delta = Traits::StepWithAngle(step_angle, &rng);
    EXPECT_LT((Traits::Minus(Traits::Plus(x, delta), x) - delta).norm(),
              1e-13 * (1.0 + delta.norm()))
        << "step angle " << step_angle;
  }
}

}  // namespace
}  // namespace proxnlp
