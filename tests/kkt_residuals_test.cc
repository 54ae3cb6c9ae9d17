// Tests of the KKT residuals and the certificate: zero at a KKT point with
// its multipliers and the right amounts with wrong ones, in the user's units
// under objective and constraint scaling, and the choice between the two
// multiplier estimates (weighted by the tolerances, hard-bound multipliers
// filled in).

#include "kkt_residuals.h"

#include "gtest/gtest.h"
#include "minimizer_test_utils.h"

namespace proxnlp::internal::test {
namespace {

// min ½(x₀ − 2)² + ½(x₁ − 1)² s.t. a(x₀ − 1) ≤ 0 (a > 0), x₁ − 0.5 = 0; or
// with x₀ ≤ 1 as a hard parameter bound instead of the inequality row. At
// x* = (1, 0.5), ∇F = (−1, −0.5) and λ* = (1/a, 0.5), rows in that order
// (the bound's row comes last).
class KktResidualsTest : public ::testing::Test {
 protected:
  void Build(double a = 1.0, bool hard_bound = false) {
    test_.ceres_problem().AddResidualBlock(OffsetResidual<2>({2.0, 1.0}),
                                           nullptr, x_);
    if (hard_bound) {
      test_.ceres_problem().SetParameterUpperBound(x_, 0, 1.0);
    } else {
      test_.problem().AddInequalityConstraintBlock(
          AffineFunction<1, 2>({a, 0.0}, {a}), x_);
    }
    test_.problem().AddEqualityConstraintBlock(
        AffineFunction<1, 2>({0.0, 1.0}, {0.5}), x_);
    test_.Build(hard_bound);
  }
  // Evaluates at (x₀, x₁).
  void At(double x0, double x1) {
    x_[0] = x0;
    x_[1] = x1;
    std::string error;
    ASSERT_TRUE(test_.evaluator().EvaluateDerivatives(
        x_, VectorXd::Zero(test_.m()), &error))
        << error;
  }
  KktResiduals Residuals(const VectorXd& lambda,
                         const NlpScaling& scaling = NlpScaling()) {
    return ComputeKktResiduals(test_.evaluator(), test_.projector(), scaling,
                               test_.evaluator().constraints(), lambda);
  }
  static VectorXd V(double a, double b) { return Eigen::Vector2d(a, b); }

  double x_[2] = {1.0, 0.5};
  TestProblem test_;
};

TEST_F(KktResidualsTest, ZeroAtTheKktPointWithItsMultipliers) {
  Build();
  At(1.0, 0.5);
  const KktResiduals exact = Residuals(V(1.0, 0.5));
  EXPECT_EQ(exact.dual, 0.0);
  EXPECT_EQ(exact.complementarity, 0.0);
}

TEST_F(KktResidualsTest, WrongMultipliersOrPoint) {
  Build();
  At(1.0, 0.5);
  // The inequality's multiplier with the wrong sign: ∇F + Jᵀλ = (−2, 0),
  // and c − Π_C(c + λ) = 0 − (−1).
  KktResiduals r = Residuals(V(-1.0, 0.5));
  EXPECT_DOUBLE_EQ(r.dual, 2.0);
  EXPECT_DOUBLE_EQ(r.complementarity, 1.0);
  // The equality's off by 0.1: only the dual residual sees it.
  r = Residuals(V(1.0, 0.6));
  EXPECT_NEAR(r.dual, 0.1, 1e-15);
  EXPECT_EQ(r.complementarity, 0.0);
  // x₀ = 0.5 leaves the inequality inactive, and λ = 1 there is not
  // complementary: c − Π_C(c + λ) = −0.5 − 0.
  At(0.5, 0.5);
  r = Residuals(V(1.0, 0.5));
  EXPECT_DOUBLE_EQ(r.dual, 0.5);
  EXPECT_DOUBLE_EQ(r.complementarity, 0.5);
}

TEST_F(KktResidualsTest, InTheUsersUnitsUnderScaling) {
  // A steep inequality 1000(x₀ − 1) ≤ 0 (λ* = 0.001) and objective scaling
  // s = 0.1/‖∇F(x*)‖∞ = 0.1: the scaled problem's multipliers are s λ / d
  // with d = 100/1000, and the residuals are reported in the user's units.
  Build(/*a=*/1000.0);
  At(1.0, 0.5);
  NlpScalingOptions options;
  options.objective_max_gradient = 0.1;
  options.constraint_max_gradient = 100.0;
  const NlpScaling scaling = NlpScaling::Compute(
      options, test_.program(), false, test_.evaluator().gradient(),
      test_.evaluator().jacobian());
  ASSERT_DOUBLE_EQ(scaling.objective_scale(), 0.1);
  ASSERT_EQ(scaling.num_scaled_constraints(), 1);
  test_.evaluator().set_objective_scale(scaling.objective_scale());
  test_.evaluator().set_constraint_scales(scaling.constraint_scales());
  At(1.0, 0.5);

  const KktResiduals exact =
      Residuals(scaling.ToScaledMultipliers(V(0.001, 0.5)), scaling);
  EXPECT_NEAR(exact.dual, 0.0, 1e-15);
  EXPECT_NEAR(exact.complementarity, 0.0, 1e-15);
  // The user's wrong multipliers give the unscaled problem's residuals:
  // (−1 − 1, 0) and 0 − Π_C(0 − 0.001).
  const KktResiduals wrong =
      Residuals(scaling.ToScaledMultipliers(V(-0.001, 0.5)), scaling);
  EXPECT_NEAR(wrong.dual, 2.0, 1e-12);
  EXPECT_NEAR(wrong.complementarity, 0.001, 1e-15);
  // The user's multipliers are not the scaled problem's.
  EXPECT_GT(Residuals(V(0.001, 0.5), scaling).dual, 0.5);
}

TEST_F(KktResidualsTest, CertificateTakesTheBetterEstimate) {
  Build();
  At(1.0, 0.5);
  const VectorXd x = test_.State();
  const VectorXd& c = test_.evaluator().constraints();
  auto choose = [&](const VectorXd& plus, const VectorXd& lambda,
                    double primal_tolerance) {
    return ChooseKktCertificate(test_.evaluator(), test_.projector(),
                                NlpScaling(), test_.bounds(), x, c, plus,
                                lambda, primal_tolerance, 1.0);
  };
  const VectorXd exact = V(1.0, 0.5);
  const VectorXd wrong = V(-1.0, 0.5);
  KktCertificate certificate = choose(exact, wrong, 1.0);
  EXPECT_EQ(certificate.multipliers, exact);
  EXPECT_EQ(certificate.residuals.dual, 0.0);
  certificate = choose(wrong, exact, 1.0);
  EXPECT_EQ(certificate.multipliers, exact);
  EXPECT_EQ(certificate.residuals.dual, 0.0);
  EXPECT_EQ(certificate.residuals.complementarity, 0.0);

  // Weighed by the tolerances: (−0.1, 0.5) has dual 1.1 and
  // complementarity 0.1, (1, 2) dual 1.5 and complementarity 0.
  const VectorXd some_complementarity = V(-0.1, 0.5);
  const VectorXd more_dual = V(1.0, 2.0);
  EXPECT_EQ(choose(more_dual, some_complementarity, 1.0).multipliers,
            some_complementarity);
  EXPECT_EQ(choose(more_dual, some_complementarity, 0.01).multipliers,
            more_dual);
  // Ties go to λ⁺: (1, 0.6) and (1, 0.4) are both 0.1 off.
  EXPECT_EQ(choose(V(1.0, 0.6), V(1.0, 0.4), 1.0).multipliers, V(1.0, 0.6));
  EXPECT_EQ(choose(V(1.0, 0.4), V(1.0, 0.6), 1.0).multipliers, V(1.0, 0.4));
}

TEST_F(KktResidualsTest, CertificateFillsTheHardBoundMultipliers) {
  // Rows (equality, bound x₀ ≤ 1). The estimates carry 0 on the bound's
  // row; the certificate reads its multiplier, 1, off ∇F + Jᵀλ.
  Build(1.0, /*hard_bound=*/true);
  At(1.0, 0.5);
  ASSERT_EQ(test_.m(), 2);
  const KktCertificate certificate = ChooseKktCertificate(
      test_.evaluator(), test_.projector(), NlpScaling(), test_.bounds(),
      test_.State(), test_.evaluator().constraints(), V(0.5, 0.0), V(0.4, 0.0),
      1e-6, 1e-6);
  EXPECT_EQ(certificate.multipliers, V(0.5, 1.0));
  EXPECT_EQ(certificate.residuals.dual, 0.0);
  EXPECT_EQ(certificate.residuals.complementarity, 0.0);
}

}  // namespace
}  // namespace proxnlp::internal::test
