// The inertia read from LDLᵀ pivots: which pivots count as zero, against
// which scale.
#include "pivot_inertia.h"

#include <cmath>
#include <string>

#include "Eigen/Dense"
#include "gtest/gtest.h"
#include "kkt_solver.h"

namespace proxnlp::internal {
namespace {

constexpr double kTolerance = 1e-13;

// n = 2, m = 1: H = [[4, 0.5], [0.5, 1]] (lower triangle stored), J = [j, 0].
class PivotInertiaTest : public ::testing::Test {
 protected:
  void Prepare(double j_entry, double mask) {
    Eigen::MatrixXd h(2, 2);
    h << 4.0, 0.0,  //
        0.5, 1.0;
    Eigen::MatrixXd j(1, 2);
    j << j_entry, 0.0;
    hessian_ = h.sparseView();
    jacobian_ = j.sparseView();
    inertia_.PrepareScales(hessian_, jacobian_, Vector::Constant(1, mask));
  }
  bool Wanted(double d0, double d1, double d2, double delta, double mu) {
    rejection_.clear();
    return inertia_.HasWantedInertia(delta, mu, Eigen::Vector3d(d0, d1, d2),
                                     kTolerance, &rejection_);
  }

  SparseMatrix hessian_;
  SparseMatrix jacobian_;
  PivotInertia inertia_{2, 1};
  std::string rejection_;
};

TEST_F(PivotInertiaTest, ReadsTheDiagonalOfH) {
  Prepare(2.0, 1.0);
  EXPECT_EQ(inertia_.hessian_diagonal(), Eigen::Vector2d(4.0, 1.0));
}

TEST_F(PivotInertiaTest, SignsOfThePivotsAreTheInertia) {
  Prepare(2.0, 1.0);
  EXPECT_TRUE(Wanted(4.0, 0.9, -0.1, 0.0, 0.1));
  EXPECT_FALSE(Wanted(4.0, -0.9, -0.1, 0.0, 0.1));
  EXPECT_EQ(rejection_, "inertia (+, -, 0) = (1, 2, 0), need (2, 1, 0)");
}

// Row 0's scale is max(|J_00| = 2, |H_00| = 4): a pivot of 1e-14 there is
// rounding error, while 1e-12 in row 1 (scale 1) is not, however large the
// other pivots are.
TEST_F(PivotInertiaTest, APivotIsZeroRelativeToItsOwnRow) {
  Prepare(2.0, 1.0);
  EXPECT_FALSE(Wanted(1e-14, 1.0, -0.1, 0.0, 0.1));
  EXPECT_EQ(rejection_, "inertia (+, -, 0) = (1, 1, 1), need (2, 1, 0)");
  EXPECT_TRUE(Wanted(1e10, 1e-12, -0.1, 0.0, 0.1));
}

TEST_F(PivotInertiaTest, NotANumberCountsAsZero) {
  Prepare(2.0, 1.0);
  EXPECT_FALSE(Wanted(std::nan(""), 1.0, -0.1, 0.0, 0.1));
  EXPECT_EQ(rejection_, "inertia (+, -, 0) = (1, 1, 1), need (2, 1, 0)");
}

// A constraint pivot is measured against μ, not against its row's large
// Jacobian entry.
TEST_F(PivotInertiaTest, AConstraintPivotIsMeasuredAgainstMu) {
  Prepare(1e3, 1.0);
  EXPECT_TRUE(Wanted(1e16, 1.0, -1e-10, 0.0, 1e-10));
  EXPECT_FALSE(Wanted(1e16, 1.0, -1e-24, 0.0, 1e-10));
}

// An inactive row's entries are zero in K(δ), so they scale nothing.
TEST_F(PivotInertiaTest, InactiveRowsDoNotScalePrimalRows) {
  Prepare(1e6, 0.0);
  EXPECT_TRUE(Wanted(1e-12, 1.0, -0.1, 0.0, 0.1));
  Prepare(1e6, 1.0);
  EXPECT_FALSE(Wanted(1e-12, 1.0, -0.1, 0.0, 0.1));
}

// δ is part of the diagonal the pivot is compared with.
TEST_F(PivotInertiaTest, RegularizationEntersTheScale) {
  Prepare(0.0, 1.0);
  EXPECT_TRUE(Wanted(1e-12, 1.0, -0.1, 0.0, 0.1));
  EXPECT_FALSE(Wanted(1e-12, 1.0, -0.1, 1e2, 0.1));
}

// The dense reading gives DENSE_LDLT the scales the sparse one gives: the
// same diagonal, and the same verdicts on pivots at the edge of each row's
// scale, with an inactive row's Jacobian entries left out.
TEST(PivotInertia, DenseScalesAreTheSparseOnes) {
  const int n = 5;
  const int m = 3;
  Eigen::MatrixXd h = Eigen::MatrixXd::Random(n, n);
  h = (h + h.transpose()).eval();
  h(1, 3) = h(3, 1) = 0.0;  // an entry outside the pattern
  Eigen::MatrixXd j = 10.0 * Eigen::MatrixXd::Random(m, n);
  Vector mask(m);
  mask << 1.0, 0.0, 1.0;
  const SparseMatrix hessian =
      Eigen::MatrixXd(h.triangularView<Eigen::Lower>()).sparseView();
  const SparseMatrix jacobian = j.sparseView();
  PivotInertia sparse(n, m);
  sparse.PrepareScales(hessian, jacobian, mask);

  Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(n + m, n + m);
  kkt.topLeftCorner(n, n) = h.triangularView<Eigen::Lower>();
  kkt.bottomLeftCorner(m, n) = mask.asDiagonal() * j;
  kkt.diagonal().tail(m).setConstant(-0.1);
  kkt.topRightCorner(n, m).setConstant(1e9);  // the upper triangle: unread
  PivotInertia dense(n, m);
  dense.PrepareScalesFromDense(kkt);
  EXPECT_EQ(dense.hessian_diagonal(), sparse.hessian_diagonal());

  // Each primal row's largest off-diagonal entry, found by a pivot just
  // above and just below pivot_relative_tolerance times it.
  for (int row = 0; row < n; ++row) {
    double scale = std::abs(h(row, row));
    for (int k = 0; k < n; ++k) {
      if (k != row) scale = std::max(scale, std::abs(h(row, k)));
    }
    for (int k = 0; k < m; ++k) {
      scale = std::max(scale, mask[k] * std::abs(j(k, row)));
    }
    for (double factor : {0.9, 1.1}) {
      Vector pivots = Vector::Ones(n + m);
      pivots.tail(m).setConstant(-0.1);
      pivots[row] = factor * 1e-3 * scale;
      std::string sparse_rejection;
      std::string dense_rejection;
      const bool sparse_wanted =
          sparse.HasWantedInertia(0.0, 0.1, pivots, 1e-3, &sparse_rejection);
      EXPECT_EQ(sparse_wanted, factor > 1.0) << row;
      EXPECT_EQ(
          dense.HasWantedInertia(0.0, 0.1, pivots, 1e-3, &dense_rejection),
          sparse_wanted)
          << row;
    }
  }
}

}  // namespace
}  // namespace proxnlp::internal
