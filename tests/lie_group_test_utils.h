// Helpers shared by the Lie-group manifold tests: random points, a
// first-order Taylor check of a Jacobian that does not rely on numeric
// differentiation (the error of the linear model must shrink like ε²), and
// one traits class per group (SE2Traits, SE3Traits, SO3Traits) that tells
// the typed tests of lie_group_manifold_test.cc where to sample the group
// and how to write its points as matrices.

#ifndef PROXNLP_TESTS_LIE_GROUP_TEST_UTILS_H_
#define PROXNLP_TESTS_LIE_GROUP_TEST_UTILS_H_

#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "Eigen/Core"
#include "Eigen/Geometry"
#include "ceres/manifold_test_utils.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "proxnlp/se2_manifold.h"
#include "proxnlp/se3_manifold.h"
#include "proxnlp/so3_manifold.h"

namespace proxnlp::testing {

inline constexpr double kPi = 3.14159265358979323846;

// A unit quaternion of rotation angle `angle` about a random axis, as
// (x, y, z, w).
inline Eigen::Vector4d QuaternionWithAngle(double angle, std::mt19937* rng) {
  std::normal_distribution<double> normal;
  Eigen::Vector3d axis(normal(*rng), normal(*rng), normal(*rng));
  axis.normalize();
  const Eigen::Quaterniond q(Eigen::AngleAxisd(angle, axis));
  return q.coeffs();
}

// Ceres's manifold invariants at x, δ and y (the matchers of
// EXPECT_THAT_MANIFOLD_INVARIANTS_HOLD, which it names unqualified).
inline void ExpectManifoldInvariants(const ceres::Manifold& manifold,
                                     const ceres::Vector& x,
                                     const ceres::Vector& delta,
                                     const ceres::Vector& y, double tolerance) {
  using ceres::HasCorrectMinusJacobianAt;
  using ceres::HasCorrectPlusJacobianAt;
  using ceres::HasCorrectRightMultiplyByPlusJacobianAt;
  using ceres::MinusPlusIsIdentityAt;
  using ceres::MinusPlusJacobianIsIdentityAt;
  using ceres::PlusMinusIsIdentityAt;
  using ceres::Vector;
  using ceres::XMinusXIsZeroAt;
  using ceres::XPlusZeroIsXAt;
  EXPECT_THAT_MANIFOLD_INVARIANTS_HOLD(manifold, x, delta, y, tolerance);
}

inline Eigen::VectorXd RandomVector(int size, double scale, std::mt19937* rng) {
  std::normal_distribution<double> normal;
  Eigen::VectorXd v(size);
  for (int i = 0; i < size; ++i) v[i] = scale * normal(*rng);
  return v;
}

// For f: Rⁿ → Rᵐ with claimed Jacobian `jacobian` at `point` (m × n) and a
// direction `direction`, the remainder e(ε) = ‖f(point + ε d) − f(point) −
// ε J d‖ is O(ε²) if J is right and O(ε) otherwise. Checks that halving ε
// from 1e-3 divides e by more than 3 (4 for a generic direction, 8 where the
// second-order term vanishes; a wrong J gives 2), or that e is at rounding
// level.
inline void ExpectFirstOrderTaylor(
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f,
    const Eigen::VectorXd& point, const Eigen::MatrixXd& jacobian,
    const Eigen::VectorXd& direction) {
  const Eigen::VectorXd f0 = f(point);
  auto remainder = [&](double epsilon) {
    return (f(point + epsilon * direction) - f0 -
            epsilon * jacobian * direction)
        .norm();
  };
  const double scale = (jacobian * direction).norm() + 1.0;
  const double e1 = remainder(1e-3);
  const double e2 = remainder(5e-4);
  if (e1 < 1e-12 * scale) return;  // Linear along d: nothing to measure.
  EXPECT_GT(e1 / e2, 3.0) << "e(1e-3) = " << e1 << ", e(5e-4) = " << e2;
  // The ε² coefficient is moderate, so a wrong J (e ~ ε) fails here too.
  EXPECT_LT(e1, 1e-4 * scale);
}

// --- One traits class per group ----------------------------------------------
//
// Each holds: Manifold, Point and Tangent (fixed-size vectors), Plus and
// Minus on them; kName; PointAngles() and StepAngles(), the rotation angles
// (headings and turns for SE(2)) at which points and steps are sampled;
// PointWithAngle, StepWithAngle and OtherPoint (a second point y near
// enough to a point of angle `angle` that Plus(x, Minus(y, x)) = y);
// ExpStepAngles() and kExpPointAngle for the check against the matrix
// exponential; ToMatrix (the group element as a matrix) and Hat (the
// tangent vector as a matrix of the Lie algebra, Plus(x, δ) being
// ToMatrix(x) · exp(Hat(δ))); kPointSize and Act, the action on a point of
// Rⁿ; Identity() and Truth(), the start and answer of a small fit.

template <class ManifoldT, int kAmbient, int kTangent>
struct LieGroupTraits {
  using Manifold = ManifoldT;
  static constexpr int kAmbientSize = kAmbient;
  static constexpr int kTangentSize = kTangent;
  using Point = Eigen::Matrix<double, kAmbient, 1>;
  using Tangent = Eigen::Matrix<double, kTangent, 1>;

  static Point Plus(const Point& x, const Tangent& delta) {
    Point result;
    EXPECT_TRUE(Manifold().Plus(x.data(), delta.data(), result.data()));
    return result;
  }

  static Tangent Minus(const Point& y, const Point& x) {
    Tangent result;
    EXPECT_TRUE(Manifold().Minus(y.data(), x.data(), result.data()));
    return result;
  }
};

// SE(2): (x, y, θ), tangent (ρx, ρy, θ).
struct SE2Traits : LieGroupTraits<SE2Manifold, 3, 3> {
  static constexpr const char* kName = "SE2";
  static constexpr int kPointSize = 2;
  static constexpr double kExpPointAngle = 0.4;

  // Principal headings (the invariants hold for those), near ±π too, but
  // not within the 1e-4 of the Ridders differences of Ceres's Plus-Jacobian
  // check or the 1e-3 of the Taylor checks: Plus wraps the heading there.
  static std::vector<double> PointAngles() {
    return {0.0, 1e-9, 1.0, -2.0, 2.0, kPi - 0.01, -kPi + 0.01};
  }
  static std::vector<double> StepAngles() {
    return {0.0, 1e-9, 0.5, -(kPi - 1e-3)};
  }
  static std::vector<double> ExpStepAngles() {
    return {0.0, 1e-7, 0.8, -2.9, kPi - 1e-9};
  }

  static Point PointWithAngle(double heading, std::mt19937* rng) {
    Point x;
    x << RandomVector(2, 1.0, rng), heading;
    return x;
  }
  static Tangent StepWithAngle(double turn, std::mt19937* rng) {
    Tangent delta = RandomVector(3, 1.0, rng);
    delta[2] = turn;
    return delta;
  }
  // A principal heading, so that Plus∘Minus is exact.
  static Point OtherPoint(double heading, double turn, std::mt19937* rng) {
    return PointWithAngle(std::remainder(heading + 0.6 * turn + 0.3, 2 * kPi),
                          rng);
  }

  // The homogeneous 3×3 matrix of a pose.
  static Eigen::MatrixXd ToMatrix(const Point& pose) {
    Eigen::Matrix3d m;
    m << std::cos(pose[2]), -std::sin(pose[2]), pose[0],  //
        std::sin(pose[2]), std::cos(pose[2]), pose[1],    //
        0.0, 0.0, 1.0;
    return m;
  }
  static Eigen::MatrixXd Hat(const Tangent& delta) {
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    m(0, 1) = -delta[2];
    m(1, 0) = delta[2];
    m(0, 2) = delta[0];
    m(1, 2) = delta[1];
    return m;
  }

  template <typename T>
  static void Act(const T* pose, const T* point, T* moved) {
    using std::cos;
    using std::sin;
    const T c = cos(pose[2]);
    const T s = sin(pose[2]);
    moved[0] = pose[0] + c * point[0] - s * point[1];
    moved[1] = pose[1] + s * point[0] + c * point[1];
  }

  static Point Identity() { return Point::Zero(); }
  static Point Truth(std::mt19937*) { return Point(1.5, -0.5, 2.8); }
};

// SE(3): (t, q) with q = (x, y, z, w), tangent (ρ, ω).
struct SE3Traits : LieGroupTraits<SE3Manifold, 7, 6> {
  static constexpr const char* kName = "SE3";
  static constexpr int kPointSize = 3;
  static constexpr double kExpPointAngle = 2.0;

  static std::vector<double> PointAngles() {
    return {0.0, 1e-9, 0.005, 0.02, 1.3, kPi - 1e-7, kPi, 4.5};
  }
  static std::vector<double> StepAngles() {
    return {0.0, 1e-9, 0.007, 1.0, kPi - 1e-3};
  }
  // Both sides of the series switch at 0.01.
  static std::vector<double> ExpStepAngles() {
    return {0.0, 1e-8, 0.009, 0.011, 0.9, 3.0, kPi};
  }

  static Point Pose(const Eigen::Vector3d& t, const Eigen::Vector4d& q) {
    Point pose;
    pose << t, q;
    return pose;
  }
  static Point PointWithAngle(double angle, std::mt19937* rng) {
    return Pose(RandomVector(3, 2.0, rng), QuaternionWithAngle(angle, rng));
  }
  static Tangent StepWithAngle(double angle, std::mt19937* rng) {
    Tangent delta = RandomVector(6, 1.0, rng);
    delta.tail<3>() = angle * delta.tail<3>().normalized();
    return delta;
  }
  static Point OtherPoint(double angle, double, std::mt19937* rng) {
    return PointWithAngle(0.5 * angle + 0.1, rng);
  }

  static Eigen::MatrixXd ToMatrix(const Point& pose) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topLeftCorner<3, 3>() =
        Eigen::Quaterniond(Eigen::Vector4d(pose.tail<4>())).toRotationMatrix();
    m.topRightCorner<3, 1>() = pose.head<3>();
    return m;
  }
  // ξ^ = [[ω]×, ρ; 0, 0].
  static Eigen::MatrixXd Hat(const Tangent& delta) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    m(0, 1) = -delta[5];
    m(0, 2) = delta[4];
    m(1, 0) = delta[5];
    m(1, 2) = -delta[3];
    m(2, 0) = -delta[4];
    m(2, 1) = delta[3];
    m.topRightCorner<3, 1>() = delta.head<3>();
    return m;
  }

  template <typename T>
  static void Act(const T* pose, const T* point, T* moved) {
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> t(pose);
    const Eigen::Map<const Eigen::Quaternion<T>> q(pose + 3);
    Eigen::Map<Eigen::Matrix<T, 3, 1>> out(moved);
    out = q * Eigen::Map<const Eigen::Matrix<T, 3, 1>>(point) + t;
  }

  static Point Identity() {
    return Pose(Eigen::Vector3d::Zero(), Eigen::Vector4d(0.0, 0.0, 0.0, 1.0));
  }
  static Point Truth(std::mt19937* rng) {
    return Pose(Eigen::Vector3d(1.0, -2.0, 0.5), QuaternionWithAngle(2.9, rng));
  }
};

// SO(3): q = (x, y, z, w), tangent the rotation vector ω.
struct SO3Traits : LieGroupTraits<SO3Manifold, 4, 3> {
  static constexpr const char* kName = "SO3";
  static constexpr int kPointSize = 3;
  static constexpr double kExpPointAngle = 1.1;

  // The identity, tiny, generic, around π (where w changes sign) and above.
  static std::vector<double> PointAngles() {
    return {0.0, 1e-9, 0.7, 2.5, kPi - 1e-7, kPi, kPi + 1e-7, 4.0};
  }
  // Steps from small to just below π. (The invariants are relative: for a
  // step of size s they can hold only to ε/s, since Plus rounds to ε; the
  // series range is covered by so3_manifold_test's
  // TinyStepsKeepFullRelativeAccuracy, where no rounding of x intervenes.)
  static std::vector<double> StepAngles() { return {1e-5, 0.3, kPi - 1e-3}; }
  static std::vector<double> ExpStepAngles() {
    return {1e-12, 1e-5, 0.4, 3.0, kPi, 5.0};
  }

  static Point PointWithAngle(double angle, std::mt19937* rng) {
    return QuaternionWithAngle(angle, rng);
  }
  static Tangent StepWithAngle(double angle, std::mt19937* rng) {
    return angle * RandomVector(3, 1.0, rng).normalized();
  }
  static Point OtherPoint(double angle, double, std::mt19937* rng) {
    return QuaternionWithAngle(3.0 * angle / 4.0 + 0.2, rng);
  }

  static Eigen::MatrixXd ToMatrix(const Point& q) {
    return Eigen::Quaterniond(Eigen::Vector4d(q)).toRotationMatrix();
  }
  // [ω]×.
  static Eigen::MatrixXd Hat(const Tangent& omega) {
    Eigen::Matrix3d m;
    m << 0.0, -omega[2], omega[1],  //
        omega[2], 0.0, -omega[0],   //
        -omega[1], omega[0], 0.0;
    return m;
  }

  template <typename T>
  static void Act(const T* q, const T* point, T* moved) {
    Eigen::Map<Eigen::Matrix<T, 3, 1>> out(moved);
    out = Eigen::Map<const Eigen::Quaternion<T>>(q) *
          Eigen::Map<const Eigen::Matrix<T, 3, 1>>(point);
  }

  static Point Identity() { return Point(0.0, 0.0, 0.0, 1.0); }
  // A rotation of angle 3, close to π, from the identity start.
  static Point Truth(std::mt19937*) {
    return Eigen::Quaterniond(
               Eigen::AngleAxisd(3.0,
                                 Eigen::Vector3d(1.0, -1.0, 0.5).normalized()))
        .coeffs();
  }
};

}  // namespace proxnlp::testing

#endif  // PROXNLP_TESTS_LIE_GROUP_TEST_UTILS_H_
