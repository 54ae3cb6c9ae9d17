// Tests of the pdAL merit function: its value against the formula, the
// shifted constraints (λ⁺ and the active set), and its x-gradient and
// directional derivative against central differences, on Euclidean
// variables with soft bounds and on a quaternion with the proximal term.

#include "merit_function.h"

#include <cmath>
#include <string>
#include <vector>

#include "ceres/autodiff_cost_function.h"
#include "ceres/manifold.h"
#include "gtest/gtest.h"
#include "minimizer_test_utils.h"
#include "proxnlp/autodiff_function.h"
#include "proxnlp/constraint_set.h"

namespace proxnlp::internal::test {
namespace {

// r = sin(x₀) x₂ + x₁², a curved residual.
struct Curved {
  template <typename T>
  bool operator()(const T* x, T* r) const {
    using std::sin;
    r[0] = sin(x[0]) * x[2] + x[1] * x[1];
    return true;
  }
};

// x₀² + x₁ − 1 = 0.
struct Parabola {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = x[0] * x[0] + x[1] - T(1.0);
    return true;
  }
};

// (x₀ + x₁x₂ − 0.3, x₂² − 4) ≤ 0.
struct TwoInequalities {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = x[0] + x[1] * x[2] - T(0.3);
    c[1] = x[2] * x[2] - T(4.0);
    return true;
  }
};

// ∇_x M (Gradient) against central differences along each tangent axis,
// and ∇M · (dx, dλ) (DirectionalDerivative) along random directions, at the
// iterate, to 1e-6 relative. Differences of step h, Richardson-corrected.
void ExpectDerivativesMatchDifferences(TestProblem* test,
                                       const Subproblem& subproblem,
                                       const Iterate& iterate, double h) {
  const VectorXd& x = iterate.x;
  const VectorXd& lambda = iterate.lambda;
  const int n = test->n();
  const int m = test->m();
  const MeritFunction& merit = test->merit();
  // The analytic values first: evaluating a trial point overwrites the
  // evaluator's values (not its derivatives).
  const VectorXd gradient =
      merit.Gradient(subproblem, iterate.shifted, lambda, x);
  std::vector<VectorXd> dxs, dlambdas;
  std::vector<double> slopes;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    dxs.push_back(RandomVector(n, seed));
    dlambdas.push_back(RandomVector(m, 100 + seed));
    slopes.push_back(merit.DirectionalDerivative(
        subproblem, iterate.shifted, lambda, x, dxs.back(), dlambdas.back()));
  }
  auto slope_along = [&](const VectorXd& dx, const VectorXd& dlambda) {
    return Derivative(
        [&](double t) {
          return test->Merit(subproblem, test->Plus(x, t * dx),
                             lambda + t * dlambda);
        },
        h);
  };
  VectorXd numeric(n);
  for (int i = 0; i < n; ++i) {
    numeric[i] = slope_along(VectorXd::Unit(n, i), VectorXd::Zero(m));
  }
  EXPECT_TRUE(Near(gradient, numeric, 1e-6)) << gradient.transpose();
  for (size_t k = 0; k < dxs.size(); ++k) {
    const double fd = slope_along(dxs[k], dlambdas[k]);
    EXPECT_NEAR(slopes[k], fd, 1e-6 * std::max(1.0, std::abs(fd)))
        << "direction " << k;
  }
}

// Row by row at x = (0.5, 0.2, 0.8), μ = 0.05 and the λ_e below, the
// shifted constraints s = c + μλ_e are: the equality −0.535, the
// inequalities 0.385 (active) and −3.31 (inactive), the soft bound x₁ ≤ 0.1
// 0.21 (active, violated) and x₂ ∈ [−1, 2] 0.795 (inactive). None is near a
// kink of Π_N, so M is smooth around x.
class EuclideanMeritTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ceres::Problem& ceres_problem = test_.ceres_problem();
    ceres_problem.AddResidualBlock(OffsetResidual<3>({1.0, -0.5, 0.3}), nullptr,
                                   x_);
    ceres_problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<Curved, 1, 3>(new Curved), nullptr, x_);
    test_.problem().AddEqualityConstraintBlock(
        new AutoDiffFunction<Parabola, 1, 3>(new Parabola), x_);
    test_.problem().AddInequalityConstraintBlock(
        new AutoDiffFunction<TwoInequalities, 2, 3>(new TwoInequalities), x_);
    ceres_problem.SetParameterUpperBound(x_, 1, 0.1);
    ceres_problem.SetParameterLowerBound(x_, 2, -1.0);
    ceres_problem.SetParameterUpperBound(x_, 2, 2.0);
    test_.Build(/*hard_bounds=*/false);
    ASSERT_EQ(test_.m(), 5);
    subproblem_ = MakeSubproblem(0.05, lambda_e(), test_.State());
  }

  static VectorXd lambda_e() {
    return (VectorXd(5) << 0.3, 0.5, 1.0, 0.2, -0.1).finished();
  }
  static VectorXd lambda() {
    return (VectorXd(5) << -1.0, 2.0, 0.5, 0.7, -0.3).finished();
  }

  double x_[3] = {0.5, 0.2, 0.8};
  TestProblem test_;
  Subproblem subproblem_;
};

TEST_F(EuclideanMeritTest, ShiftGivesTheNormalComponentOverMuAndTheActiveSet) {
  const Iterate iterate = test_.At(subproblem_, test_.State(), lambda());
  const VectorXd& c = test_.evaluator().constraints();
  // c = (0.25 + 0.2 − 1, 0.5 + 0.16 − 0.3, 0.64 − 4, x₁, x₂).
  const VectorXd expected_c =
      (VectorXd(5) << -0.55, 0.36, -3.36, 0.2, 0.8).finished();
  ASSERT_TRUE(Near(c, expected_c, 1e-15));
  const ShiftedConstraints& shifted = iterate.shifted;
  EXPECT_TRUE(Near(
      shifted.shifted,
      (VectorXd(5) << -0.535, 0.385, -3.31, 0.21, 0.795).finished(), 1e-15));
  // Π_N: the equality row whole, the violated inequality and bound rows
  // their excess (the bound's over 0.1), 0 on the others.
  const VectorXd normal =
      (VectorXd(5) << -0.535, 0.385, 0.0, 0.11, 0.0).finished();
  EXPECT_TRUE(Near(shifted.normal, normal, 1e-15));
  EXPECT_TRUE(Near(shifted.lambda_plus, normal / 0.05, 1e-13));
  EXPECT_EQ(shifted.active,
            std::vector<bool>({true, true, false, true, false}));
}

TEST_F(EuclideanMeritTest, DerivativesMatchCentralDifferences) {
  const Iterate iterate = test_.At(subproblem_, test_.State(), lambda());
  ExpectDerivativesMatchDifferences(&test_, subproblem_, iterate, 1e-3);
}

TEST(MeritFunction, ProjectedSlopeHoldsTheCoordinatesTheStepPushesOut) {
  // Hard bounds and x₂ at its lower bound: along Π_box(x + α dx) with dx₂ < 0
  // the coordinate stays, and the one-sided slope of M along that path is
  // the projected one, not the straight one.
  double y[3] = {0.5, 0.2, -1.0};
  TestProblem test;
  test.ceres_problem().AddResidualBlock(OffsetResidual<3>({1.0, -0.5, 0.3}),
                                        nullptr, y);
  test.problem().AddEqualityConstraintBlock(
      new AutoDiffFunction<Parabola, 1, 3>(new Parabola), y);
  test.ceres_problem().SetParameterLowerBound(y, 2, -1.0);
  test.Build(/*hard_bounds=*/true);
  const VectorXd x = test.State();
  const Subproblem subproblem =
      MakeSubproblem(0.05, VectorXd::Zero(test.m()), x);
  const VectorXd lambda = (VectorXd(2) << 0.4, 0.0).finished();
  const Iterate iterate = test.At(subproblem, x, lambda);
  const VectorXd dx = (VectorXd(3) << 0.3, -0.2, -0.5).finished();
  const VectorXd dlambda = (VectorXd(2) << 1.0, 0.0).finished();
  const double projected = test.merit().ProjectedDirectionalDerivative(
      subproblem, iterate.shifted, lambda, x, dx, dlambda);
  const double straight = test.merit().DirectionalDerivative(
      subproblem, iterate.shifted, lambda, x, dx, dlambda);
  auto phi = [&](double alpha) {
    VectorXd trial = test.Plus(x, alpha * dx);
    test.bounds().Project(&trial);
    return test.Merit(subproblem, trial, lambda + alpha * dlambda);
  };
  // Forward differences with one Richardson step: error O(h²).
  const double h = 1e-5;
  const double phi0 = phi(0.0);
  const double numeric =
      2.0 * (phi(0.5 * h) - phi0) / (0.5 * h) - (phi(h) - phi0) / h;
  EXPECT_NEAR(projected, numeric, 1e-6 * std::max(1.0, std::abs(numeric)));
  EXPECT_GT(std::abs(straight - projected), 1e-2);
}

// The value from the formula at a point of one variable, by hand.
TEST(MeritFunction, ValueIsTheFormula) {
  double x = 1.5;
  TestProblem test;
  test.ceres_problem().AddResidualBlock(OffsetResidual<1>({2.0}), nullptr, &x);
  // c = (x − 1 = 0, x − 0.5 ≤ 0, x − 3 ≤ 0).
  test.problem().AddEqualityConstraintBlock(AffineFunction<1, 1>({1.0}, {1.0}),
                                            &x);
  test.problem().AddInequalityConstraintBlock(
      AffineFunction<2, 1>({1.0, 1.0}, {0.5, 3.0}), &x);
  test.Build(/*hard_bounds=*/false, /*rho=*/2.0);
  const VectorXd state = test.State();
  const VectorXd lambda_e = (VectorXd(3) << 0.3, -2.0, 0.5).finished();
  const VectorXd lambda = (VectorXd(3) << 1.0, 2.0, 0.7).finished();
  const VectorXd x_e = VectorXd::Constant(1, 1.0);
  const Subproblem subproblem = MakeSubproblem(0.1, lambda_e, x_e);
  // F = ½(1.5 − 2)² = 0.125; c = (0.5, 1, −1.5); s = c + 0.1 λ_e =
  // (0.53, 0.8, −1.45); Π_N(s) = (0.53, 0.8, 0); Π_N(s) − μλ = (0.43, 0.6,
  // −0.07); ρ/2 (x − x_e)² = 0.25.
  const double expected = 0.125 + (0.53 * 0.53 + 0.8 * 0.8) / 0.2 +
                          (0.43 * 0.43 + 0.6 * 0.6 + 0.07 * 0.07) / 0.2 + 0.25;
  EXPECT_NEAR(test.Merit(subproblem, state, lambda), expected, 1e-14);
  EXPECT_NEAR(expected, 7.7285, 1e-12);
  // Without the proximal centre's offset the last term goes.
  const Subproblem centred = MakeSubproblem(0.1, lambda_e, state);
  EXPECT_NEAR(test.Merit(centred, state, lambda), expected - 0.25, 1e-14);
}

// --- A penalty and a cone --------------------------------------------------

// (x₀ − 0.3, x₁² − 0.1), under 0.5‖·‖₁.
struct PenalizedPair {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = x[0] - T(0.3);
    c[1] = x[1] * x[1] - T(0.1);
    return true;
  }
};

// (0.2 + x₀x₁, x₀, 1 − x₁) in the second-order cone ‖(c₁, c₂)‖ ≤ c₀.
struct ConeArguments {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = T(0.2) + x[0] * x[1];
    c[1] = x[0];
    c[2] = T(1.0) - x[1];
    return true;
  }
};

TEST(MeritFunction, DerivativesWithAPenaltyAndACone) {
  double x[2] = {0.6, 0.3};
  TestProblem test;
  test.ceres_problem().AddResidualBlock(OffsetResidual<2>({1.0, -1.0}), nullptr,
                                        x);
  test.problem().AddConstraintBlock(
      new AutoDiffFunction<PenalizedPair, 2, 2>(new PenalizedPair),
      new L1PenaltySet(0.5), x);
  test.problem().AddConstraintBlock(
      new AutoDiffFunction<ConeArguments, 3, 2>(new ConeArguments),
      new SecondOrderConeSet, x);
  test.Build();
  ASSERT_TRUE(test.projector().has_penalties());
  const VectorXd state = test.State();
  const VectorXd lambda_e =
      (VectorXd(5) << 0.2, 0.3, 0.1, -0.2, 0.4).finished();
  const Subproblem subproblem = MakeSubproblem(0.1, lambda_e, state);
  const VectorXd lambda = (VectorXd(5) << 0.4, -0.1, -1.0, 0.5, 0.2).finished();
  const Iterate iterate = test.At(subproblem, state, lambda);
  // The penalty's s = (0.32, 0.02): the first beyond μw = 0.05, where λ⁺ is
  // w and Π_N's derivative 0; the second inside, λ⁺ = s/μ.
  EXPECT_NEAR(iterate.shifted.lambda_plus[0], 0.5, 1e-15);
  EXPECT_NEAR(iterate.shifted.lambda_plus[1], 0.2, 1e-14);
  EXPECT_FALSE(iterate.shifted.active[0]);
  EXPECT_TRUE(iterate.shifted.active[1]);
  // The cone's s = (0.39, 0.58, 0.74) lies outside the cone and its polar,
  // where Π_N's Jacobian P is a dense block, neither 0 nor I.
  ASSERT_EQ(test.projector().dense_blocks().size(), 1u);
  const MatrixXd& p = test.projector().dense_blocks()[0].jacobian;
  EXPECT_GT(p.norm(), 0.1);
  EXPECT_GT((p - MatrixXd::Identity(3, 3)).norm(), 0.1);
  EXPECT_GT(std::abs(p(0, 1)), 0.1);

  // M includes w|prox(s₀)| = 0.5 (0.32 − 0.05).
  double cost = 0.0;
  VectorXd c;
  std::string error;
  ASSERT_TRUE(test.evaluator().EvaluateValues(state.data(), &cost, &c, &error));
  const VectorXd normal = iterate.shifted.normal;
  const double expected = cost + 0.5 * 0.27 + normal.squaredNorm() / 0.2 +
                          (normal - 0.1 * lambda).squaredNorm() / 0.2;
  EXPECT_NEAR(test.merit().Value(subproblem, cost, c, lambda, state), expected,
              1e-14);

  ExpectDerivativesMatchDifferences(&test, subproblem, iterate, 1e-4);
}

// --- A quaternion with the proximal term -------------------------------------

// (R(q) e_z) for an Eigen-ordered unit quaternion (x, y, z, w).
template <typename T>
void RotatedZ(const T* q, T* out) {
  out[0] = T(2.0) * (q[0] * q[2] + q[3] * q[1]);
  out[1] = T(2.0) * (q[1] * q[2] - q[3] * q[0]);
  out[2] = T(1.0) - T(2.0) * (q[0] * q[0] + q[1] * q[1]);
}

// R(q) e_z + p (on its first two axes) − target.
struct RotatedAxis {
  template <typename T>
  bool operator()(const T* q, const T* p, T* r) const {
    RotatedZ(q, r);
    r[0] += p[0] - T(0.3);
    r[1] += p[1] + T(0.1);
    r[2] -= T(0.8);
    return true;
  }
};

// (R(q) e_z)_x − 0.2 = 0 and (R(q) e_z)_y + p₀ ≤ 0.
struct AxisConstraints {
  template <typename T>
  bool operator()(const T* q, const T* p, T* c) const {
    T axis[3];
    RotatedZ(q, axis);
    c[0] = axis[0] - T(0.2);
    c[1] = axis[1] + p[0];
    return true;
  }
};
// One of them, as its own block.
template <int kRow>
struct AxisConstraint {
  template <typename T>
  bool operator()(const T* q, const T* p, T* c) const {
    T both[2];
    AxisConstraints()(q, p, both);
    c[0] = both[kRow];
    return true;
  }
};

TEST(MeritFunction, DerivativesOnAQuaternionWithTheProximalTerm) {
  // Unit quaternions some way from each other, so that ⊖ is far from
  // linear between x and x_e.
  double q[4] = {0.3, -0.2, 0.4, 0.0};
  q[3] = std::sqrt(1.0 - 0.09 - 0.04 - 0.16);
  double p[2] = {0.9, -0.3};
  TestProblem test;
  test.ceres_problem().AddResidualBlock(
      new ceres::AutoDiffCostFunction<RotatedAxis, 3, 4, 2>(new RotatedAxis),
      nullptr, q, p);
  test.ceres_problem().SetManifold(q, new ceres::EigenQuaternionManifold);
  test.problem().AddEqualityConstraintBlock(
      new AutoDiffFunction<AxisConstraint<0>, 1, 4, 2>(new AxisConstraint<0>),
      q, p);
  test.problem().AddInequalityConstraintBlock(
      new AutoDiffFunction<AxisConstraint<1>, 1, 4, 2>(new AxisConstraint<1>),
      q, p);
  test.Build(/*hard_bounds=*/false, /*rho=*/0.7);
  ASSERT_EQ(test.n(), 5);
  const VectorXd x = test.State();
  // x_e = x ⊞ (0.5, −0.4, 0.3, 0.2, 0.1): ‖x ⊖ x_e‖ is not small.
  const VectorXd x_e =
      test.Plus(x, (VectorXd(5) << 0.5, -0.4, 0.3, 0.2, 0.1).finished());
  const Subproblem subproblem =
      MakeSubproblem(0.1, (VectorXd(2) << 0.2, 0.3).finished(), x_e);
  const VectorXd lambda = (VectorXd(2) << -0.5, 1.5).finished();
  const Iterate iterate = test.At(subproblem, x, lambda);
  // s = (R e_z)_y + p₀ + μλ_e ≈ 0.26 > 0: the inequality is active too.
  ASSERT_EQ(iterate.shifted.active, std::vector<bool>({true, true}));

  ExpectDerivativesMatchDifferences(&test, subproblem, iterate, 1e-3);
}

}  // namespace
}  // namespace proxnlp::internal::test
