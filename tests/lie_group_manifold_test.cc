// What SE2Manifold, SE3Manifold and SO3Manifold share, one typed test per
// property over the three groups (their traits in lie_group_test_utils.h):
// Ceres's manifold invariants, Plus as right multiplication by the matrix
// exponential of the Lie algebra, Taylor checks of both Jacobians, and use
// in plain Ceres. What is particular to one group is in its own
// *_manifold_test.cc.

#include <algorithm>
#include <array>
#include <random>
#include <string>

#include "Eigen/Core"
#include "ceres/autodiff_cost_function.h"
#include "ceres/problem.h"
#include "ceres/solver.h"
#include "gtest/gtest.h"
#include "lie_group_test_utils.h"
#include "unsupported/Eigen/MatrixFunctions"

namespace proxnlp {
namespace {

using ceres::Vector;
using testing::ExpectFirstOrderTaylor;
using testing::ExpectManifoldInvariants;
using testing::RandomVector;

template <class Traits>
class LieGroupManifold : public ::testing::Test {};

struct GroupName {
  template <class Traits>
  static std::string GetName(int) {
    return Traits::kName;
  }
};

using Groups = ::testing::Types<testing::SE2Traits, testing::SE3Traits,
                                testing::SO3Traits>;
TYPED_TEST_SUITE(LieGroupManifold, Groups, GroupName);

TYPED_TEST(LieGroupManifold, InvariantsHoldAtPointsFromIdentityToBeyondPi) {
  using Traits = TypeParam;
  std::mt19937 rng(7);
  const typename Traits::Manifold manifold;
  for (double angle : Traits::PointAngles()) {
    for (double step_angle : Traits::StepAngles()) {
      SCOPED_TRACE("angle " + std::to_string(angle) + ", step angle " +
                   std::to_string(step_angle));
      const Vector x = Traits::PointWithAngle(angle, &rng);
      const Vector delta = Traits::StepWithAngle(step_angle, &rng);
      const Vector y = Traits::OtherPoint(angle, step_angle, &rng);
      ExpectManifoldInvariants(manifold, x, delta, y, 1e-9);
    }
  }
}

TYPED_TEST(LieGroupManifold, PlusIsRightMultiplicationByTheMatrixExponential) {
  using Traits = TypeParam;
  std::mt19937 rng(29);
  for (double step_angle : Traits::ExpStepAngles()) {
    const typename Traits::Point x =
        Traits::PointWithAngle(Traits::kExpPointAngle, &rng);
    const typename Traits::Tangent delta =
        Traits::StepWithAngle(step_angle, &rng);
    const Eigen::MatrixXd expected =
        Traits::ToMatrix(x) * Traits::Hat(delta).exp();
    EXPECT_LT((Traits::ToMatrix(Traits::Plus(x, delta)) - expected).norm(),
              1e-13)
        << "step angle " << step_angle;
  }
}

TYPED_TEST(LieGroupManifold, JacobiansPassFirstOrderTaylorChecks) {
  using Traits = TypeParam;
  constexpr int kAmbient = Traits::kAmbientSize;
  constexpr int kTangent = Traits::kTangentSize;
  std::mt19937 rng(31);
  const typename Traits::Manifold manifold;
  for (double angle : Traits::PointAngles()) {
    SCOPED_TRACE("angle " + std::to_string(angle));
    const typename Traits::Point x = Traits::PointWithAngle(angle, &rng);
    Eigen::Matrix<double, kAmbient, kTangent, Eigen::RowMajor> plus_jacobian;
    Eigen::Matrix<double, kTangent, kAmbient, Eigen::RowMajor> minus_jacobian;
    ASSERT_TRUE(manifold.PlusJacobian(x.data(), plus_jacobian.data()));
    ASSERT_TRUE(manifold.MinusJacobian(x.data(), minus_jacobian.data()));
    for (int trial = 0; trial < 3; ++trial) {
      ExpectFirstOrderTaylor(
          [&](const Eigen::VectorXd& delta) {
            return Eigen::VectorXd(Traits::Plus(x, delta));
          },
          Eigen::VectorXd::Zero(kTangent), plus_jacobian,
          RandomVector(kTangent, 1.0, &rng));
      // Ambient directions, off the manifold too.
      ExpectFirstOrderTaylor(
          [&](const Eigen::VectorXd& y) {
            return Eigen::VectorXd(Traits::Minus(y, x));
          },
          x, minus_jacobian, RandomVector(kAmbient, 1.0, &rng));
    }
  }
}

// The group element applied to a point `body`, minus its image `world`.
template <class Traits>
struct ActionError {
  template <typename T>
  bool operator()(const T* pose, T* residual) const {
    T body_t[Traits::kPointSize];
    for (int i = 0; i < Traits::kPointSize; ++i) body_t[i] = T(body[i]);
    Traits::Act(pose, body_t, residual);
    for (int i = 0; i < Traits::kPointSize; ++i) residual[i] -= T(world[i]);
    return true;
  }
  std::array<double, Traits::kPointSize> body;
  std::array<double, Traits::kPointSize> world;
};

TYPED_TEST(LieGroupManifold, PlainCeresRecoversAnElementFromPointPairs) {
  using Traits = TypeParam;
  constexpr int kPointSize = Traits::kPointSize;
  std::mt19937 rng(41);
  const typename Traits::Point truth = Traits::Truth(&rng);
  typename Traits::Point pose = Traits::Identity();
  ceres::Problem problem;
  for (int i = 0; i < 5; ++i) {
    auto* error = new ActionError<Traits>;
    const Eigen::VectorXd body = RandomVector(kPointSize, 1.0, &rng);
    std::copy(body.data(), body.data() + kPointSize, error->body.begin());
    Traits::Act(truth.data(), error->body.data(), error->world.data());
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<ActionError<Traits>, kPointSize,
                                        Traits::kAmbientSize>(error),
        nullptr, pose.data());
  }
  problem.SetManifold(pose.data(), new typename Traits::Manifold);
  ceres::Solver::Options options;
  options.function_tolerance = 1e-16;
  options.gradient_tolerance = 1e-16;
  options.parameter_tolerance = 1e-16;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  ASSERT_TRUE(summary.IsSolutionUsable()) << summary.BriefReport();
  // The same element (for SO(3) and SE(3), q or −q alike) ...
  const Eigen::MatrixXd solution = Traits::ToMatrix(pose);
  EXPECT_LT((solution - Traits::ToMatrix(truth)).norm(), 1e-10)
      << pose.transpose();
  // ... and still on the group: the rotation block is orthogonal (for a
  // quaternion, of unit norm).
  const Eigen::MatrixXd rotation =
      solution.topLeftCorner(kPointSize, kPointSize);
  EXPECT_LT((rotation.transpose() * rotation -
             Eigen::MatrixXd::Identity(kPointSize, kPointSize))
                .norm(),
            1e-12);
}

}  // namespace
}  // namespace proxnlp
