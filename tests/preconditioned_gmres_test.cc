#include "preconditioned_gmres.h"

#include <random>

#include "Eigen/Dense"
#include "gtest/gtest.h"

namespace proxnlp::internal {
namespace {

using Eigen::MatrixXd;
using Vector = Eigen::VectorXd;

MatrixXd RandomMatrix(int rows, int cols, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  return MatrixXd::NullaryExpr(rows, cols, [&] { return uniform(rng); });
}

// A = A₀ + U Vᵀ with rank-k U Vᵀ, preconditioned by A₀⁻¹: GMRES ends in
// k + 1 iterations with the solution of A x = b.
TEST(PreconditionedGmres, RankKChangeOfThePreconditionerTakesKPlusOneSteps) {
  const int n = 30;
  const MatrixXd a0 = RandomMatrix(n, n, 1) + 10.0 * MatrixXd::Identity(n, n);
  const Eigen::PartialPivLU<MatrixXd> lu(a0);
  for (int k : {1, 3, 6}) {
    SCOPED_TRACE(k);
    const MatrixXd a =
        a0 + RandomMatrix(n, k, 2 + k) * RandomMatrix(k, n, 20 + k);
    const Vector b = RandomMatrix(n, 1, 40 + k);
    Vector x;
    const GmresResult result = SolveWithPreconditionedGmres(
        [&](const Vector& v, Vector* out) { *out = a * v; },
        [&](Vector* v) {
          *v = lu.solve(*v);
          return true;
        },
        b, n, 1e-12, &x);
    EXPECT_TRUE(result.converged);
    EXPECT_LE(result.num_iterations, k + 1);
    const Vector exact = a.partialPivLu().solve(b);
    EXPECT_LE((x - exact).norm(), 1e-9 * exact.norm());
    EXPECT_LE((a * x - b).norm(), 1e-11 * b.norm());
  }
}

TEST(PreconditionedGmres, StopsAtTheIterationLimitWithTheBestIterate) {
  const int n = 20;
  const MatrixXd a = RandomMatrix(n, n, 5) + 4.0 * MatrixXd::Identity(n, n);
  const Vector b = RandomMatrix(n, 1, 6);
  Vector x;
  const GmresResult result = SolveWithPreconditionedGmres(
      [&](const Vector& v, Vector* out) { *out = a * v; },
      [](Vector*) { return true; }, b, 3, 1e-14, &x);
  EXPECT_FALSE(result.converged);
  EXPECT_EQ(result.num_iterations, 3);
  // The minimal-residual property: better than x = 0, and the estimate is
  // the true residual.
  EXPECT_LT((a * x - b).norm(), b.norm());
  EXPECT_NEAR(result.residual_norm, (a * x - b).norm(), 1e-10 * b.norm());
}

TEST(PreconditionedGmres, ZeroRightHandSideAndFailingPreconditioner) {
  const MatrixXd a = MatrixXd::Identity(4, 4);
  Vector x;
  auto multiply = [&](const Vector& v, Vector* out) { *out = a * v; };
  GmresResult result = SolveWithPreconditionedGmres(
      multiply, [](Vector*) { return true; }, Vector::Zero(4), 5, 1e-12, &x);
  EXPECT_TRUE(result.converged);
  EXPECT_EQ(x, Vector::Zero(4));
  result = SolveWithPreconditionedGmres(
      multiply, [](Vector*) { return false; }, Vector::Ones(4), 5, 1e-12, &x);
  EXPECT_FALSE(result.converged);
  EXPECT_EQ(x, Vector::Zero(4));
}

}  // namespace
}  // namespace proxnlp::internal
