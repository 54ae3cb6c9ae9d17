// Tests of the damped BFGS model: the secant equation after a curvature-
// positive update, positive definiteness under Powell's damping when sᵀy
// < 0, skipped updates, and the lower triangle written into H's pattern.

#include "quasi_newton.h"

#include <vector>

#include "Eigen/Cholesky"
#include "Eigen/SparseCore"
#include "gtest/gtest.h"
#include "minimizer_test_utils.h"

namespace proxnlp::internal::test {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

// The dense lower-triangular pattern of an n × n H, filled with `value`.
SparseMatrix LowerPattern(int n, double value) {
  std::vector<Eigen::Triplet<double>> entries;
  for (int col = 0; col < n; ++col) {
    for (int row = col; row < n; ++row) entries.emplace_back(row, col, value);
  }
  SparseMatrix pattern(n, n);
  pattern.setFromTriplets(entries.begin(), entries.end());
  return pattern;
}

bool IsPositiveDefinite(const MatrixXd& b) {
  return Eigen::LLT<MatrixXd>(b).info() == Eigen::Success;
}

void ExpectWrittenInPattern(const QuasiNewtonModel& model, int n) {
  const SparseMatrix& h = model.hessian();
  EXPECT_EQ(h.nonZeros(), n * (n + 1) / 2);
  for (int col = 0; col < h.outerSize(); ++col) {
    for (SparseMatrix::InnerIterator it(h, col); it; ++it) {
      EXPECT_GE(it.row(), col);
      EXPECT_EQ(it.value(), model.matrix()(it.row(), col));
    }
  }
}

TEST(QuasiNewtonModel, StartsAtTheIdentityInThePattern) {
  const QuasiNewtonModel model(LowerPattern(3, 7.0));
  EXPECT_EQ(model.matrix(), MatrixXd::Identity(3, 3));
  EXPECT_EQ(MatrixXd(model.hessian()), MatrixXd::Identity(3, 3));
  ExpectWrittenInPattern(model, 3);
}

TEST(QuasiNewtonModel, SatisfiesTheSecantEquation) {
  QuasiNewtonModel model(LowerPattern(3, 0.0));
  // Two steps along a quadratic with Hessian Q: y = Q s, sᵀy > 0.
  const MatrixXd q = QuadraticForm::Hessian();
  for (uint64_t seed : {1, 2}) {
    const VectorXd s = RandomVector(3, seed);
    const VectorXd y = q * s;
    ASSERT_GT(s.dot(y), 0.2 * s.dot(model.matrix() * s));  // undamped
    model.Update(s, y);
    EXPECT_TRUE(Near(model.matrix() * s, y, 1e-12));
    EXPECT_TRUE(Near(model.matrix(), model.matrix().transpose(), 1e-15));
    EXPECT_TRUE(IsPositiveDefinite(model.matrix()));
    ExpectWrittenInPattern(model, 3);
  }
}

TEST(QuasiNewtonModel, DampingKeepsItPositiveDefiniteWithNegativeCurvature) {
  QuasiNewtonModel model(LowerPattern(3, 0.0));
  const VectorXd s = (VectorXd(3) << 1.0, -0.5, 0.25).finished();
  const VectorXd y = (VectorXd(3) << -2.0, 0.3, 0.1).finished();
  ASSERT_LT(s.dot(y), 0.0);
  const double sbs = s.squaredNorm();  // B = I
  model.Update(s, y);
  EXPECT_TRUE(Near(model.matrix(), model.matrix().transpose(), 1e-15));
  EXPECT_TRUE(IsPositiveDefinite(model.matrix()));
  // Powell's θ makes sᵀr = 0.2 sᵀBs, and B⁺s = r: the curvature along s
  // drops to a fifth of the old model's, and stays positive.
  EXPECT_NEAR(s.dot(model.matrix() * s), 0.2 * sbs, 1e-12);
  ExpectWrittenInPattern(model, 3);
}

TEST(QuasiNewtonModel, ZeroStepIsSkipped) {
  QuasiNewtonModel model(LowerPattern(2, 0.0));
  model.Update(VectorXd::Zero(2), VectorXd::Ones(2));
  EXPECT_EQ(model.matrix(), MatrixXd::Identity(2, 2));
  EXPECT_EQ(MatrixXd(model.hessian()), MatrixXd::Identity(2, 2));
}

}  // namespace
}  // namespace proxnlp::internal::test
