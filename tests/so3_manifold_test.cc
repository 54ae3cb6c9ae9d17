// Tests particular to SO3Manifold: Plus as the quaternion product with the
// rotation vector's quaternion (its sign included, which the rotation
// matrix does not show), accuracy near the identity, continuity through
// rotation angle π and the antipodal quaternion. What it shares with the
// other Lie groups (Ceres's manifold invariants, the matrix exponential,
// the Jacobians, use in plain Ceres) is in lie_group_manifold_test.cc.

#include "proxnlp/so3_manifold.h"

#include <random>

#include "Eigen/Core"
#include "Eigen/Geometry"
#include "gtest/gtest.h"
#include "lie_group_test_utils.h"

namespace proxnlp {
namespace {

using Traits = testing::SO3Traits;
using testing::kPi;
using testing::RandomVector;

Eigen::Vector4d Plus(const Eigen::Vector4d& q, const Eigen::Vector3d& delta) {
  return Traits::Plus(q, delta);
}

Eigen::Vector3d Minus(const Eigen::Vector4d& p, const Eigen::Vector4d& q) {
  return Traits::Minus(p, q);
}

TEST(SO3Manifold, ExpIsTheRotationVectorAndPerturbsOnTheRight) {
  // As quaternions, not only as rotations: the sign of Plus's result is
  // that of q ⊗ q(δ), for angles of δ beyond π too.
  std::mt19937 rng(11);
  for (double angle : {1e-12, 1e-5, 0.4, 3.0, kPi, 5.0}) {
    const Eigen::Vector3d axis = RandomVector(3, 1.0, &rng).normalized();
    const Eigen::Vector3d delta = angle * axis;
    const Eigen::Quaterniond q(
        Eigen::AngleAxisd(1.1, RandomVector(3, 1.0, &rng).normalized()));
    const Eigen::Quaterniond expected =
        q * Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis));
    const Eigen::Vector4d actual = Plus(q.coeffs(), delta);
    EXPECT_LT((actual - expected.coeffs()).norm(), 1e-15 * 8)
        << "angle " << angle;
  }
}

TEST(SO3Manifold, TinyStepsKeepFullRelativeAccuracy) {
  const Eigen::Vector4d identity(0.0, 0.0, 0.0, 1.0);
  for (double size : {1e-300, 1e-150, 1e-20, 1e-9, 1e-5}) {
    const Eigen::Vector3d delta = size * Eigen::Vector3d(0.3, -0.5, 0.8);
    const Eigen::Vector4d q = Plus(identity, delta);
    EXPECT_NEAR(q[0] / delta[0], 0.5, 1e-15 + size * size);
    const Eigen::Vector3d back = Minus(q, identity);
    // Max norms: delta.norm() itself would underflow at 1e-300.
    EXPECT_LE((back - delta).lpNorm<Eigen::Infinity>(),
              1e-15 * delta.lpNorm<Eigen::Infinity>())
        << "size " << size;
  }
}

TEST(SO3Manifold, LogIsContinuousThroughAnglePiAndReachesBeyond) {
  // The rotation of angle π has w = 0; Log on unit quaternions does not wrap
  // there (it wraps only at 2π), so a path through π is recovered exactly.
  const Eigen::Vector4d identity(0.0, 0.0, 0.0, 1.0);
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, 2.0, -2.0) / 3.0;
  for (double angle : {kPi - 1e-6, kPi - 1e-12, kPi, kPi + 1e-12, kPi + 1e-6,
                       2.0 * kPi - 1e-3}) {
    const Eigen::Vector3d delta = angle * axis;
    EXPECT_LT((Minus(Plus(identity, delta), identity) - delta).norm(), 1e-14)
        << "angle " << angle;
  }
}

TEST(SO3Manifold, TheAntipodalQuaternionIsAtZeroDistance) {
  // −q is the same rotation as q and Log(−1) has no axis: documented as 0.
  const Eigen::Vector4d q = Eigen::Vector4d(0.1, 0.2, -0.3, 0.9).normalized();
  EXPECT_EQ(Minus(-q, q), Eigen::Vector3d::Zero());
}

}  // namespace
}  // namespace proxnlp
