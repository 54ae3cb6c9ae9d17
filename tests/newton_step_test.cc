// Tests of the Newton step on a convex QP with equality constraints: the
// step is the dense solution of the pdAL KKT system, it lands on the
// subproblem's exact solution, and with a hard bound that binds it holds the
// coordinate and solves the reduced system.

#include "newton_step.h"

#include <memory>
#include <string>

#include "Eigen/Dense"
#include "gtest/gtest.h"
#include "minimizer_test_utils.h"

namespace proxnlp::internal::test {
namespace {

class NewtonStepTest : public ::testing::Test {
 protected:
  // The QP, with x₀ ≥ 0.2 as a hard bound when `bounded`.
  void Build(const std::vector<double>& q, bool bounded) {
    AddEqualityQp(q, x_, &test_.problem());
    if (bounded) test_.ceres_problem().SetParameterLowerBound(x_, 0, 0.2);
    test_.Build(/*hard_bounds=*/true);
    kkt_ = MakeKktSolver(test_.evaluator());
    ASSERT_NE(kkt_, nullptr);
    newton_ = std::make_unique<NewtonStep>(
        NewtonStepOptions(), kkt_.get(), &test_.projector(), &test_.bounds(),
        test_.merit(), test_.evaluator().hessian_diagonal(), test_.m());
    VectorXd lambda_e = VectorXd::Zero(test_.m());
    lambda_e.head(2) << 0.2, -0.1;
    lambda_ = VectorXd::Zero(test_.m());
    lambda_.head(2) << 0.5, 0.3;
    subproblem_ = MakeSubproblem(1e-3, lambda_e, test_.State());
    iterate_ = test_.At(subproblem_, test_.State(), lambda_);
  }
  // The dense solution of [Q Aᵀ; A −μI] (dx, dλ) = −(Qx + q + Aᵀλ,
  // μ(λ⁺ − λ)) on the coordinates `first_free`, ... 2 (the others held),
  // the QP's two rows all active: (dx_free, dλ).
  VectorXd DenseStep(const std::vector<double>& q, int first_free) const {
    const int free = 3 - first_free;
    const double mu = subproblem_.mu;
    const VectorXd& x = iterate_.x;
    const VectorXd lambda = lambda_.head(2);
    const VectorXd plus =
        (QpJacobian() * x - Eigen::Map<const VectorXd>(kQpB, 2) +
         mu * subproblem_.lambda_e.head(2)) /
        mu;
    const VectorXd gradient =
        QuadraticForm::Hessian() * x + Eigen::Map<const VectorXd>(q.data(), 3);
    const MatrixXd h = QuadraticForm::Hessian().bottomRightCorner(free, free);
    const MatrixXd a = QpJacobian().rightCols(free);
    MatrixXd kkt(free + 2, free + 2);
    kkt << h, a.transpose(), a, -mu * MatrixXd::Identity(2, 2);
    VectorXd rhs(free + 2);
    rhs << gradient.tail(free) + a.transpose() * lambda, mu * (plus - lambda);
    return kkt.partialPivLu().solve(-rhs);
  }
  void Compute() {
    std::string failure;
    ASSERT_TRUE(newton_->Compute(subproblem_, iterate_,
                                 test_.evaluator().mutable_hessian(), &dx_,
                                 &dlambda_, &step_, &failure))
        << failure;
  }

  double x_[3] = {0.2, -0.4, 0.9};
  TestProblem test_;
  std::unique_ptr<KktSolver> kkt_;
  std::unique_ptr<NewtonStep> newton_;
  VectorXd lambda_;
  Subproblem subproblem_;
  Iterate iterate_;
  VectorXd dx_, dlambda_;
  StepInfo step_;
};

TEST_F(NewtonStepTest, SolvesTheKktSystem) {
  const std::vector<double> q = {-1.0, 2.0, 0.5};
  Build(q, /*bounded=*/false);
  Compute();
  EXPECT_EQ(step_.regularization, 0.0);
  const VectorXd expected = DenseStep(q, 0);
  EXPECT_TRUE(Near(dx_, expected.head(3), 1e-10));
  EXPECT_TRUE(Near(dlambda_, expected.tail(2), 1e-10));

  // The model is exact: (x + dx, λ + dλ) solves the subproblem,
  // ∇F + Aᵀλ = 0 and A x − b + μ(λ_e − λ) = 0.
  const VectorXd x_new = iterate_.x + dx_;
  const VectorXd lambda_new = lambda_ + dlambda_;
  EXPECT_TRUE(Near(QuadraticForm::Hessian() * x_new +
                       Eigen::Map<const VectorXd>(q.data(), 3) +
                       QpJacobian().transpose() * lambda_new,
                   VectorXd::Zero(3), 1e-10));
  EXPECT_TRUE(Near(QpJacobian() * x_new - Eigen::Map<const VectorXd>(kQpB, 2) +
                       subproblem_.mu * (subproblem_.lambda_e - lambda_new),
                   VectorXd::Zero(2), 1e-12));
}

TEST_F(NewtonStepTest, HoldsABindingCoordinateAndSolvesForTheOthers) {
  // x₀ = 0.2 sits on its bound; the merit pushes it below, and so does the
  // step (q₀ = 5).
  const std::vector<double> q = {5.0, 2.0, 0.5};
  Build(q, /*bounded=*/true);
  ASSERT_EQ(test_.m(), 3);
  Compute();
  ASSERT_EQ(test_.bounds().binding(), std::vector<int>({0}));
  EXPECT_EQ(dx_[0], 0.0);
  // The bound's row is inactive with λ⁺ = λ = 0: dλ = 0.
  EXPECT_EQ(dlambda_[2], 0.0);
  const VectorXd expected = DenseStep(q, 1);
  EXPECT_TRUE(Near(dx_.tail(2), expected.head(2), 1e-10));
  EXPECT_TRUE(Near(dlambda_.head(2), expected.tail(2), 1e-10));
}

TEST_F(NewtonStepTest, ReleasesACoordinateTheStepMovesInwards) {
  // A feasible x with x₀ = 0.2 on its bound, λ = λ_e = 0: the merit's
  // gradient (Qx)₀ ≈ 1.23 pushes x₀ out, so the first solve holds it. But
  // the QP's minimiser on {Ax = b} lies along n = (3, −1, −2), nᵀQx = −0.5:
  // the held step's predicted gradient points into the box, and the
  // re-solve frees x₀ and takes the unbound step.
  x_[1] = 1.3 / 3.0;
  x_[2] = 1.1 / 3.0;
  const std::vector<double> q = {0.0, 0.0, 0.0};
  Build(q, /*bounded=*/true);
  subproblem_.lambda_e.setZero();
  lambda_.setZero();
  iterate_ = test_.At(subproblem_, test_.State(), lambda_);
  ASSERT_LT(test_.evaluator().constraints().head(2).lpNorm<Eigen::Infinity>(),
            1e-15);
  test_.bounds().ComputeBindingSet(
      iterate_.x, test_.merit().Gradient(subproblem_, iterate_.shifted, lambda_,
                                         iterate_.x));
  ASSERT_EQ(test_.bounds().binding(), std::vector<int>({0}));
  Compute();
  EXPECT_TRUE(test_.bounds().binding().empty());
  EXPECT_GT(dx_[0], 0.0);
  const VectorXd expected = DenseStep(q, 0);
  EXPECT_TRUE(Near(dx_, expected.head(3), 1e-10));
  EXPECT_TRUE(Near(dlambda_.head(2), expected.tail(2), 1e-10));
}

}  // namespace
}  // namespace proxnlp::internal::test
