// The CHOLMOD wrapper against dense Cholesky references, on a pattern
// sparse enough for a simplicial factor and one dense enough for a
// supernodal one.
#include "cholmod_cholesky.h"

#include <random>
#include <set>
#include <vector>

#include "Eigen/Dense"
#include "gtest/gtest.h"

namespace proxnlp::internal {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// Large enough for CHOLMOD to choose a supernodal factor for the dense
// pattern.
constexpr int kN = 120;

// A symmetric matrix with a random pattern (diagonal always stored), its
// lower triangle in CSC form, and the wrapper analysed for that pattern.
class CholmodCholeskyTest : public ::testing::TestWithParam<double> {
 protected:
  void SetUpPattern(int n, double density, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    pattern_ = MatrixXd::Zero(n, n);
    column_starts_.assign(1, 0);
    rows_.clear();
    for (int j = 0; j < n; ++j) {
      for (int i = j; i < n; ++i) {
        if (i == j || uniform(rng) < density) {
          pattern_(i, j) = 1.0;
          rows_.push_back(i);
        }
      }
      column_starts_.push_back(static_cast<int>(rows_.size()));
    }
    ASSERT_TRUE(cholmod_.Analyze(n, column_starts_, rows_, &positions_));
  }

  // Writes the lower triangle of the symmetric `s` (on the pattern).
  void SetValues(const MatrixXd& s) {
    double* values = cholmod_.values();
    int k = 0;
    for (int j = 0; j < s.cols(); ++j) {
      for (int p = column_starts_[j]; p < column_starts_[j + 1]; ++p, ++k) {
        values[positions_[k]] = s(rows_[p], j);
      }
    }
  }

  // A positive definite matrix on the pattern: random symmetric values,
  // diagonally dominant.
  MatrixXd DefiniteOnPattern(unsigned seed) const {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    const int n = static_cast<int>(pattern_.rows());
    MatrixXd s = MatrixXd::Zero(n, n);
    for (int j = 0; j < n; ++j) {
      for (int i = j + 1; i < n; ++i) {
        if (pattern_(i, j) != 0.0) s(i, j) = s(j, i) = uniform(rng);
      }
    }
    for (int j = 0; j < n; ++j) s(j, j) = s.col(j).cwiseAbs().sum() + 0.5;
    return s;
  }

  VectorXd Solve(VectorXd b) {
    EXPECT_TRUE(cholmod_.SolveInPlace(&b));
    return b;
  }

  MatrixXd pattern_;
  std::vector<int> column_starts_;
  std::vector<int> rows_;
  std::vector<int> positions_;
  CholmodCholesky cholmod_;
};

TEST_P(CholmodCholeskyTest, EveryEntryHasItsOwnPosition) {
  SetUpPattern(kN, GetParam(), 1);
  const std::set<int> distinct(positions_.begin(), positions_.end());
  EXPECT_EQ(distinct.size(), rows_.size());
  EXPECT_GE(*distinct.begin(), 0);
  EXPECT_LT(*distinct.rbegin(), static_cast<int>(rows_.size()));
}

TEST_P(CholmodCholeskyTest, SolvesTheShiftedMatrix) {
  SetUpPattern(kN, GetParam(), 2);
  const MatrixXd s = DefiniteOnPattern(3);
  SetValues(s);
  const VectorXd b = VectorXd::LinSpaced(kN, -1.0, 2.0);
  for (double delta : {0.0, 0.75}) {
    SCOPED_TRACE(delta);
    ASSERT_EQ(cholmod_.Factorize(delta, 1e-13),
              CholmodCholesky::Factorization::kPositiveDefinite);
    const MatrixXd shifted = s + delta * MatrixXd::Identity(kN, kN);
    const VectorXd expected = shifted.llt().solve(b);
    EXPECT_LE((Solve(b) - expected).lpNorm<Eigen::Infinity>(),
              1e-12 * expected.lpNorm<Eigen::Infinity>());
  }
  // New values in the same pattern.
  const MatrixXd other = DefiniteOnPattern(4);
  SetValues(other);
  ASSERT_EQ(cholmod_.Factorize(0.0, 1e-13),
            CholmodCholesky::Factorization::kPositiveDefinite);
  const VectorXd expected = other.llt().solve(b);
  EXPECT_LE((Solve(b) - expected).lpNorm<Eigen::Infinity>(),
            1e-12 * expected.lpNorm<Eigen::Infinity>());
}

// S − 2·λ_max(S)·I is negative definite; a shift past the smallest
// eigenvalue's deficit makes it definite again.
TEST_P(CholmodCholeskyTest, ReportsAMatrixThatIsNotPositiveDefinite) {
  SetUpPattern(kN, GetParam(), 5);
  MatrixXd s = DefiniteOnPattern(6);
  const double largest =
      Eigen::SelfAdjointEigenSolver<MatrixXd>(s).eigenvalues().maxCoeff();
  s.diagonal().array() -= 2.0 * largest;
  SetValues(s);
  EXPECT_EQ(cholmod_.Factorize(0.0, 1e-13),
            CholmodCholesky::Factorization::kNotPositiveDefinite);
  EXPECT_EQ(cholmod_.Factorize(3.0 * largest, 1e-13),
            CholmodCholesky::Factorization::kPositiveDefinite);
}

INSTANTIATE_TEST_SUITE_P(SparseAndDense, CholmodCholeskyTest,
                         ::testing::Values(0.02, 0.7));

// [[1, 1], [1, 1 + ε]]: the second pivot is ε, cancellation rather than
// curvature, when ε is at most the tolerance times its diagonal entry.
TEST(CholmodCholesky, ReportsANearlySingularMatrix) {
  CholmodCholesky cholmod;
  std::vector<int> positions;
  ASSERT_TRUE(cholmod.Analyze(2, {0, 2, 3}, {0, 1, 1}, &positions));
  const double values[] = {1.0, 1.0, 1.0 + 1e-15};
  for (int k = 0; k < 3; ++k) cholmod.values()[positions[k]] = values[k];
  EXPECT_EQ(cholmod.Factorize(0.0, 1e-13),
            CholmodCholesky::Factorization::kNearlySingular);
  EXPECT_EQ(cholmod.Factorize(1e-6, 1e-13),
            CholmodCholesky::Factorization::kPositiveDefinite);
}

}  // namespace
}  // namespace proxnlp::internal
