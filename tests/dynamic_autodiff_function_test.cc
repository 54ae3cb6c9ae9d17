// Tests of DynamicAutoDiffFunction and of its taped scalar: values and
// Jacobians against ceres::DynamicAutoDiffCostFunction, Hessians against
// AutoDiffFunction (SecondOrderJet, forward over forward mode) on the same
// functors, for every math function and for functors written for Ceres
// (Eigen quaternion maps), and against finite differences on a function of
// 400 inputs.

#include "proxnlp/dynamic_autodiff_function.h"

#include <cmath>
#include <limits>
#include <memory>
#include <thread>
#include <vector>

#include "ceres/dynamic_autodiff_cost_function.h"
#include "gtest/gtest.h"
#include "hessian_test_utils.h"
#include "math_functor.h"
#include "proxnlp/autodiff_function.h"
#include "rope_problem.h"
#include "test_problems.h"

namespace proxnlp {
namespace {

using testing::Blocks;
using testing::ExactHessian;
using testing::Math;
using testing::MathFunctor;
using testing::Pointers;
using testing::TotalSize;

// A fixed-size functor of four blocks as a dynamic one.
template <typename Functor>
struct FourBlocks {
  template <typename T>
  bool operator()(T const* const* p, T* c) const {
    return functor(p[0], p[1], p[2], p[3], c);
  }
  Functor functor;
};

// A fixed-size functor of one block as a dynamic one.
template <typename Functor>
struct OneBlock {
  template <typename T>
  bool operator()(T const* const* p, T* c) const {
    return functor(p[0], c);
  }
  Functor functor;
};

template <typename Function>
Function* WithBlocks(Function* function, const Blocks& blocks,
                     int num_outputs) {
  for (const auto& block : blocks) {
    function->AddParameterBlock(static_cast<int>(block.size()));
  }
  function->SetNumResiduals(num_outputs);
  return function;
}

// Entry by entry within `tolerance` of the largest entry of `expected` (at
// least 1), and exactly symmetric.
void ExpectHessiansNear(const std::vector<double>& actual,
                        const std::vector<double>& expected, int n,
                        double tolerance) {
  double scale = 1.0;
  for (double entry : expected) scale = std::max(scale, std::abs(entry));
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      EXPECT_EQ(actual[i * n + j], actual[j * n + i]) << i << ", " << j;
      EXPECT_NEAR(actual[i * n + j], expected[i * n + j], tolerance * scale)
          << "H(" << i << ", " << j << ")";
    }
  }
}

testing::RelativePoseError PoseError() {
  return testing::ExampleRelativePoseError();
}

Blocks PosePair() { return testing::ExamplePosePair(); }

using PoseFunctor = FourBlocks<testing::RelativePoseError>;

TEST(DynamicAutoDiffFunction, ValuesAndJacobiansAreCeres) {
  const Blocks blocks = PosePair();
  DynamicAutoDiffFunction<PoseFunctor> ours(new PoseFunctor{PoseError()});
  ceres::DynamicAutoDiffCostFunction<PoseFunctor> theirs(
      new PoseFunctor{PoseError()});
  WithBlocks(&ours, blocks, 6);
  WithBlocks(&theirs, blocks, 6);
  EXPECT_EQ(ours.parameter_block_sizes(), theirs.parameter_block_sizes());
  EXPECT_EQ(ours.num_residuals(), 6);
  // Block 2 without a Jacobian, as for a constant block.
  std::vector<std::vector<double>> jacobians_ours, jacobians_theirs;
  std::vector<double*> pointers_ours, pointers_theirs;
  for (size_t b = 0; b < blocks.size(); ++b) {
    jacobians_ours.emplace_back(6 * blocks[b].size(), -1.0);
    jacobians_theirs.emplace_back(6 * blocks[b].size(), -2.0);
    pointers_ours.push_back(b == 2 ? nullptr : jacobians_ours[b].data());
    pointers_theirs.push_back(b == 2 ? nullptr : jacobians_theirs[b].data());
  }
  double r_ours[6], r_theirs[6];
  ASSERT_TRUE(
      ours.Evaluate(Pointers(blocks).data(), r_ours, pointers_ours.data()));
  ASSERT_TRUE(theirs.Evaluate(Pointers(blocks).data(), r_theirs,
                              pointers_theirs.data()));
  for (int k = 0; k < 6; ++k) EXPECT_EQ(r_ours[k], r_theirs[k]);
  for (size_t b = 0; b < blocks.size(); ++b) {
    if (b != 2) EXPECT_EQ(jacobians_ours[b], jacobians_theirs[b]);
  }
}

// The relative-pose error of Ceres's pose_graph_3d example (Eigen
// quaternion maps, products, conjugates, matrix–vector products with
// doubles) against AutoDiffFunction on the same functor.
TEST(DynamicAutoDiffFunction, PoseGraphFunctorHessianIsAutoDiffFunctions) {
  const Blocks blocks = PosePair();
  DynamicAutoDiffFunction<PoseFunctor> ours(new PoseFunctor{PoseError()});
  WithBlocks(&ours, blocks, 6);
  AutoDiffFunction<testing::RelativePoseError, 6, 3, 4, 3, 4> fixed(
      new testing::RelativePoseError(PoseError()));
  const std::vector<double> weights = {0.5, -1.0, 2.0, 0.25, -0.75, 1.5};
  ExpectHessiansNear(ExactHessian(ours, blocks, weights),
                     ExactHessian(fixed, blocks, weights), 14, 1e-13);
}

TEST(DynamicAutoDiffFunction, HessianIsLinearInWeights) {
  const Blocks blocks = PosePair();
  DynamicAutoDiffFunction<PoseFunctor> ours(new PoseFunctor{PoseError()});
  WithBlocks(&ours, blocks, 6);
  std::vector<double> sum(14 * 14, 0.0);
  for (int k = 0; k < 6; ++k) {
    std::vector<double> unit(6, 0.0);
    unit[k] = 1.0 + k;
    const std::vector<double> hessian = ExactHessian(ours, blocks, unit);
    for (size_t e = 0; e < sum.size(); ++e) sum[e] += hessian[e];
  }
  ExpectHessiansNear(ExactHessian(ours, blocks, {1, 2, 3, 4, 5, 6}), sum, 14,
                     1e-14);
}

// The rope's total length over 200 points (400 inputs, 8 per sweep: 50
// sweeps) against five-point differences of Ceres's exact Jacobians.
TEST(DynamicAutoDiffFunction, FourHundredInputsMatchFiniteDifferences) {
  constexpr int kNumPoints = 200;
  using testing::TotalLength;
  DynamicAutoDiffFunction<TotalLength> ours(new TotalLength{kNumPoints, 150.0});
  Blocks blocks;
  for (int i = 0; i < kNumPoints; ++i) {
    blocks.push_back({0.7 * i + 0.05 * std::sin(3.0 * i),
                      -20.0 * std::sin(M_PI * i / (kNumPoints - 1)) +
                          0.1 * std::cos(5.0 * i)});
  }
  WithBlocks(&ours, blocks, 1);
  testing::ExpectHessianMatchesFiniteDifferences(ours, blocks, {1.7}, 1e-8);
}

// Counts its calls.
struct Counting {
  template <typename T>
  bool operator()(T const* const* p, T* c) const {
    ++*calls;
    c[0] = p[0][0] * p[0][0];
    return true;
  }
  int* calls;
};

// Always fails.
struct Failing {
  template <typename T>
  bool operator()(T const* const*, T*) const {
    return false;
  }
};

// sqrt: at 0 the value is finite, the second derivative is not.
struct SqrtAtZero {
  template <typename T>
  bool operator()(T const* const* p, T* c) const {
    c[0] = sqrt(p[0][0]);
    return true;
  }
};

TEST(DynamicAutoDiffFunction, ZeroWeightsSkipTheFunctorAndBorrowedFunctor) {
  int calls = 0;
  Counting functor{&calls};
  const Blocks blocks = {{3.0}};
  {
    DynamicAutoDiffFunction<Counting> function(&functor,
                                               ceres::DO_NOT_TAKE_OWNERSHIP);
    WithBlocks(&function, blocks, 1);
    EXPECT_EQ(ExactHessian(function, blocks, {0.0}), std::vector<double>{0.0});
    EXPECT_EQ(calls, 0);
    EXPECT_EQ(ExactHessian(function, blocks, {0.5}), std::vector<double>{1.0});
    EXPECT_EQ(calls, 1);
  }
  // The borrowed functor outlives the function.
  EXPECT_EQ(functor.calls, &calls);
}

TEST(DynamicAutoDiffFunction, FailingFunctorOrNonFiniteHessianFails) {
  const Blocks blocks = {{0.0}};
  const double weight = 1.0;
  double hessian = 0.0;
  DynamicAutoDiffFunction<Failing> failing(new Failing);
  WithBlocks(&failing, blocks, 1);
  EXPECT_FALSE(failing.EvaluateWeightedHessian(Pointers(blocks).data(), &weight,
                                               &hessian));
  DynamicAutoDiffFunction<SqrtAtZero> sqrt_at_zero(new SqrtAtZero);
  WithBlocks(&sqrt_at_zero, blocks, 1);
  EXPECT_FALSE(sqrt_at_zero.EvaluateWeightedHessian(Pointers(blocks).data(),
                                                    &weight, &hessian));
}

// Each call records on a tape of its own thread.
TEST(DynamicAutoDiffFunction, ThreadsEvaluateAtOnce) {
  const Blocks blocks = PosePair();
  DynamicAutoDiffFunction<PoseFunctor> function(new PoseFunctor{PoseError()});
  WithBlocks(&function, blocks, 6);
  const std::vector<double> weights = {1, -2, 3, -4, 5, -6};
  const std::vector<double> expected = ExactHessian(function, blocks, weights);
  std::vector<std::vector<double>> results(4);
  std::vector<std::thread> threads;
  for (auto& result : results) {
    threads.emplace_back([&] {
      for (int repeat = 0; repeat < 50; ++repeat) {
        result = ExactHessian(function, blocks, weights);
      }
    });
  }
  for (auto& thread : threads) thread.join();
  for (const auto& result : results) EXPECT_EQ(result, expected);
}

// ---------------------------------------------------------------------------
// Every math function: the taped Hessian equals SecondOrderJet's.

class TapedMathFunctionTest : public ::testing::TestWithParam<int> {};

TEST_P(TapedMathFunctionTest, HessianIsSecondOrderJets) {
  const Math which = static_cast<Math>(GetParam());
  using Dynamic = OneBlock<MathFunctor>;
  DynamicAutoDiffFunction<Dynamic> taped(new Dynamic{MathFunctor{which}});
  AutoDiffFunction<MathFunctor, 1, 2> jet(new MathFunctor{which});
  const Blocks blocks = {{0.8, -1.1}};
  WithBlocks(&taped, blocks, 1);
  ExpectHessiansNear(ExactHessian(taped, blocks, {1.3}),
                     ExactHessian(jet, blocks, {1.3}), 2, 1e-14);
}

INSTANTIATE_TEST_SUITE_P(AllFunctions, TapedMathFunctionTest,
                         ::testing::Range(0, static_cast<int>(Math::kCount)));

// At the non-smooth points the two scalar types agree on which Hessian
// entries exist.
TEST(TapedScalar, NonSmoothPointsFollowSecondOrderJet) {
  using internal::HessianTape;
  using internal::SecondOrderJet;
  using internal::TapedScalar;
  // pow(x0, x1) at x0 = 0, x1 = 1 (mixed derivative −∞), pow(x0, x1) at
  // x0 < 0 with integer x1 (no derivative along x1), copysign at 0.
  struct Case {
    double x0, x1;
    int which;
  };
  for (const Case& c :
       {Case{0.0, 1.0, 0}, Case{0.0, 2.0, 0}, Case{-2.0, 3.0, 0},
        Case{1.5, 0.0, 1}, Case{-0.5, 2.0, 2}}) {
    auto apply = [&](const auto& x0, const auto& x1) {
      if (c.which == 0) return pow(x0, x1) + 0.0 * x0 * x1;
      if (c.which == 1) return copysign(x0 * x0, x1);
      return pow(-0.5 + 0.0 * x0, x1) * x0;
    };
    const SecondOrderJet<2> jet =
        apply(SecondOrderJet<2>(c.x0, 0), SecondOrderJet<2>(c.x1, 1));
    HessianTape tape;
    const HessianTape::Recording recording(&tape);
    const TapedScalar x0 = tape.AddInput(c.x0);
    const TapedScalar x1 = tape.AddInput(c.x1);
    const TapedScalar taped = apply(x0, x1);
    const double weight = 1.0;
    double hessian[4];
    const bool finite = tape.WeightedHessian(&taped, &weight, 1, hessian);
    EXPECT_EQ(taped.a, jet.a) << c.which << " at " << c.x0 << ", " << c.x1;
    bool jet_finite = true;
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) {
        jet_finite = jet_finite && std::isfinite(jet.hessian(i, j));
      }
    }
    EXPECT_EQ(finite, jet_finite) << c.which << " at " << c.x0 << ", " << c.x1;
    if (finite && jet_finite) {
      for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 2; ++j) {
          EXPECT_NEAR(hessian[i * 2 + j], jet.hessian(i, j), 1e-14);
        }
      }
    }
  }
}

// Without an active tape, operations compute values only.
TEST(TapedScalar, WithoutATapeOperationsAreConstants) {
  const internal::TapedScalar x(2.0);
  const internal::TapedScalar y = sin(x) * x + pow(x, 3.0);
  EXPECT_EQ(y.index, -1);
  EXPECT_DOUBLE_EQ(y.a, std::sin(2.0) * 2.0 + 8.0);
}

}  // namespace
}  // namespace proxnlp
