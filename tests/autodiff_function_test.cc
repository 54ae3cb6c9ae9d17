// Tests of AutoDiffFunction and of its second-order scalar SecondOrderJet:
// first derivatives against ceres::AutoDiffCostFunction, Hessians against
// closed forms and against finite differences of the exact Jacobians, on
// functors written for Ceres (constants as T(1.0), comparisons with double,
// ceres/rotation.h, Eigen quaternion maps).

#include "proxnlp/autodiff_function.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "Eigen/Geometry"
#include "ceres/autodiff_cost_function.h"
#include "ceres/gradient_checker.h"
#include "ceres/manifold.h"
#include "ceres/numeric_diff_options.h"
#include "ceres/rotation.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "hessian_test_utils.h"
#include "math_functor.h"
#include "test_problems.h"

namespace proxnlp {
namespace {

using testing::Blocks;
using testing::ExactHessian;
using testing::ExpectHessianMatchesFiniteDifferences;
using testing::Math;
using testing::MathFunctor;
using testing::Pointers;
using testing::TotalSize;

// Values and the Jacobians of all blocks but `null_block` (-1: none) equal
// those of the ceres::AutoDiffCostFunction with the same functor, bit for bit.
void ExpectSameAsCeres(const ceres::CostFunction& ours,
                       const ceres::CostFunction& ceres_function,
                       const Blocks& blocks, int null_block = -1) {
  ASSERT_EQ(ours.num_residuals(), ceres_function.num_residuals());
  ASSERT_EQ(ours.parameter_block_sizes(),
            ceres_function.parameter_block_sizes());
  const int m = ours.num_residuals();
  const auto parameters = Pointers(blocks);

  std::vector<double> residuals(m, -1.0), expected_residuals(m, -2.0);
  ASSERT_TRUE(ours.Evaluate(parameters.data(), residuals.data(), nullptr));
  ASSERT_TRUE(ceres_function.Evaluate(parameters.data(),
                                      expected_residuals.data(), nullptr));
  EXPECT_EQ(residuals, expected_residuals);

  std::vector<std::vector<double>> jacobians, expected_jacobians;
  std::vector<double*> jacobian_pointers, expected_pointers;
  for (const auto& block : blocks) {
    jacobians.emplace_back(m * block.size(), -1.0);
    expected_jacobians.emplace_back(m * block.size(), -2.0);
  }
  for (size_t b = 0; b < blocks.size(); ++b) {
    const bool null = static_cast<int>(b) == null_block;
    jacobian_pointers.push_back(null ? nullptr : jacobians[b].data());
    expected_pointers.push_back(null ? nullptr : expected_jacobians[b].data());
  }
  ASSERT_TRUE(ours.Evaluate(parameters.data(), residuals.data(),
                            jacobian_pointers.data()));
  ASSERT_TRUE(ceres_function.Evaluate(
      parameters.data(), expected_residuals.data(), expected_pointers.data()));
  EXPECT_EQ(residuals, expected_residuals);
  for (size_t b = 0; b < blocks.size(); ++b) {
    if (static_cast<int>(b) == null_block) {
      // Not written.
      EXPECT_THAT(jacobians[b], ::testing::Each(-1.0));
    } else {
      EXPECT_EQ(jacobians[b], expected_jacobians[b]) << "block " << b;
    }
  }
}

// ---------------------------------------------------------------------------
// Functors.

// Two blocks of different sizes, three outputs coupling them nonlinearly.
struct TwoBlockFunctor {
  template <typename T>
  bool operator()(const T* x, const T* y, T* c) const {
    using std::atan2;
    using std::exp;
    using std::sin;
    using std::sqrt;
    c[0] = x[0] * y[1] + sin(x[1] * y[0]);
    c[1] = exp(x[0]) * y[2] / (T(1.0) + y[0] * y[0]);
    c[2] = sqrt(x[0] * x[0] + y[1] * y[1] + 1.0) * atan2(y[2], x[1]);
    return true;
  }
};

// c0 = x0 x1² + sin(x2), c1 = x0 x2: Hessians known in closed form.
struct PolynomialSineFunctor {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    using std::sin;
    c[0] = x[0] * x[1] * x[1] + sin(x[2]);
    c[1] = x[0] * x[2];
    return true;
  }
};

// The functor of Ceres's hello-world tutorial.
struct TutorialFunctor {
  template <typename T>
  bool operator()(const T* const x, T* residual) const {
    residual[0] = T(10.0) - x[0];
    return true;
  }
};

// Powell's function as one functor on four one-dimensional blocks, written
// with T(...) constants like Ceres's powell example.
struct PowellFunctor {
  template <typename T>
  bool operator()(const T* const x1, const T* const x2, const T* const x3,
                  const T* const x4, T* residual) const {
    residual[0] = x1[0] + T(10.0) * x2[0];
    residual[1] = T(std::sqrt(5.0)) * (x3[0] - x4[0]);
    residual[2] = (x2[0] - T(2.0) * x3[0]) * (x2[0] - T(2.0) * x3[0]);
    residual[3] = T(std::sqrt(10.0)) * (x1[0] - x4[0]) * (x1[0] - x4[0]);
    return true;
  }
};

// Branches on comparisons of T with double, on both sides.
struct BranchingFunctor {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    if (x[0] < 0.5) {
      c[0] = x[0] * x[0] * x[1];
    } else if (2.0 > x[0]) {
      c[0] = 3.0 * x[1] - x[0] * x[1] * x[1];
    } else {
      c[0] = T(0);
    }
    return true;
  }
};

// Rotates a point by a (not necessarily unit) quaternion, Ceres's order
// (w, x, y, z), and subtracts a target.
struct QuaternionRotationFunctor {
  template <typename T>
  bool operator()(const T* q, const T* p, T* c) const {
    T rotated[3];
    ceres::QuaternionRotatePoint(q, p, rotated);
    for (int i = 0; i < 3; ++i) c[i] = rotated[i] - T(target[i]);
    return true;
  }
  double target[3] = {0.3, -0.2, 0.5};
};

// Rotates a point by an angle-axis vector.
struct AngleAxisRotationFunctor {
  template <typename T>
  bool operator()(const T* angle_axis, const T* p, T* c) const {
    ceres::AngleAxisRotatePoint(angle_axis, p, c);
    return true;
  }
};

using testing::RelativePoseError;

RelativePoseError* NewRelativePoseError() {
  return new RelativePoseError(testing::ExampleRelativePoseError());
}

Blocks PoseGraphPoint() { return testing::ExamplePosePair(); }

// Eigen vector operations on T: norm, cross, dot, scalar–matrix products with
// doubles on either side.
struct EigenVectorFunctor {
  template <typename T>
  bool operator()(const T* a_ptr, const T* b_ptr, T* c) const {
    Eigen::Map<const Eigen::Matrix<T, 3, 1>> a(a_ptr);
    Eigen::Map<const Eigen::Matrix<T, 3, 1>> b(b_ptr);
    const Eigen::Matrix<T, 3, 1> cross = a.cross(b);
    c[0] = a.norm() * b.dot(a);
    const Eigen::Matrix<T, 3, 1> scaled = 2.0 * cross - b * 0.5;
    c[1] = scaled.squaredNorm() / b.normalized().dot(a);
    return true;
  }
};

// Eigen quaternion normalisation and rotation matrices of T.
struct RotationMatrixFunctor {
  template <typename T>
  bool operator()(const T* q_ptr, const T* p_ptr, T* c) const {
    Eigen::Map<const Eigen::Quaternion<T>> q(q_ptr);
    Eigen::Map<const Eigen::Matrix<T, 3, 1>> p(p_ptr);
    const Eigen::Matrix<T, 3, 3> rotation = q.normalized().toRotationMatrix();
    Eigen::Map<Eigen::Matrix<T, 3, 1>> result(c);
    result = rotation * p + (rotation.transpose() * p).cwiseProduct(p);
    return true;
  }
};

// Twenty inputs in blocks of 7, 7 and 6: the size the type is meant for.
struct TwentyInputFunctor {
  template <typename T>
  bool operator()(const T* x, const T* y, const T* z, T* c) const {
    using std::cos;
    using std::log;
    using std::sin;
    T sum_x(0.0), sum_z(0.0), yy(0.0);
    c[0] = T(0.0);
    for (int i = 0; i < 7; ++i) {
      c[0] += x[i] * y[i];
      sum_x += x[i];
      yy += y[i] * y[i];
    }
    for (int i = 0; i < 6; ++i) {
      c[0] += z[i] * z[i] * x[i];
      sum_z += z[i];
    }
    c[1] = sin(sum_x) * cos(sum_z) + log(1.0 + yy);
    return true;
  }
};

// A variable number of outputs (ceres::DYNAMIC).
struct DynamicFunctor {
  explicit DynamicFunctor(int m) : num_outputs(m) {}
  template <typename T>
  bool operator()(const T* x, T* c) const {
    using std::pow;
    for (int k = 0; k < num_outputs; ++k) {
      c[k] = pow(x[0], k + 1.5) * x[1] + T(k) * x[1] * x[1];
    }
    return true;
  }
  int num_outputs;
};

// Counts its calls and returns `succeed`.
struct CountingFunctor {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    ++*num_calls;
    c[0] = x[0] * x[0];
    c[1] = x[0] * x[1];
    return succeed;
  }
  int* num_calls;
  bool succeed;
};

// sqrt: at 0 the value is finite, the second derivative is not.
struct SqrtFunctor {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    using std::sqrt;
    c[0] = sqrt(x[0]);
    return true;
  }
};

// ---------------------------------------------------------------------------
// First order: exactly Ceres.

TEST(AutoDiffFunction, ValuesAndJacobiansAreCeres) {
  AutoDiffFunction<TwoBlockFunctor, 3, 2, 3> ours(new TwoBlockFunctor);
  ceres::AutoDiffCostFunction<TwoBlockFunctor, 3, 2, 3> theirs(
      new TwoBlockFunctor);
  const Blocks blocks = {{0.3, -0.7}, {1.1, 0.4, -0.9}};
  ExpectSameAsCeres(ours, theirs, blocks);
  ExpectSameAsCeres(ours, theirs, blocks, /*null_block=*/0);
  ExpectSameAsCeres(ours, theirs, blocks, /*null_block=*/1);
  EXPECT_EQ(ours.num_residuals(), 3);
  EXPECT_THAT(ours.parameter_block_sizes(), ::testing::ElementsAre(2, 3));
}

TEST(AutoDiffFunction, PoseGraphFunctorIsCeres) {
  AutoDiffFunction<RelativePoseError, 6, 3, 4, 3, 4> ours(
      NewRelativePoseError());
  ceres::AutoDiffCostFunction<RelativePoseError, 6, 3, 4, 3, 4> theirs(
      NewRelativePoseError());
  ExpectSameAsCeres(ours, theirs, PoseGraphPoint());
  ExpectSameAsCeres(ours, theirs, PoseGraphPoint(), /*null_block=*/2);
}

TEST(AutoDiffFunction, GradientCheckerPasses) {
  const ceres::NumericDiffOptions options;
  const std::vector<const ceres::Manifold*>* no_manifolds = nullptr;
  ceres::GradientChecker::ProbeResults results;
  {
    AutoDiffFunction<TwoBlockFunctor, 3, 2, 3> function(new TwoBlockFunctor);
    ceres::GradientChecker checker(&function, no_manifolds, options);
    const Blocks blocks = {{0.3, -0.7}, {1.1, 0.4, -0.9}};
    EXPECT_TRUE(checker.Probe(Pointers(blocks).data(), 1e-9, &results))
        << results.error_log;
  }
  {
    AutoDiffFunction<RelativePoseError, 6, 3, 4, 3, 4> function(
        NewRelativePoseError());
    ceres::EigenQuaternionManifold quaternion;
    const std::vector<const ceres::Manifold*> manifolds = {
        nullptr, &quaternion, nullptr, &quaternion};
    ceres::GradientChecker checker(&function, &manifolds, options);
    EXPECT_TRUE(
        checker.Probe(Pointers(PoseGraphPoint()).data(), 1e-9, &results))
        << results.error_log;
  }
}

// ---------------------------------------------------------------------------
// Second order.

TEST(AutoDiffFunction, HessianIsExactForPolynomialAndSine) {
  AutoDiffFunction<PolynomialSineFunctor, 2, 3> function(
      new PolynomialSineFunctor);
  const double x0 = 0.7, x1 = -1.3, x2 = 0.4;
  const std::vector<double> weights = {2.0, -3.0};
  const std::vector<double> hessian =
      ExactHessian(function, {{x0, x1, x2}}, weights);
  // 2 ∇²(x0 x1² + sin x2) − 3 ∇²(x0 x2).
  const double expected[9] = {
      0.0, 2.0 * 2.0 * x1, -3.0, 4.0 * x1,           2.0 * 2.0 * x0,
      0.0, -3.0,           0.0,  -2.0 * std::sin(x2)};
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(hessian[i], expected[i], 1e-12) << i;
}

TEST(AutoDiffFunction, HessianMatchesFiniteDifferencesOnTwoBlocks) {
  AutoDiffFunction<TwoBlockFunctor, 3, 2, 3> function(new TwoBlockFunctor);
  const Blocks blocks = {{0.3, -0.7}, {1.1, 0.4, -0.9}};
  ExpectHessianMatchesFiniteDifferences(function, blocks, {1.0, 0.0, 0.0});
  ExpectHessianMatchesFiniteDifferences(function, blocks, {0.0, 1.0, 0.0});
  ExpectHessianMatchesFiniteDifferences(function, blocks, {0.0, 0.0, 1.0});
  ExpectHessianMatchesFiniteDifferences(function, blocks, {0.5, -2.0, 1.5});
}

TEST(AutoDiffFunction, HessianIsLinearInWeights) {
  AutoDiffFunction<TwoBlockFunctor, 3, 2, 3> function(new TwoBlockFunctor);
  const Blocks blocks = {{0.3, -0.7}, {1.1, 0.4, -0.9}};
  const auto h0 = ExactHessian(function, blocks, {1.0, 0.0, 0.0});
  const auto h1 = ExactHessian(function, blocks, {0.0, 1.0, 0.0});
  const auto h2 = ExactHessian(function, blocks, {0.0, 0.0, 1.0});
  const auto h = ExactHessian(function, blocks, {0.5, -2.0, 1.5});
  for (size_t i = 0; i < h.size(); ++i) {
    EXPECT_NEAR(h[i], 0.5 * h0[i] - 2.0 * h1[i] + 1.5 * h2[i], 1e-13);
  }
}

TEST(AutoDiffFunction, TutorialFunctor) {
  AutoDiffFunction<TutorialFunctor, 1, 1> ours(new TutorialFunctor);
  ceres::AutoDiffCostFunction<TutorialFunctor, 1, 1> theirs(
      new TutorialFunctor);
  ExpectSameAsCeres(ours, theirs, {{0.5}});
  EXPECT_THAT(ExactHessian(ours, {{0.5}}, {3.0}), ::testing::ElementsAre(0.0));
}

TEST(AutoDiffFunction, PowellFunctionHessianIsExact) {
  AutoDiffFunction<PowellFunctor, 4, 1, 1, 1, 1> ours(new PowellFunctor);
  ceres::AutoDiffCostFunction<PowellFunctor, 4, 1, 1, 1, 1> theirs(
      new PowellFunctor);
  const Blocks blocks = {{3.0}, {-1.0}, {0.0}, {1.0}};
  ExpectSameAsCeres(ours, theirs, blocks, /*null_block=*/3);
  const std::vector<double> w = {1.0, -1.0, 0.5, 2.0};
  const std::vector<double> hessian = ExactHessian(ours, blocks, w);
  // r2 = (x2 − 2 x3)², r3 = √10 (x1 − x4)²; r0 and r1 are linear.
  const double a = 2.0 * w[2], b = 2.0 * std::sqrt(10.0) * w[3];
  const double expected[16] = {b,   0.0,      0.0,      -b,   //
                               0.0, a,        -2.0 * a, 0.0,  //
                               0.0, -2.0 * a, 4.0 * a,  0.0,  //
                               -b,  0.0,      0.0,      b};
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(hessian[i], expected[i], 1e-12) << i;
}

TEST(AutoDiffFunction, FunctorComparingWithDoubleTakesTheRightBranch) {
  AutoDiffFunction<BranchingFunctor, 1, 2> function(new BranchingFunctor);
  ceres::AutoDiffCostFunction<BranchingFunctor, 1, 2> theirs(
      new BranchingFunctor);
  // x0 < 0.5: c = x0² x1, ∇²c = [[2 x1, 2 x0], [2 x0, 0]].
  ExpectSameAsCeres(function, theirs, {{0.2, 1.5}});
  EXPECT_THAT(ExactHessian(function, {{0.2, 1.5}}, {1.0}),
              ::testing::Pointwise(::testing::DoubleNear(1e-15),
                                   std::vector<double>{3.0, 0.4, 0.4, 0.0}));
  // 0.5 <= x0 < 2: c = 3 x1 − x0 x1², ∇²c = [[0, −2 x1], [−2 x1, −2 x0]].
  ExpectSameAsCeres(function, theirs, {{1.0, 1.5}});
  EXPECT_THAT(ExactHessian(function, {{1.0, 1.5}}, {2.0}),
              ::testing::Pointwise(::testing::DoubleNear(1e-15),
                                   std::vector<double>{0.0, -6.0, -6.0, -4.0}));
  // x0 >= 2: constant.
  EXPECT_THAT(ExactHessian(function, {{2.5, 1.5}}, {2.0}),
              ::testing::ElementsAre(0.0, 0.0, 0.0, 0.0));
}

TEST(AutoDiffFunction, QuaternionRotatePoint) {
  AutoDiffFunction<QuaternionRotationFunctor, 3, 4, 3> function(
      new QuaternionRotationFunctor);
  ceres::AutoDiffCostFunction<QuaternionRotationFunctor, 3, 4, 3> theirs(
      new QuaternionRotationFunctor);
  const Blocks blocks = {{0.9, 0.2, -0.4, 0.3}, {1.0, -2.0, 0.5}};
  ExpectSameAsCeres(function, theirs, blocks);
  ExpectHessianMatchesFiniteDifferences(function, blocks, {1.0, -0.5, 2.0});
}

TEST(AutoDiffFunction, AngleAxisRotatePoint) {
  AutoDiffFunction<AngleAxisRotationFunctor, 3, 3, 3> function(
      new AngleAxisRotationFunctor);
  ceres::AutoDiffCostFunction<AngleAxisRotationFunctor, 3, 3, 3> theirs(
      new AngleAxisRotationFunctor);
  const Blocks blocks = {{0.3, -0.8, 0.5}, {1.0, 2.0, -0.5}};
  ExpectSameAsCeres(function, theirs, blocks);
  ExpectHessianMatchesFiniteDifferences(function, blocks, {0.7, 1.0, -1.2});
}

TEST(AutoDiffFunction, PoseGraphErrorTermWithEigenQuaternionMaps) {
  AutoDiffFunction<RelativePoseError, 6, 3, 4, 3, 4> function(
      NewRelativePoseError());
  const std::vector<double> weights = {1.0, -0.5, 0.25, 2.0, -1.0, 0.75};
  ExpectHessianMatchesFiniteDifferences(function, PoseGraphPoint(), weights);
  // Output by output too, so that no term hides another's error.
  for (int k = 0; k < 6; ++k) {
    std::vector<double> unit(6, 0.0);
    unit[k] = 1.0;
    ExpectHessianMatchesFiniteDifferences(function, PoseGraphPoint(), unit);
  }
}

TEST(AutoDiffFunction, EigenVectorOperations) {
  AutoDiffFunction<EigenVectorFunctor, 2, 3, 3> function(
      new EigenVectorFunctor);
  ceres::AutoDiffCostFunction<EigenVectorFunctor, 2, 3, 3> theirs(
      new EigenVectorFunctor);
  const Blocks blocks = {{0.5, -1.0, 2.0}, {1.5, 0.3, 0.8}};
  ExpectSameAsCeres(function, theirs, blocks);
  ExpectHessianMatchesFiniteDifferences(function, blocks, {1.0, 0.5});
}

TEST(AutoDiffFunction, EigenQuaternionToRotationMatrix) {
  AutoDiffFunction<RotationMatrixFunctor, 3, 4, 3> function(
      new RotationMatrixFunctor);
  ceres::AutoDiffCostFunction<RotationMatrixFunctor, 3, 4, 3> theirs(
      new RotationMatrixFunctor);
  const Blocks blocks = {{0.2, -0.5, 0.3, 0.9}, {1.0, -0.4, 0.7}};
  ExpectSameAsCeres(function, theirs, blocks);
  ExpectHessianMatchesFiniteDifferences(function, blocks, {0.5, 1.0, -1.5});
}

TEST(AutoDiffFunction, TwentyInputs) {
  AutoDiffFunction<TwentyInputFunctor, 2, 7, 7, 6> function(
      new TwentyInputFunctor);
  Blocks blocks(3);
  for (int i = 0; i < 7; ++i) blocks[0].push_back(0.1 * i - 0.3);
  for (int i = 0; i < 7; ++i) blocks[1].push_back(0.5 - 0.15 * i);
  for (int i = 0; i < 6; ++i) blocks[2].push_back(0.2 * i * i - 0.4);
  ExpectHessianMatchesFiniteDifferences(function, blocks, {1.0, -2.0});
}

TEST(AutoDiffFunction, DynamicNumberOfOutputs) {
  AutoDiffFunction<DynamicFunctor, ceres::DYNAMIC, 2> function(
      new DynamicFunctor(3), 3);
  ceres::AutoDiffCostFunction<DynamicFunctor, ceres::DYNAMIC, 2> theirs(
      new DynamicFunctor(3), 3);
  EXPECT_EQ(function.num_residuals(), 3);
  const Blocks blocks = {{1.3, -0.6}};
  ExpectSameAsCeres(function, theirs, blocks);
  ExpectHessianMatchesFiniteDifferences(function, blocks, {1.0, -2.0, 0.5});

  // Moving keeps the number of outputs and the functor.
  AutoDiffFunction<DynamicFunctor, ceres::DYNAMIC, 2> moved(
      std::move(function));
  EXPECT_EQ(moved.num_residuals(), 3);
  EXPECT_EQ(moved.functor().num_outputs, 3);
  ExpectSameAsCeres(moved, theirs, blocks);
}

TEST(AutoDiffFunction, ZeroWeightsSkipTheFunctorAndBorrowedFunctorSurvives) {
  int num_calls = 0;
  CountingFunctor functor{&num_calls, true};
  {
    AutoDiffFunction<CountingFunctor, 2, 2> function(
        &functor, ceres::DO_NOT_TAKE_OWNERSHIP);
    EXPECT_THAT(ExactHessian(function, {{1.0, 2.0}}, {0.0, 0.0}),
                ::testing::Each(0.0));
    EXPECT_EQ(num_calls, 0);
    EXPECT_THAT(ExactHessian(function, {{1.0, 2.0}}, {0.0, 1.0}),
                ::testing::ElementsAre(0.0, 1.0, 1.0, 0.0));
    EXPECT_EQ(num_calls, 1);
  }
  // The function did not delete the functor it borrowed.
  EXPECT_EQ(functor.num_calls, &num_calls);
}

TEST(AutoDiffFunction, FailingFunctorFails) {
  int num_calls = 0;
  AutoDiffFunction<CountingFunctor, 2, 2> function(
      new CountingFunctor{&num_calls, false});
  const Blocks blocks = {{1.0, 2.0}};
  double residuals[2];
  EXPECT_FALSE(function.Evaluate(Pointers(blocks).data(), residuals, nullptr));
  std::vector<double> hessian(4);
  const double weights[2] = {1.0, 1.0};
  EXPECT_FALSE(function.EvaluateWeightedHessian(Pointers(blocks).data(),
                                                weights, hessian.data()));
}

TEST(AutoDiffFunction, NonFiniteHessianFails) {
  AutoDiffFunction<SqrtFunctor, 1, 1> function(new SqrtFunctor);
  const Blocks blocks = {{0.0}};
  double hessian[1];
  const double weight = 1.0;
  EXPECT_FALSE(function.EvaluateWeightedHessian(Pointers(blocks).data(),
                                                &weight, hessian));
}

// ---------------------------------------------------------------------------
// Every math function: gradient equal to ceres::Jet's, Hessian equal to
// finite differences of Ceres's exact Jacobian.

class MathFunctionTest : public ::testing::TestWithParam<int> {};

TEST_P(MathFunctionTest, GradientIsCeresAndHessianMatchesFiniteDifferences) {
  const Math which = static_cast<Math>(GetParam());
  AutoDiffFunction<MathFunctor, 1, 2> function(new MathFunctor{which});
  ceres::AutoDiffCostFunction<MathFunctor, 1, 2> theirs(new MathFunctor{which});
  const Blocks blocks = {{0.8, -1.1}};

  // The second-order jet's value and gradient against ceres::Jet's.
  using Jet = internal::SecondOrderJet<2>;
  const Jet x[2] = {Jet(blocks[0][0], 0), Jet(blocks[0][1], 1)};
  Jet c;
  ASSERT_TRUE(MathFunctor{which}(x, &c));
  double value, jacobian[2];
  double* jacobians[1] = {jacobian};
  ASSERT_TRUE(theirs.Evaluate(Pointers(blocks).data(), &value, jacobians));
  EXPECT_NEAR(c.a, value, 1e-15 * std::abs(value));
  EXPECT_NEAR(c.v[0], jacobian[0], 1e-14 * std::abs(jacobian[0]) + 1e-300);
  EXPECT_NEAR(c.v[1], jacobian[1], 1e-14 * std::abs(jacobian[1]) + 1e-300);

  // The finite differences are of the first derivatives, which are Ceres's.
  ExpectHessianMatchesFiniteDifferences(function, blocks, {1.0});
}

INSTANTIATE_TEST_SUITE_P(AllFunctions, MathFunctionTest,
                         ::testing::Range(0, static_cast<int>(Math::kCount)));

// ---------------------------------------------------------------------------
// SecondOrderJet itself.

TEST(SecondOrderJet, PackedUpperTriangleLayout) {
  using Jet = internal::SecondOrderJet<4>;
  EXPECT_EQ(Jet::kHessianSize, 10);
  EXPECT_EQ(Jet::HessianIndex(0, 0), 0);
  EXPECT_EQ(Jet::HessianIndex(0, 3), 3);
  EXPECT_EQ(Jet::HessianIndex(1, 1), 4);
  EXPECT_EQ(Jet::HessianIndex(2, 3), 8);
  EXPECT_EQ(Jet::HessianIndex(3, 3), 9);
  const Jet x0(2.0, 0), x3(-3.0, 3);
  const Jet product = x0 * x3 * x3;  // ∂²/∂x0∂x3 = 2 x3, ∂²/∂x3² = 2 x0.
  EXPECT_EQ(product.a, 18.0);
  EXPECT_EQ(product.hessian(0, 3), -6.0);
  EXPECT_EQ(product.hessian(3, 0), -6.0);
  EXPECT_EQ(product.hessian(3, 3), 4.0);
  EXPECT_EQ(product.hessian(0, 0), 0.0);
}

TEST(SecondOrderJet, ConstantsFromDoubleAndLimits) {
  using Jet = internal::SecondOrderJet<3>;
  const Jet one = 1.0;
  Jet x(0.5, 1);
  x = 2;  // Assignment from a number makes a constant.
  EXPECT_EQ(x.a, 2.0);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(x.v[i], 0.0);
  for (double h : x.h) EXPECT_EQ(h, 0.0);
  EXPECT_TRUE(one < x && x > 1.5 && 1.5 < x && x == 2.0 && 2.0 == x);
  EXPECT_TRUE(x != one && x >= 2.0 && x <= 2.0 && one <= 1.0);
  EXPECT_EQ(std::numeric_limits<Jet>::epsilon().a,
            std::numeric_limits<double>::epsilon());
  EXPECT_EQ(Eigen::NumTraits<Jet>::epsilon().a,
            std::numeric_limits<double>::epsilon());
  EXPECT_TRUE(ceres::isfinite(x));
  EXPECT_TRUE(isnan(Jet(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_EQ(fpclassify(Jet(0.0)), FP_ZERO);
}

TEST(SecondOrderJet, PowAtZeroBase) {
  using Jet = internal::SecondOrderJet<2>;
  const Jet x(0.0, 0);
  // x² at 0: second derivative 2, not 0·∞.
  const Jet square = pow(x, 2.0);
  EXPECT_EQ(square.a, 0.0);
  EXPECT_EQ(square.v[0], 0.0);
  EXPECT_EQ(square.hessian(0, 0), 2.0);
  // x¹ at 0 is x.
  const Jet identity = pow(x, 1.0);
  EXPECT_EQ(identity.v[0], 1.0);
  EXPECT_EQ(identity.hessian(0, 0), 0.0);
  // x^g with a constant jet exponent g = 2: as with a double exponent.
  const Jet square_by_jet = pow(x, Jet(2.0));
  EXPECT_EQ(square_by_jet.hessian(0, 0), 2.0);
  EXPECT_EQ(square_by_jet.v[0], 0.0);
  // 0^y for y > 0 is identically 0 near y.
  const Jet zero_power = pow(0.0, Jet(1.5, 1));
  EXPECT_EQ(zero_power.a, 0.0);
  EXPECT_EQ(zero_power.v[1], 0.0);
  EXPECT_EQ(zero_power.hessian(1, 1), 0.0);
}

TEST(SecondOrderJet, PowOfNegativeBaseAndIntegerExponent) {
  using Jet = internal::SecondOrderJet<2>;
  // (−2 + x0)^3 with the exponent a constant: derivatives in x0 exist.
  const Jet cube = pow(Jet(-2.0, 0), Jet(3.0));
  EXPECT_EQ(cube.a, -8.0);
  EXPECT_EQ(cube.v[0], 12.0);
  EXPECT_EQ(cube.hessian(0, 0), -12.0);
  // With a varying exponent, derivatives involving it do not.
  const Jet varying = pow(Jet(-2.0, 0), Jet(3.0, 1));
  EXPECT_EQ(varying.a, -8.0);
  EXPECT_EQ(varying.v[0], 12.0);
  EXPECT_EQ(varying.hessian(0, 0), -12.0);
  EXPECT_TRUE(std::isnan(varying.v[1]));
  EXPECT_TRUE(std::isnan(varying.hessian(0, 1)));
  EXPECT_TRUE(std::isnan(varying.hessian(1, 1)));
}

// The jet–double overloads equal the jet–jet ones with a constant jet.
TEST(SecondOrderJet, MixedOverloadsEqualConstantJetOverloads) {
  using Jet = internal::SecondOrderJet<2>;
  const Jet u = Jet(0.4, 0) * Jet(-0.3, 1) + Jet(0.7, 0);
  const double s = -0.6;
  auto expect_equal = [](const Jet& f, const Jet& g) {
    EXPECT_DOUBLE_EQ(f.a, g.a);
    for (int i = 0; i < 2; ++i) EXPECT_DOUBLE_EQ(f.v[i], g.v[i]);
    for (int k = 0; k < Jet::kHessianSize; ++k) {
      EXPECT_NEAR(f.h[k], g.h[k], 1e-15);
    }
  };
  expect_equal(atan2(u, s), atan2(u, Jet(s)));
  expect_equal(atan2(s, u), atan2(Jet(s), u));
  expect_equal(hypot(u, s), hypot(u, Jet(s)));
  expect_equal(hypot(s, u), hypot(Jet(s), u));
  expect_equal(pow(u, 1.7), pow(u, Jet(1.7)));
  expect_equal(pow(1.7, u), pow(Jet(1.7), u));
  expect_equal(u + s, u + Jet(s));
  expect_equal(s + u, Jet(s) + u);
  expect_equal(u - s, u - Jet(s));
  expect_equal(s - u, Jet(s) - u);
  expect_equal(u * s, u * Jet(s));
  expect_equal(s * u, Jet(s) * u);
  expect_equal(u / s, u / Jet(s));
  expect_equal(s / u, Jet(s) / u);
  expect_equal(fmax(u, s), fmax(u, Jet(s)));
  expect_equal(fmin(s, u), fmin(Jet(s), u));
  expect_equal(fdim(u, s), fdim(u, Jet(s)));
  expect_equal(copysign(u, s), copysign(u, Jet(s)));
}

TEST(SecondOrderJet, NonSmoothFunctionsFollowCeres) {
  using Jet = internal::SecondOrderJet<1>;
  const Jet x(-1.5, 0);
  EXPECT_EQ(abs(x).a, 1.5);
  EXPECT_EQ(abs(x).v[0], -1.0);
  EXPECT_EQ(floor(x).a, -2.0);
  EXPECT_EQ(floor(x).v[0], 0.0);
  EXPECT_EQ(ceil(x).a, -1.0);
  EXPECT_EQ(fmax(x, 0.0).a, 0.0);
  EXPECT_EQ(fmax(x, 0.0).v[0], 0.0);
  EXPECT_EQ(fmin(x, 0.0).v[0], 1.0);
  EXPECT_EQ(fdim(x, -2.0).a, 0.5);
  EXPECT_EQ(fdim(x, -1.0).a, 0.0);
  EXPECT_EQ(copysign(x, 1.0).v[0], -1.0);
  EXPECT_TRUE(std::isnan(copysign(x, Jet(0.0)).v[0]));
}

}  // namespace
}  // namespace proxnlp
