// Tests of the Newton system: the working copy of H (Reset copies, the
// diagonal shift touches only the diagonal, the mask of fixed coordinates),
// J with the fixed columns zeroed, and the right-hand sides against the
// formulas of newton_system.h.

#include "newton_system.h"

#include <vector>

#include "Eigen/SparseCore"
#include "gtest/gtest.h"
#include "minimizer_test_utils.h"

namespace proxnlp::internal::test {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

// H's lower triangle with (2, 0) outside the pattern, and J (2 × 3).
class NewtonSystemTest : public ::testing::Test {
 protected:
  void SetUp() override {
    MatrixXd lower(3, 3);
    lower << 4, 0, 0, 1, 5, 0, 0, 2, 6;
    hessian_ = lower.sparseView();
    MatrixXd jacobian(2, 3);
    jacobian << 1, 2, 0, 0, 3, 4;
    jacobian_ = jacobian.sparseView();
    for (int col = 0; col < hessian_.outerSize(); ++col) {
      for (SparseMatrix::InnerIterator it(hessian_, col); it; ++it) {
        if (it.row() == col) {
          diagonal_.push_back(
              static_cast<int>(&it.valueRef() - hessian_.valuePtr()));
        }
      }
    }
    ASSERT_EQ(diagonal_.size(), 3u);
  }

  SparseMatrix hessian_;
  SparseMatrix jacobian_;
  std::vector<int> diagonal_;
};

TEST_F(NewtonSystemTest, AddToDiagonalChangesTheModelsDiagonalInPlace) {
  const MatrixXd original = MatrixXd(hessian_);
  const SparseMatrix saved = hessian_;
  NewtonSystem system(diagonal_);
  system.Reset(&hessian_);
  system.AddToDiagonal(0.5);
  system.AddToDiagonal(0.25);
  EXPECT_EQ(&system.hessian(), &hessian_);
  EXPECT_EQ(MatrixXd(hessian_), original + 0.75 * MatrixXd::Identity(3, 3));
  EXPECT_EQ(hessian_.nonZeros(), saved.nonZeros());
  // RestoreValues starts again from a kept state.
  system.RestoreValues(saved);
  EXPECT_EQ(MatrixXd(system.hessian()), original);
}

TEST_F(NewtonSystemTest, MaskReplacesFixedRowsAndColumnsByTheIdentity) {
  const MatrixXd original_h = MatrixXd(hessian_);
  const MatrixXd original_j = MatrixXd(jacobian_);
  const SparseMatrix saved = hessian_;
  NewtonSystem system(diagonal_);
  system.Reset(&hessian_);
  system.AddToDiagonal(1.0);
  system.Mask({false, true, false}, jacobian_);
  MatrixXd expected_h(3, 3);
  expected_h << 5, 0, 0, 0, 1, 0, 0, 0, 7;
  EXPECT_EQ(MatrixXd(system.hessian()), expected_h);
  MatrixXd expected_j(2, 3);
  expected_j << 1, 0, 0, 0, 0, 4;
  EXPECT_EQ(MatrixXd(system.jacobian(jacobian_)), expected_j);
  // J is masked in a copy; H, the model, in place.
  EXPECT_EQ(MatrixXd(jacobian_), original_j);
  // After RestoreValues the system is unmasked again.
  system.RestoreValues(saved);
  EXPECT_EQ(&system.jacobian(jacobian_), &jacobian_);
  EXPECT_EQ(MatrixXd(system.hessian()), original_h);
}

TEST_F(NewtonSystemTest, MaskWithNothingFixedChangesNothing) {
  const MatrixXd original = MatrixXd(hessian_);
  NewtonSystem system(diagonal_);
  system.Reset(&hessian_);
  system.Mask({false, false, false}, jacobian_);
  EXPECT_EQ(MatrixXd(system.hessian()), original);
  EXPECT_EQ(&system.jacobian(jacobian_), &jacobian_);
}

// x₀ + x₁² − 1 = 0 and (x₀ − 2, x₁ − 0.1) ≤ 0.
struct Constraints {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = x[0] * x[0] + x[1] - T(1.0);
    return true;
  }
};

TEST(ComputeNewtonResiduals, AreTheFormulas) {
  double x[2] = {0.5, 0.4};
  TestProblem test;
  test.ceres_problem().AddResidualBlock(OffsetResidual<2>({1.0, -1.0}), nullptr,
                                        x);
  test.problem().AddEqualityConstraintBlock(
      new AutoDiffFunction<Constraints, 1, 2>(new Constraints), x);
  test.problem().AddInequalityConstraintBlock(
      AffineFunction<2, 2>({1.0, 0.0, 0.0, 1.0}, {2.0, 0.1}), x);
  const double rho = 0.3;
  test.Build(/*hard_bounds=*/false, rho);
  const VectorXd state = test.State();
  const VectorXd x_e = (VectorXd(2) << 0.2, 0.6).finished();
  const Subproblem subproblem =
      MakeSubproblem(0.1, (VectorXd(3) << 0.5, 1.0, -2.0).finished(), x_e);
  const VectorXd lambda = (VectorXd(3) << -1.0, 0.5, 3.0).finished();
  const Iterate iterate = test.At(subproblem, state, lambda);
  // The iterate's own set is (active, inactive, active); the model's here
  // is another, with its own λ⁺ and shift J dx.
  ASSERT_EQ(iterate.shifted.active, std::vector<bool>({true, false, true}));
  const std::vector<bool> active = {true, true, false};
  const VectorXd plus = (VectorXd(3) << 2.0, -3.0, 4.0).finished();
  const VectorXd shift = (VectorXd(3) << 0.01, 0.02, 0.03).finished();
  VectorXd r_x, r_lambda;
  ComputeNewtonResiduals(test.merit(), subproblem, iterate, active, plus, shift,
                         &r_x, &r_lambda);

  // ∇F = x − (1, −1); J = [2x₀ 1; 1 0; 0 1].
  const VectorXd gradient = (VectorXd(2) << -0.5, 1.4).finished();
  MatrixXd jacobian(3, 2);
  jacobian << 1.0, 1.0, 1.0, 0.0, 0.0, 1.0;
  // λ on the active rows, λ⁺ on the inactive one.
  const VectorXd weights = (VectorXd(3) << -1.0, 0.5, 4.0).finished();
  const VectorXd expected_r_x =
      gradient + jacobian.transpose() * weights + rho * (state - x_e);
  EXPECT_TRUE(Near(r_x, expected_r_x, 1e-15));
  // μ(λ⁺ − λ), less the shift on the active rows.
  const VectorXd expected_r_lambda =
      (VectorXd(3) << 0.1 * 3.0 - 0.01, 0.1 * -3.5 - 0.02, 0.1 * 1.0)
          .finished();
  EXPECT_TRUE(Near(r_lambda, expected_r_lambda, 1e-15));
}

}  // namespace
}  // namespace proxnlp::internal::test
