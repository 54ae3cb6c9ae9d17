// Tests of FiniteDifferenceHessian (the second-order term of a block whose
// function is a plain ceres::CostFunction) and of
// AddFiniteDifferenceHessians: accuracy against the exact Hessian of the
// same functor, constants, bounds and failures, and which blocks get one.

#include "finite_difference_hessian.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "ceres/autodiff_cost_function.h"
#include "ceres/numeric_diff_cost_function.h"
#include "gtest/gtest.h"
#include "hessian_test_utils.h"
#include "program.h"
#include "proxnlp/autodiff_function.h"
#include "proxnlp/problem.h"

namespace proxnlp::internal {
namespace {

using testing::Blocks;
using testing::ExactHessian;
using testing::Pointers;
using testing::TotalSize;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Two blocks of sizes 2 and 3, three outputs coupling them through
// exp, sin, products and a quotient: a Hessian with every entry nonzero.
struct Coupled {
  template <typename T>
  bool operator()(const T* x, const T* y, T* c) const {
    using std::exp;
    using std::sin;
    c[0] = exp(0.3 * x[0]) * y[0] * y[1] + sin(x[1] * y[2]);
    c[1] = x[0] * x[0] * x[1] / (2.0 + y[0] * y[0]) - y[1] * y[2] * y[2];
    c[2] = sin(x[0] + y[0]) * (x[1] - y[2]) * (x[1] - y[2]);
    return true;
  }
};

const Blocks kPoint = {{0.4, -1.3}, {0.8, 2.1, -0.6}};
const std::vector<double> kWeights = {1.5, -0.7, 2.0};

std::vector<FiniteDifferenceParameter> Variables(int n) {
  std::vector<FiniteDifferenceParameter> parameters(n);
  for (auto& parameter : parameters) parameter.variable = true;
  return parameters;
}

// Largest |actual − expected| over the largest |expected|.
double RelativeError(const std::vector<double>& actual,
                     const std::vector<double>& expected) {
  double scale = 0.0, error = 0.0;
  for (size_t e = 0; e < expected.size(); ++e) {
    scale = std::max(scale, std::abs(expected[e]));
    error = std::max(error, std::abs(actual[e] - expected[e]));
  }
  return error / scale;
}

TEST(FiniteDifferenceHessian, MatchesTheExactHessianOfExactJacobians) {
  ceres::AutoDiffCostFunction<Coupled, 3, 2, 3> plain(new Coupled);
  AutoDiffFunction<Coupled, 3, 2, 3> exact(new Coupled);
  const FiniteDifferenceHessian differences(&plain, Variables(2));
  const std::vector<double> numeric =
      ExactHessian(differences, kPoint, kWeights);
  EXPECT_LT(RelativeError(numeric, ExactHessian(exact, kPoint, kWeights)),
            1e-6);
  // Symmetric by construction.
  const int n = TotalSize(kPoint);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j)
      EXPECT_EQ(numeric[i * n + j], numeric[j * n + i]);
  }
}

TEST(FiniteDifferenceHessian, MatchesTheExactHessianOfNumericJacobians) {
  ceres::NumericDiffCostFunction<Coupled, ceres::CENTRAL, 3, 2, 3> numeric_diff(
      new Coupled);
  AutoDiffFunction<Coupled, 3, 2, 3> exact(new Coupled);
  const FiniteDifferenceHessian differences(&numeric_diff, Variables(2));
  EXPECT_LT(RelativeError(ExactHessian(differences, kPoint, kWeights),
                          ExactHessian(exact, kPoint, kWeights)),
            1e-4);
}

// Counts its evaluations and records the smallest first coordinate and
// whether a constant block was ever moved.
struct Watched {
  template <typename T>
  bool operator()(const T* x, const T* y, T* c) const {
    ++*evaluations;
    *smallest = std::min(*smallest, Value(x[0]));
    if (Value(y[0]) != 0.8) *constant_moved = true;
    if (Value(x[0]) < domain_start) return false;
    c[0] = x[0] * x[0] * x[1] + x[1] * y[0] * x[0] + y[0] * y[0] * x[1];
    return true;
  }
  static double Value(double v) { return v; }
  template <typename J>
  static double Value(const J& v) {
    return v.a;
  }
  int* evaluations;
  double* smallest;
  bool* constant_moved;
  double domain_start = -kInfinity;
};

struct WatchedFixture {
  int evaluations = 0;
  double smallest = kInfinity;
  bool constant_moved = false;
  Watched functor(double domain_start = -kInfinity) {
    return Watched{&evaluations, &smallest, &constant_moved, domain_start};
  }
};

TEST(FiniteDifferenceHessian, ConstantsAreNeverMovedAndHaveNoCurvature) {
  WatchedFixture watch;
  ceres::AutoDiffCostFunction<Watched, 1, 2, 1> plain(
      new Watched(watch.functor()));
  AutoDiffFunction<Watched, 1, 2, 1> exact(new Watched(watch.functor()));
  std::vector<FiniteDifferenceParameter> parameters(2);
  parameters[0].variable = true;  // y is constant
  const FiniteDifferenceHessian differences(&plain, parameters);
  EXPECT_EQ(differences.num_variable_coordinates(), 2);
  const Blocks point = {{0.5, -0.2}, {0.8}};
  const std::vector<double> numeric = ExactHessian(differences, point, {2.0});
  const std::vector<double> expected = ExactHessian(exact, point, {2.0});
  EXPECT_FALSE(watch.constant_moved);
  // Two evaluations per variable coordinate.
  EXPECT_EQ(watch.evaluations, 4 + 1);  // and the exact Hessian's one
  for (int i : {0, 1}) {
    for (int j : {0, 1}) {
      EXPECT_NEAR(numeric[i * 3 + j], expected[i * 3 + j], 1e-8);
    }
  }
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(numeric[2 * 3 + k], 0.0);
    EXPECT_EQ(numeric[k * 3 + 2], 0.0);
  }
}

TEST(FiniteDifferenceHessian, ZeroWeightsEvaluateNothing) {
  WatchedFixture watch;
  ceres::AutoDiffCostFunction<Watched, 1, 2, 1> plain(
      new Watched(watch.functor()));
  const FiniteDifferenceHessian differences(&plain, Variables(2));
  const std::vector<double> numeric =
      ExactHessian(differences, {{0.5, -0.2}, {0.8}}, {0.0});
  EXPECT_EQ(watch.evaluations, 0);
  EXPECT_EQ(numeric, std::vector<double>(9, 0.0));
}

// At a lower bound the differences step inwards only (one-sided, second
// order), so that a function undefined below it is never evaluated there.
TEST(FiniteDifferenceHessian, StaysInsideTheBounds) {
  WatchedFixture watch;
  ceres::AutoDiffCostFunction<Watched, 1, 2, 1> plain(
      new Watched(watch.functor()));
  AutoDiffFunction<Watched, 1, 2, 1> exact(new Watched(watch.functor()));
  std::vector<FiniteDifferenceParameter> parameters = Variables(2);
  parameters[0].lower = {0.5, -kInfinity};
  parameters[0].upper = {kInfinity, kInfinity};
  const FiniteDifferenceHessian differences(&plain, parameters);
  const Blocks at_bound = {{0.5, -0.2}, {0.8}};
  const std::vector<double> numeric =
      ExactHessian(differences, at_bound, {2.0});
  EXPECT_GE(watch.smallest, 0.5);
  const std::vector<double> expected = ExactHessian(exact, at_bound, {2.0});
  EXPECT_LT(RelativeError(numeric, expected), 1e-7);
}

// A function that fails below x0 = 0.5 − 1e-5 (a domain the bounds do not
// say): the central difference fails there and the one-sided one on the
// other side takes over.
TEST(FiniteDifferenceHessian, FailureOnOneSideUsesTheOther) {
  WatchedFixture watch;
  ceres::AutoDiffCostFunction<Watched, 1, 2, 1> plain(
      new Watched(watch.functor(0.5 - 1e-5)));
  AutoDiffFunction<Watched, 1, 2, 1> exact(new Watched(watch.functor()));
  const FiniteDifferenceHessian differences(&plain, Variables(2));
  const Blocks point = {{0.5, -0.2}, {0.8}};
  const std::vector<double> numeric = ExactHessian(differences, point, {2.0});
  const std::vector<double> expected = ExactHessian(exact, point, {2.0});
  EXPECT_LT(RelativeError(numeric, expected), 1e-7);
}

// Fails at every x0 within 1 of 0.5 but 0.5 itself.
struct Isolated {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    const double x0 = Value(x[0]);
    if (x0 != 0.5 && std::abs(x0 - 0.5) < 1.0) return false;
    c[0] = x[0] * x[0] * x[1] + x[1] * x[1] * x[1];
    return true;
  }
  static double Value(double v) { return v; }
  template <typename J>
  static double Value(const J& v) {
    return v.a;
  }
};

// Where both sides fail the coordinate gets no curvature (zero row and
// column); the others are still differenced.
TEST(FiniteDifferenceHessian, FailureOnBothSidesDropsTheCoordinate) {
  ceres::AutoDiffCostFunction<Isolated, 1, 2> plain(new Isolated);
  const FiniteDifferenceHessian differences(&plain, Variables(1));
  const std::vector<double> numeric =
      ExactHessian(differences, {{0.5, -0.2}}, {1.0});
  EXPECT_EQ(numeric[0], 0.0);
  EXPECT_EQ(numeric[1], 0.0);
  EXPECT_EQ(numeric[2], 0.0);
  EXPECT_NEAR(numeric[3], 6.0 * -0.2, 1e-8);  // ∂²/∂x1² = 6 x1
}

// A function whose derivatives fail at the point too (which the evaluator
// has just evaluated: a stateful function) is left with no curvature rather
// than made to fail.
TEST(FiniteDifferenceHessian, FailureAtThePointGivesNoCurvature) {
  WatchedFixture watch;
  ceres::AutoDiffCostFunction<Watched, 1, 2, 1> plain(
      new Watched(watch.functor(1.0)));
  std::vector<FiniteDifferenceParameter> parameters = Variables(2);
  parameters[0].lower = {0.5, -kInfinity};
  parameters[0].upper = {kInfinity, kInfinity};
  const FiniteDifferenceHessian differences(&plain, parameters);
  EXPECT_EQ(ExactHessian(differences, {{0.5, -0.2}, {0.8}}, {1.0}),
            std::vector<double>(9, 0.0));
}

// --- Which blocks get one ----------------------------------------------------

struct Square {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = x[0] * x[0] + x[1];
    return true;
  }
};

ceres::CostFunction* Plain() {
  return new ceres::AutoDiffCostFunction<Square, 1, 2>(new Square);
}
ceres::CostFunction* Exact() {
  return new AutoDiffFunction<Square, 1, 2>(new Square);
}

TEST(AddFiniteDifferenceHessians, GivesOneToEveryBlockWithoutItsOwn) {
  double x[2] = {1.0, 2.0}, y[2] = {3.0, 4.0};
  Problem problem;
  problem.objective()->AddResidualBlock(Plain(), nullptr, x);
  problem.objective()->AddResidualBlock(Exact(), nullptr, y);
  problem.AddEqualityConstraintBlock(Plain(), {x});
  problem.AddInequalityConstraintBlock(Exact(), {y});
  problem.AddObjectiveTerm(Plain(), {y});
  problem.objective()->SetParameterLowerBound(x, 0, 0.0);
  for (bool residual_blocks : {false, true}) {
    Program program;
    std::string error;
    ASSERT_TRUE(BuildProgram(&problem, &program, &error)) << error;
    AddFiniteDifferenceHessians(residual_blocks, &program);
    const auto source = [](const FunctionBlock& block) {
      return block.second_order_source;
    };
    using S = SecondOrderSource;
    EXPECT_EQ(source(program.residual_blocks[0]),
              residual_blocks ? S::kFiniteDifferences : S::kNone);
    EXPECT_EQ(program.residual_blocks[0].second_order != nullptr,
              residual_blocks);
    EXPECT_EQ(source(program.residual_blocks[1]), S::kExact);
    EXPECT_EQ(source(program.constraint_blocks[0]), S::kFiniteDifferences);
    EXPECT_NE(program.constraint_blocks[0].second_order, nullptr);
    EXPECT_EQ(source(program.constraint_blocks[1]), S::kExact);
    // The bounds of x: linear, nothing to add.
    ASSERT_EQ(program.constraint_blocks[2].kind, FunctionKind::kBound);
    EXPECT_EQ(program.constraint_blocks[2].second_order, nullptr);
    EXPECT_EQ(source(program.objective_terms[0]), S::kFiniteDifferences);
    EXPECT_EQ(program.owned_second_order.size(), residual_blocks ? 3u : 2u);
  }
}

}  // namespace
}  // namespace proxnlp::internal
