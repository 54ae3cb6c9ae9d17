// Iterative refinement with factors of various quality: a slightly wrong
// factor converges, a wrong one is not allowed to make things worse.
#include "iterative_refinement.h"

#include <random>

#include "Eigen/Dense"
#include "gtest/gtest.h"

namespace proxnlp::internal {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

class IterativeRefinementTest : public ::testing::Test {
 protected:
  IterativeRefinementTest() {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    auto random = [&](int rows, int cols) {
      return MatrixXd::NullaryExpr(rows, cols, [&] { return uniform(rng); });
    };
    const MatrixXd a = random(kSize, kSize);
    k_ = a * a.transpose() + MatrixXd::Identity(kSize, kSize);
    rhs_ = random(kSize, 1);
  }

  // Refines K x = −rhs from x = −F⁻¹ rhs, F = `factor`.
  RefinementResult Refine(const MatrixXd& factor, double tolerance,
                          int max_num_steps, VectorXd* x,
                          bool solve_fails = false) const {
    const Eigen::PartialPivLU<MatrixXd> lu(factor);
    *x = -lu.solve(rhs_);
    return RefineSolution(
        [&](const VectorXd& v, VectorXd* out) { *out = k_ * v; },
        [&](VectorXd* b) {
          if (solve_fails) return false;
          *b = lu.solve(*b);
          return true;
        },
        rhs_, tolerance, max_num_steps, x);
  }
  double Residual(const VectorXd& x) const {
    return (k_ * x + rhs_).lpNorm<Eigen::Infinity>();
  }
  double Scale() const { return 1.0 + rhs_.lpNorm<Eigen::Infinity>(); }

  static constexpr int kSize = 30;
  MatrixXd k_;
  VectorXd rhs_;
};

TEST_F(IterativeRefinementTest, ASlightlyWrongFactorConvergesToTheTolerance) {
  VectorXd x;
  const double initial = Residual(-(1.01 * k_).lu().solve(rhs_));
  const RefinementResult result = Refine(1.01 * k_, 1e-12, 10, &x);
  EXPECT_GT(initial, 1e-4 * Scale());
  EXPECT_GE(result.num_steps, 3);
  EXPECT_LT(result.num_steps, 10);
  EXPECT_LE(result.residual_norm, 1e-12 * Scale());
  EXPECT_EQ(result.residual_norm, Residual(x));
}

TEST_F(IterativeRefinementTest, StopsAfterMaxNumSteps) {
  VectorXd x;
  const RefinementResult result = Refine(1.01 * k_, 1e-14, 1, &x);
  EXPECT_EQ(result.num_steps, 1);
  // One step of the contraction I − F⁻¹K = (0.01/1.01) I.
  EXPECT_LE(result.residual_norm,
            1e-1 * Residual(-(1.01 * k_).lu().solve(rhs_)));
  EXPECT_GT(result.residual_norm, 1e-14 * Scale());
}

TEST_F(IterativeRefinementTest, AnExactSolutionNeedsNoStep) {
  VectorXd x;
  const RefinementResult result = Refine(k_, 1e-10, 10, &x);
  EXPECT_EQ(result.num_steps, 0);
  EXPECT_EQ(result.residual_norm, Residual(x));
}

// With F = K/3 every correction overshoots: x − 3K⁻¹r has residual −2r.
// The first iterate is kept.
TEST_F(IterativeRefinementTest, KeepsTheBestIterateWhenACorrectionHurts) {
  VectorXd x;
  const RefinementResult result = Refine(k_ / 3.0, 1e-14, 10, &x);
  const VectorXd first = -(k_ / 3.0).lu().solve(rhs_);
  EXPECT_EQ(result.num_steps, 0);
  EXPECT_LE((x - first).lpNorm<Eigen::Infinity>(), 1e-15 * first.norm());
  EXPECT_EQ(result.residual_norm, Residual(x));
}

TEST_F(IterativeRefinementTest, AFailedSolveEndsRefinement) {
  VectorXd x;
  const RefinementResult result =
      Refine(1.01 * k_, 1e-14, 10, &x, /*solve_fails=*/true);
  EXPECT_EQ(result.num_steps, 0);
  EXPECT_EQ(result.residual_norm, Residual(x));
  EXPECT_GT(result.residual_norm, 1e-4 * Scale());
}

}  // namespace
}  // namespace proxnlp::internal
