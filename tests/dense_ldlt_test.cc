#include "dense_ldlt.h"

#include <random>

#include "Eigen/Cholesky"
#include "Eigen/Core"
#include "gtest/gtest.h"

namespace proxnlp::internal {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

MatrixXd RandomSymmetric(int size, std::mt19937* engine) {
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  MatrixXd a(size, size);
  for (int j = 0; j < size; ++j) {
    for (int i = 0; i < size; ++i) a(i, j) = uniform(*engine);
  }
  return (a + a.transpose()) / 2.0;
}

// [H + δI, Jᵀ; J, −μI] with H indefinite, as DENSE_LDLT factors it.
MatrixXd KktMatrix(int n, int m, double mu, std::mt19937* engine) {
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  MatrixXd k = MatrixXd::Zero(n + m, n + m);
  k.topLeftCorner(n, n) = RandomSymmetric(n, engine);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < m; ++i) k(n + i, j) = uniform(*engine);
  }
  k.topRightCorner(n, m) = k.bottomLeftCorner(m, n).transpose();
  k.bottomRightCorner(m, m).diagonal().setConstant(-mu);
  return k;
}

// The same pivots as Eigen::LDLT (its pivot order, to rounding), and a
// solution as accurate, at every size across the panel boundaries.
void ExpectAsEigen(const MatrixXd& matrix) {
  const int size = static_cast<int>(matrix.rows());
  // Garbage in the upper triangle: only the lower one may be read.
  MatrixXd lower = matrix;
  lower.triangularView<Eigen::StrictlyUpper>().setConstant(1e9);
  DenseLdlt ldlt(size);
  ASSERT_TRUE(ldlt.Factorize(lower)) << size;
  Eigen::LDLT<MatrixXd, Eigen::Lower> eigen(lower);
  ASSERT_EQ(eigen.info(), Eigen::Success);
  const VectorXd eigen_pivots =
      eigen.transpositionsP().transpose() * eigen.vectorD();
  const double scale = matrix.cwiseAbs().maxCoeff();
  for (int i = 0; i < size; ++i) {
    EXPECT_NEAR(ldlt.pivots()[i], eigen_pivots[i],
                1e-9 * (scale + std::abs(eigen_pivots[i])))
        << "size " << size << ", row " << i;
  }
  const VectorXd b = VectorXd::LinSpaced(size, -1.0, 2.0);
  VectorXd x = b;
  ldlt.SolveInPlace(&x);
  const double residual = (matrix * x - b).lpNorm<Eigen::Infinity>();
  const double eigen_residual =
      (matrix * eigen.solve(b) - b).lpNorm<Eigen::Infinity>();
  EXPECT_LE(residual, 10.0 * eigen_residual + 1e-13 * scale) << size;
}

TEST(DenseLdlt, MatchesEigenOnIndefiniteMatrices) {
  std::mt19937 engine(7);
  for (int size = 1; size <= 70; ++size) {
    ExpectAsEigen(RandomSymmetric(size, &engine));
  }
}

TEST(DenseLdlt, MatchesEigenOnKktMatrices) {
  std::mt19937 engine(11);
  for (int n : {1, 4, 9, 50}) {
    for (int m : {0, 1, 6, 10}) {
      for (double mu : {1e-2, 1e-8}) {
        ExpectAsEigen(KktMatrix(n, m, mu, &engine));
      }
    }
  }
}

// Equal diagonal entries: the order on ties decides which row goes first,
// and with it the pivots.
TEST(DenseLdlt, BreaksTiesAsEigen) {
  MatrixXd matrix(5, 5);
  matrix << 2, 1, 0, 0, 1,  //
      1, -2, 1, 0, 0,       //
      0, 1, 2, 1, 0,        //
      0, 0, 1, -2, 1,       //
      1, 0, 0, 1, 2;
  ExpectAsEigen(matrix);
}

TEST(DenseLdlt, ReportsAZeroPivotOverANonZeroColumn) {
  MatrixXd matrix(2, 2);
  matrix << 0, 1, 1, 0;
  DenseLdlt ldlt(2);
  EXPECT_FALSE(ldlt.Factorize(matrix));
  Eigen::LDLT<MatrixXd, Eigen::Lower> eigen(matrix);
  EXPECT_EQ(eigen.info(), Eigen::NumericalIssue);
}

// A zero pivot over a zero column is a zero in D, and the solve gives that
// row zero, as Eigen's does.
TEST(DenseLdlt, KeepsAZeroPivotOverAZeroColumn) {
  MatrixXd matrix = MatrixXd::Zero(3, 3);
  matrix(0, 0) = 4.0;
  matrix(2, 2) = -2.0;
  DenseLdlt ldlt(3);
  ASSERT_TRUE(ldlt.Factorize(matrix));
  EXPECT_EQ(ldlt.pivots()[0], 4.0);
  EXPECT_EQ(ldlt.pivots()[1], 0.0);
  EXPECT_EQ(ldlt.pivots()[2], -2.0);
  VectorXd b(3);
  b << 8.0, 5.0, 1.0;
  ldlt.SolveInPlace(&b);
  EXPECT_EQ(b[0], 2.0);
  EXPECT_EQ(b[1], 0.0);
  EXPECT_EQ(b[2], -0.5);
}

// A second factorisation reads its own matrix only.
TEST(DenseLdlt, RefactorsFromScratch) {
  std::mt19937 engine(3);
  DenseLdlt ldlt(12);
  ASSERT_TRUE(ldlt.Factorize(RandomSymmetric(12, &engine)));
  const MatrixXd matrix = RandomSymmetric(12, &engine);
  ASSERT_TRUE(ldlt.Factorize(matrix));
  const VectorXd b = VectorXd::Ones(12);
  VectorXd x = b;
  ldlt.SolveInPlace(&x);
  EXPECT_LE((matrix * x - b).lpNorm<Eigen::Infinity>(), 1e-10);
}

}  // namespace
}  // namespace proxnlp::internal
