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

}  // namespace
}  // namespace proxnlp::internal
