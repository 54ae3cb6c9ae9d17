// Tests of the BCL outer loop, driven by hand: each outcome of Update with
// the μ, η, ω, λ_e and x_e it leaves, the progress measure, the tolerance
// floors, and the multiplier iteration on min x² + y² s.t. x + y = 1
// (λ* = −1) with the exact subproblem minimiser.

#include "bcl_outer_loop.h"

#include <cmath>
#include <vector>

#include "gtest/gtest.h"
#include "minimizer_test_utils.h"

namespace proxnlp::internal::test {
namespace {

using Outcome = BclOuterLoop::Outcome;

// F = x² + y².
struct SumOfSquares {
  template <typename T>
  bool operator()(const T* x, T* f) const {
    f[0] = x[0] * x[0] + x[1] * x[1];
    return true;
  }
};

// min x² + y² s.t. x + y − 1 = 0, or (`inequality`) x + y − 1 ≤ 0.
class BclOuterLoopTest : public ::testing::Test {
 protected:
  void Build(bool inequality = false) {
    test_.problem().AddObjectiveTerm(
        new AutoDiffFunction<SumOfSquares, 1, 2>(new SumOfSquares), x_);
    ceres::CostFunction* line = AffineFunction<1, 2>({1.0, 1.0}, {1.0});
    if (inequality) {
      test_.problem().AddInequalityConstraintBlock(line, x_);
    } else {
      test_.problem().AddEqualityConstraintBlock(line, x_);
    }
    test_.Build();
  }
  static VectorXd V(double value) { return VectorXd::Constant(1, value); }
  // The defaults with μ₀ = 0.1 and the floors of η and ω.
  static OuterLoopOptions Options(double primal_tolerance,
                                  double scaled_dual_tolerance) {
    OuterLoopOptions options;
    options.mu_init = 0.1;
    options.primal_tolerance = primal_tolerance;
    options.scaled_dual_tolerance = scaled_dual_tolerance;
    return options;
  }
  static VectorXd X(double value) { return VectorXd::Constant(2, value); }

  double x_[2] = {0.0, 0.0};
  TestProblem test_;
};

// μ, η, ω and the subproblem's λ_e and x_e (all coordinates equal).
void ExpectState(const BclOuterLoop& outer, double mu, double eta, double omega,
                 double lambda_e, double x_e) {
  EXPECT_DOUBLE_EQ(outer.mu(), mu);
  EXPECT_DOUBLE_EQ(outer.eta(), eta);
  EXPECT_DOUBLE_EQ(outer.omega(), omega);
  EXPECT_EQ(outer.subproblem().lambda_e, VectorXd::Constant(1, lambda_e));
  EXPECT_EQ(outer.subproblem().x_e, VectorXd::Constant(2, x_e));
}

TEST_F(BclOuterLoopTest, OutcomesAndWhatEachLeaves) {
  Build();
  OuterLoopOptions options;
  options.mu_init = 0.1;
  options.mu_min = 1e-6;
  options.mu_update_factor = 0.01;
  options.mu_success_factor = 0.03;
  options.mu_keep_progress_ratio = 0.25;
  options.eta_init = 0.01;
  options.omega_init = 10.0;
  options.eta_exponent = 0.9;
  options.omega_exponent = 1.0;
  options.primal_tolerance = 1e-12;
  options.scaled_dual_tolerance = 1e-12;
  BclOuterLoop outer(options, V(0.0), X(0.0));
  const ConstraintProjector& projector = test_.projector();
  // η = eta_init μ^0.1, ω = omega_init μ.
  double eta = 0.01 * std::pow(0.1, 0.1);
  ExpectState(outer, 0.1, eta, 1.0, 0.0, 0.0);

  // The equality's progress measure is |c|. 0.005 ≤ η: accepted; η and ω
  // tighten with the old μ, then μ shrinks by mu_success_factor.
  EXPECT_EQ(outer.Update(projector, V(0.005), V(-0.7), X(0.1)),
            Outcome::kAccepted);
  eta *= std::pow(0.1, 0.9);
  ExpectState(outer, 0.003, eta, 0.1, -0.7, 0.1);

  // 0.5 > η, and more than a quarter of the last 0.005: μ shrinks by
  // mu_update_factor, η and ω are reset for it, λ_e and x_e are kept.
  EXPECT_EQ(outer.Update(projector, V(0.5), V(-0.8), X(0.2)),
            Outcome::kPenaltyIncreased);
  eta = 0.01 * std::pow(3e-5, 0.1);
  ExpectState(outer, 3e-5, eta, 3e-4, -0.7, 0.1);

  // 0.1 > η ≈ 0.0035 but ≤ 0.25 × 0.5: the multipliers are updated, μ and
  // the tolerances kept.
  EXPECT_EQ(outer.Update(projector, V(0.1), V(-0.9), X(0.3)),
            Outcome::kMultipliersUpdated);
  ExpectState(outer, 3e-5, eta, 3e-4, -0.9, 0.3);

  // No fast progress again: μ = max(3e-7, mu_min) reaches the floor.
  EXPECT_FALSE(outer.at_mu_min());
  EXPECT_EQ(outer.Update(projector, V(0.09), V(-1.0), X(0.4)),
            Outcome::kPenaltyIncreased);
  EXPECT_TRUE(outer.at_mu_min());
  eta = 0.01 * std::pow(1e-6, 0.1);
  ExpectState(outer, 1e-6, eta, 1e-5, -0.9, 0.3);

  // At the floor the multipliers are updated once, μ and the tolerances
  // kept; then nothing changes until a success.
  EXPECT_EQ(outer.Update(projector, V(0.08), V(-1.1), X(0.5)),
            Outcome::kMultipliersUpdatedAtPenaltyFloor);
  ExpectState(outer, 1e-6, eta, 1e-5, -1.1, 0.5);
  EXPECT_EQ(outer.Update(projector, V(0.07), V(-1.15), X(0.55)),
            Outcome::kAtPenaltyFloor);
  ExpectState(outer, 1e-6, eta, 1e-5, -1.1, 0.5);

  // A success there keeps μ at the floor.
  EXPECT_EQ(outer.Update(projector, V(0.001), V(-1.2), X(0.6)),
            Outcome::kAccepted);
  EXPECT_DOUBLE_EQ(outer.mu(), 1e-6);
  EXPECT_EQ(outer.subproblem().lambda_e, V(-1.2));
  EXPECT_EQ(outer.num_outer_iterations(), 7);
}

TEST_F(BclOuterLoopTest, ToleranceFloors) {
  Build();
  OuterLoopOptions options = Options(1e-3, 1e-2);
  BclOuterLoop outer(options, V(0.0), X(0.0));
  ASSERT_EQ(outer.Update(test_.projector(), V(0.0), V(0.0), X(0.0)),
            Outcome::kAccepted);
  ASSERT_EQ(outer.Update(test_.projector(), V(0.0), V(0.0), X(0.0)),
            Outcome::kAccepted);
  // η: 0.1^0.1 → ×0.1^0.9 → ×0.003^0.9 ≈ 5.3e-4, floored; ω: 1 → 0.1 →
  // 3e-4, floored.
  EXPECT_DOUBLE_EQ(outer.eta(), 1e-3);
  EXPECT_DOUBLE_EQ(outer.omega(), 1e-2);
  // The first subproblem's tolerances are floored too.
  options.mu_init = 1e-12;
  EXPECT_DOUBLE_EQ(BclOuterLoop(options, V(0.0), X(0.0)).omega(), 1e-2);
}

TEST_F(BclOuterLoopTest, ProgressMeasuresComplementarityOfTheEstimate) {
  // x + y − 1 = −1 ≤ 0 holds strictly: with the estimate 0 there is nothing
  // to improve, but an estimate of 200 (μ = 0.01) claims the constraint is
  // active, and ‖c − Π_C(c + μλ)‖∞ = |−1 − 0| = 1 is more than η ≈ 0.63.
  Build(/*inequality=*/true);
  OuterLoopOptions options;
  options.mu_keep_progress_ratio = 0.0;  // classic BCL: a failure shrinks μ
  BclOuterLoop outer(options, V(0.0), X(0.0));
  EXPECT_EQ(outer.Update(test_.projector(), V(-1.0), V(200.0), X(0.0)),
            Outcome::kPenaltyIncreased);
  BclOuterLoop other(options, V(0.0), X(0.0));
  EXPECT_EQ(other.Update(test_.projector(), V(-1.0), V(0.0), X(0.0)),
            Outcome::kAccepted);
}

TEST_F(BclOuterLoopTest, MultiplierIterationConvergesToTheKnownMultiplier) {
  Build();
  BclOuterLoop outer(Options(1e-14, 1e-14), V(0.0), X(0.0));
  double error = 1.0;  // |λ_e − λ*| with λ_e = 0
  for (int k = 0; k < 4; ++k) {
    SCOPED_TRACE("outer iteration " + std::to_string(k));
    const double mu = outer.mu();
    const double lambda_e = outer.subproblem().lambda_e[0];
    // The subproblem's minimiser: x = y = t with 2t + (2t − 1 + μλ_e)/μ = 0.
    const double t = (1.0 - mu * lambda_e) / (2.0 * (1.0 + mu));
    const Iterate iterate = test_.At(outer.subproblem(), X(t), V(0.0));
    const VectorXd& plus = iterate.shifted.lambda_plus;
    // It is one: ∇F + Jᵀλ⁺ = 0.
    ASSERT_LT(test_.merit()
                  .LagrangianGradient(outer.subproblem(), plus, iterate.x)
                  .lpNorm<Eigen::Infinity>(),
              1e-10);
    ASSERT_EQ(outer.Update(test_.projector(), test_.evaluator().constraints(),
                           plus, iterate.x),
              Outcome::kAccepted);
    const double next_error = std::abs(outer.subproblem().lambda_e[0] + 1.0);
    // λ⁺ + 1 = μ(λ_e + 1)/(1 + μ): linear at rate μ, and μ shrinks (up to
    // the rounding error of c, amplified by 1/μ).
    EXPECT_NEAR(next_error, mu * error / (1.0 + mu), 1e-15 / mu);
    error = next_error;
  }
  // 1 → 0.09 → 2.7e-4 → 2.4e-8 → 6.6e-14, plus rounding.
  EXPECT_LT(error, 1e-10);
  EXPECT_NEAR(outer.subproblem().x_e[0], 0.5, 1e-10);
}

}  // namespace
}  // namespace proxnlp::internal::test
