// Tests of the active-set rounds: a Newton step that crosses an inequality
// inactive at the iterate is re-solved with the row active, and lands where
// the piecewise-quadratic model of the merit has its minimum; without rounds
// the step ignores the row.

#include "active_set_refinement.h"

#include <memory>
#include <string>

#include "gtest/gtest.h"
#include "minimizer_test_utils.h"

namespace proxnlp::internal::test {
namespace {

// min ½‖x − (2, 2)‖² s.t. x₀ + x₁ − 1 ≤ 0, from x = 0 where the row is
// inactive; the solution is (0.5, 0.5) with multiplier 1.5.
class ActiveSetRefinementTest : public ::testing::Test {
 protected:
  void SetUp() override {
    test_.ceres_problem().AddResidualBlock(OffsetResidual<2>({2.0, 2.0}),
                                           nullptr, x_);
    test_.problem().AddInequalityConstraintBlock(
        AffineFunction<1, 2>({1.0, 1.0}, {1.0}), {x_});
    test_.Build();
    kkt_ = MakeKktSolver(test_.evaluator());
    ASSERT_NE(kkt_, nullptr);
    newton_ = std::make_unique<NewtonStep>(
        options_, kkt_.get(), &test_.projector(), &test_.bounds(),
        test_.merit(), test_.evaluator().hessian_diagonal(), test_.m());
    subproblem_ = MakeSubproblem(kMu, VectorXd::Zero(1), test_.State());
    iterate_ = test_.At(subproblem_, test_.State(), VectorXd::Zero(1));
    ASSERT_FALSE(iterate_.shifted.active[0]);
    std::string failure;
    ASSERT_TRUE(newton_->Compute(subproblem_, iterate_,
                                 test_.evaluator().mutable_hessian(), &dx_,
                                 &dlambda_, &step_, &failure))
        << failure;
  }

  static constexpr double kMu = 1e-6;
  double x_[2] = {0.0, 0.0};
  NewtonStepOptions options_;
  TestProblem test_;
  std::unique_ptr<KktSolver> kkt_;
  std::unique_ptr<NewtonStep> newton_;
  Subproblem subproblem_;
  Iterate iterate_;
  VectorXd dx_, dlambda_;
  StepInfo step_;
};

TEST_F(ActiveSetRefinementTest, TheNewtonStepIgnoresTheInactiveRow) {
  EXPECT_TRUE(Near(dx_, (VectorXd(2) << 2.0, 2.0).finished(), 1e-12));
}

TEST_F(ActiveSetRefinementTest, ARoundPutsTheStepOnTheRow) {
  RefineActiveSet(options_, newton_.get(), test_.merit(), subproblem_, iterate_,
                  &dx_, &dlambda_);
  // The model's minimum with the row active: x + dx = (0.5, 0.5) up to
  // O(μ), and λ + dλ the multiplier 1.5.
  EXPECT_TRUE(
      Near(iterate_.x + dx_, (VectorXd(2) << 0.5, 0.5).finished(), 10.0 * kMu));
  EXPECT_NEAR(dlambda_[0], 1.5, 1e-4);
  // Still a descent direction of the merit.
  EXPECT_LT(test_.merit().DirectionalDerivative(subproblem_, iterate_.shifted,
                                                iterate_.lambda, iterate_.x,
                                                dx_, dlambda_),
            0.0);
}

TEST_F(ActiveSetRefinementTest, NoRoundsLeaveTheStep) {
  NewtonStepOptions none = options_;
  none.max_num_active_set_iterations = 0;
  const VectorXd first = dx_;
  RefineActiveSet(none, newton_.get(), test_.merit(), subproblem_, iterate_, &dx_,
                  &dlambda_);
  EXPECT_EQ(dx_, first);
}

}  // namespace
}  // namespace proxnlp::internal::test
