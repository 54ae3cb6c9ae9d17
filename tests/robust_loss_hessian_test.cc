// Tests of the loss curvature under EXACT (src/robust_loss_hessian.h): at
// weight 1 the evaluator's Hessian of a residual block with a Huber, Cauchy
// or Soft-L1 loss must be the Hessian of its cost ½ρ(‖r‖²), by differences
// of the gradient, inside and beyond the loss's knee, for a plain
// CostFunction (affine residual) and a SecondOrderFunction (curved
// residual); at weight 0 it is Ceres's model, and in between the blend; the
// gradient stays Ceres's. The damping raises the weight only on slow, safe
// progress. A Huber regression with outliers and an equality then converges
// superlinearly under EXACT, where Ceres's correction alone (GAUSS_NEWTON)
// is only linear.

#include "robust_loss_hessian.h"

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "Eigen/Eigenvalues"
#include "ceres/autodiff_cost_function.h"
#include "ceres/loss_function.h"
#include "ceres/problem.h"
#include "evaluator.h"
#include "gtest/gtest.h"
#include "minimizer_test_utils.h"
#include "program.h"
#include "proxnlp/autodiff_function.h"
#include "proxnlp/problem.h"
#include "proxnlp/solver.h"
#include "solve_expectations.h"

namespace proxnlp::internal::test {
namespace {

// r(x, z, y), x ∈ R², z ∈ R (held constant), y ∈ R³: affine, so that the
// exact Hessian of ½ρ(‖r‖²) is Jᵀ(ρ′I + 2ρ″rrᵀ)J.
struct Affine {
  template <typename T>
  bool operator()(const T* x, const T* z, const T* y, T* r) const {
    r[0] = 1.5 * x[0] - 0.5 * x[1] + y[0] + 0.3 * z[0] - 0.2;
    r[1] = 0.4 * x[1] + 2.0 * y[1] - y[2] + 0.7;
    r[2] = -x[0] + 0.8 * y[0] + 1.2 * y[2] - z[0] - 0.1;
    return true;
  }
};

// Curved: the exact Hessian also has ρ′ Σ r_k ∇²r_k.
struct Curved {
  template <typename T>
  bool operator()(const T* x, const T* z, const T* y, T* r) const {
    using std::exp;
    using std::sin;
    r[0] = x[0] * y[0] - sin(x[1]) + z[0];
    r[1] = exp(0.3 * y[1]) * x[0] - y[2] * y[2];
    r[2] = x[1] * y[2] + 0.5 * x[0] * x[0] - z[0] * y[0];
    return true;
  }
};

enum class Loss { kHuber, kCauchy, kSoftL1 };

struct Case {
  Loss loss;
  bool beyond_knee;  // ‖r‖ = 2a, else ‖r‖ = a/2 (a: the loss's scale)
  bool second_order;
};

std::string Name(const ::testing::TestParamInfo<Case>& info) {
  const char* loss[] = {"Huber", "Cauchy", "SoftL1"};
  return std::string(loss[static_cast<int>(info.param.loss)]) +
         (info.param.beyond_knee ? "BeyondKnee" : "InsideKnee") +
         (info.param.second_order ? "Curved" : "Affine");
}

class RobustLossHessianTest : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    const Case& c = GetParam();
    ceres::CostFunction* function =
        c.second_order
            ? static_cast<ceres::CostFunction*>(
                  new AutoDiffFunction<Curved, 3, 2, 1, 3>(new Curved))
            : new ceres::AutoDiffCostFunction<Affine, 3, 2, 1, 3>(new Affine);
    // The loss's scale puts ‖r(x0)‖ at 2a or a/2.
    double r[3];
    const double* parameters[3] = {x_, z_, y_};
    ASSERT_TRUE(function->Evaluate(parameters, r, nullptr));
    const double norm = Eigen::Map<const Eigen::Vector3d>(r).norm();
    const double a = c.beyond_knee ? 0.5 * norm : 2.0 * norm;
    ceres::LossFunction* loss = nullptr;
    switch (c.loss) {
      case Loss::kHuber:
        loss = new ceres::HuberLoss(a);
        break;
      case Loss::kCauchy:
        loss = new ceres::CauchyLoss(a);
        break;
      case Loss::kSoftL1:
        loss = new ceres::SoftLOneLoss(a);
        break;
    }
    ceres_problem_.AddResidualBlock(function, loss, x_, z_, y_);
    ceres_problem_.SetParameterBlockConstant(z_);
    problem_ = std::make_unique<Problem>(&ceres_problem_);
    std::string error;
    ASSERT_TRUE(BuildProgram(problem_.get(), &program_, &error)) << error;
    ASSERT_EQ(program_.num_tangent, 5);
    x0_.resize(program_.num_ambient);
    GatherState(program_, x0_.data());
  }

  // Hessian model H of `hessian` at x0, the full symmetric matrix, with the
  // loss curvature at `weight`.
  MatrixXd Hessian(HessianApproximation hessian, double weight = 1.0) {
    EvaluatorOptions options;
    options.hessian_approximation = hessian;
    Evaluator evaluator(program_, options);
    evaluator.set_loss_curvature_weight(weight);
    std::string error;
    EXPECT_TRUE(evaluator.EvaluateDerivatives(x0_.data(), VectorXd(), &error))
        << error;
    return SymmetricFromLower(evaluator.hessian());
  }

  // ∇²(½ρ(‖r‖²)) at x0 by differences of the evaluator's gradient ρ′Jᵀr.
  MatrixXd DifferenceHessian() {
    Evaluator evaluator(program_, EvaluatorOptions());
    const int n = program_.num_tangent;
    MatrixXd hessian(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        hessian(i, j) = Derivative(
            [&](double h) {
              std::vector<double> x = x0_;
              x[j] += h;  // Euclidean: ambient and tangent coordinates agree
              std::string error;
              EXPECT_TRUE(
                  evaluator.EvaluateDerivatives(x.data(), VectorXd(), &error))
                  << error;
              return evaluator.gradient()[i];
            },
            1e-3);
      }
    }
    return hessian;
  }

  double x_[2] = {0.8, -0.6};
  double z_[1] = {0.4};
  double y_[3] = {1.1, -0.3, 0.9};
  ceres::Problem ceres_problem_;
  std::unique_ptr<Problem> problem_;
  Program program_;
  std::vector<double> x0_;
};

TEST_P(RobustLossHessianTest, ExactHessianIsTheCostsHessian) {
  const MatrixXd expected = DifferenceHessian();
  const MatrixXd exact = Hessian(HessianApproximation::EXACT);
  EXPECT_TRUE(Near(exact, expected, 1e-8));

  // Ceres's correction (GAUSS_NEWTON) drops ρ″ < 0: everywhere for Cauchy
  // and Soft-L1, beyond the knee for Huber, where it then misses the
  // Hessian by a large fraction; inside Huber's knee ρ″ = 0 and an affine
  // residual's EXACT Hessian is the Gauss–Newton one, bit for bit.
  const MatrixXd gauss_newton = Hessian(HessianApproximation::GAUSS_NEWTON);
  const double scale = expected.cwiseAbs().maxCoeff();
  const Case& c = GetParam();
  if (c.loss == Loss::kHuber && !c.beyond_knee) {
    if (!c.second_order) EXPECT_EQ(exact, gauss_newton);
  } else if (c.beyond_knee) {
    EXPECT_GT((gauss_newton - expected).cwiseAbs().maxCoeff(), 0.1 * scale);
  } else {
    EXPECT_GT((gauss_newton - expected).cwiseAbs().maxCoeff(), 1e-3 * scale);
  }
  // Beyond Cauchy's knee the cost decreases in curvature along r (ρ′ + 2ρ″s
  // < 0): the exact Hessian of an affine residual is indefinite, which the
  // inertia correction handles.
  if (c.loss == Loss::kCauchy && c.beyond_knee && !c.second_order) {
    EXPECT_LT(Eigen::SelfAdjointEigenSolver<MatrixXd>(exact).eigenvalues()[0],
              -1e-3 * scale);
  }
}

TEST_P(RobustLossHessianTest, WeightBlendsCeresesModelAndTheExactHessian) {
  // Weight 0 is Ceres's correction, bit for bit the GAUSS_NEWTON model;
  // other weights lie on the segment to the exact Hessian.
  const MatrixXd gauss_newton = Hessian(HessianApproximation::GAUSS_NEWTON);
  const MatrixXd exact = Hessian(HessianApproximation::EXACT, 1.0);
  const MatrixXd at_zero = Hessian(HessianApproximation::EXACT, 0.0);
  const MatrixXd at_03 = Hessian(HessianApproximation::EXACT, 0.3);
  if (!GetParam().second_order) EXPECT_EQ(at_zero, gauss_newton);
  EXPECT_TRUE(Near(at_03, at_zero + 0.3 * (exact - at_zero), 1e-14));
  // GAUSS_NEWTON ignores the weight.
  EXPECT_EQ(Hessian(HessianApproximation::GAUSS_NEWTON, 1.0),
            Hessian(HessianApproximation::GAUSS_NEWTON, 0.0));
}

TEST_P(RobustLossHessianTest, GradientIsCeressInBothModes) {
  std::vector<double> gradient;
  double cost = 0.0;
  ceres::Problem::EvaluateOptions ceres_options;
  ceres_options.parameter_blocks = {x_, y_};
  ASSERT_TRUE(ceres_problem_.Evaluate(ceres_options, &cost, nullptr, &gradient,
                                      nullptr));
  for (const HessianApproximation hessian :
       {HessianApproximation::EXACT, HessianApproximation::GAUSS_NEWTON}) {
    EvaluatorOptions options;
    options.hessian_approximation = hessian;
    Evaluator evaluator(program_, options);
    std::string error;
    ASSERT_TRUE(evaluator.EvaluateDerivatives(x0_.data(), VectorXd(), &error));
    EXPECT_NEAR(evaluator.cost(), cost, 1e-14 * cost);
    EXPECT_TRUE(Near(evaluator.gradient(),
                     Eigen::Map<const VectorXd>(gradient.data(), 5), 1e-14));
  }
}

INSTANTIATE_TEST_SUITE_P(
    LossesAndRegions, RobustLossHessianTest,
    ::testing::Values(
        Case{Loss::kHuber, true, false}, Case{Loss::kHuber, false, false},
        Case{Loss::kCauchy, true, false}, Case{Loss::kCauchy, false, false},
        Case{Loss::kSoftL1, true, false}, Case{Loss::kSoftL1, false, false},
        Case{Loss::kHuber, true, true}, Case{Loss::kHuber, false, true},
        Case{Loss::kCauchy, true, true}, Case{Loss::kCauchy, false, true},
        Case{Loss::kSoftL1, true, true}, Case{Loss::kSoftL1, false, true}),
    Name);

// --- The damping
// -----------------------------------------------------------------

TEST(LossCurvatureDamping, RaisesTheWeightOnlyOnSlowSafeProgress) {
  using Damping = LossCurvatureDamping;
  Damping damping;
  EXPECT_EQ(damping.weight(), 0.0);  // Ceres's model at the start
  // Fast progress (F down by 10 %) keeps Ceres's model.
  damping.Update(1.0, 5.0, 10.0, 100.0);
  EXPECT_EQ(damping.weight(), 0.0);
  // Slow, safe progress (full steps, merit down, F down by less than
  // kSlowProgress): the weight goes to 1 geometrically.
  const double slow = 0.5 * Damping::kSlowProgress * 100.0;
  for (int k = 1; k <= 10; ++k) {
    damping.Update(1.0, 1e-3, slow, 100.0);
    EXPECT_NEAR(damping.weight(), 1.0 - std::pow(Damping::kDecrease, k), 1e-15);
  }
  EXPECT_GT(damping.weight(), 0.99999);
  // A shortened step, or a full one that raised or kept the merit, takes
  // the damping θ = 1 − weight up, to 1 (Ceres's model) at most.
  const double theta = 1.0 - damping.weight();
  damping.Update(0.5, 1e-3, slow, 100.0);
  EXPECT_NEAR(1.0 - damping.weight(), Damping::kIncrease * theta, 1e-15);
  damping.Update(1.0, -1e-3, slow, 100.0);
  damping.Update(1.0, 0.0, slow, 100.0);
  EXPECT_NEAR(1.0 - damping.weight(), std::pow(Damping::kIncrease, 3) * theta,
              1e-13);
  for (int k = 0; k < 10; ++k) damping.Update(0.9, 1.0, 1.0, 100.0);
  EXPECT_EQ(damping.weight(), 0.0);
}

// --- A solve
// -------------------------------------------------------------------

// Line fit y = a t + b, 1 residual per sample.
struct LineResidual {
  LineResidual(double t, double y) : t(t), y(y) {}
  template <typename T>
  bool operator()(const T* ab, T* r) const {
    r[0] = ab[0] * T(t) + ab[1] - T(y);
    return true;
  }
  double t, y;
};

// a + b = 1 (the fit's value at t = 1 is pinned).
struct PinnedAtOne {
  template <typename T>
  bool operator()(const T* ab, T* c) const {
    c[0] = ab[0] + ab[1] - T(1.0);
    return true;
  }
};

Solver::Summary SolveHuberLineFit(HessianApproximation hessian,
                                  double* ab_out) {
  // 40 samples of y = 2t − 1 + noise, every fifth one an outlier 4 away,
  // the noise (±0.5) five times Huber's knee: most residuals are beyond the
  // knee at the solution, where Ceres's model overestimates their
  // curvature.
  double ab[2] = {0.0, 0.0};
  ceres::Problem objective;
  const VectorXd noise = RandomVector(40, 7);
  for (int k = 0; k < 40; ++k) {
    const double t = -1.0 + 0.05 * k;
    const double y = 2.0 * t - 1.0 + 0.5 * noise[k] + (k % 5 == 0 ? 4.0 : 0.0);
    objective.AddResidualBlock(
        new ceres::AutoDiffCostFunction<LineResidual, 1, 2>(
            new LineResidual(t, y)),
        new ceres::HuberLoss(0.1), ab);
  }
  Problem problem(&objective);
  problem.AddEqualityConstraintBlock(
      new AutoDiffFunction<PinnedAtOne, 1, 2>(new PinnedAtOne), {ab});
  Solver::Options options;
  options.hessian_approximation = hessian;
  options.primal_tolerance = 1e-10;
  options.dual_tolerance = 1e-10;
  // The KKT test alone, which measures the rates: Ceres's function
  // tolerance would end the linear tail of Ceres's model early.
  options.function_tolerance = 0.0;
  Solver::Summary summary;
  Solve(options, &problem, &summary);
  ab_out[0] = ab[0];
  ab_out[1] = ab[1];
  return summary;
}

// r_N / r_{N−1}, r the KKT residual of the last two rows of a log.
double LastContraction(const std::vector<IterationSummary>& log) {
  if (log.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  return testing::KktResidual(log.back()) /
         testing::KktResidual(log[log.size() - 2]);
}

TEST(RobustLossSolve, ExactConvergesSuperlinearlyWhereGaussNewtonIsLinear) {
  double exact_ab[2], gauss_newton_ab[2];
  const Solver::Summary exact =
      SolveHuberLineFit(HessianApproximation::EXACT, exact_ab);
  const Solver::Summary gauss_newton =
      SolveHuberLineFit(HessianApproximation::GAUSS_NEWTON, gauss_newton_ab);
  ASSERT_EQ(exact.termination_type, TerminationType::CONVERGENCE)
      << exact.message;
  ASSERT_EQ(gauss_newton.termination_type, TerminationType::CONVERGENCE)
      << gauss_newton.message;
  // The same solution, near the outlier-free line (slope 2).
  EXPECT_NEAR(exact_ab[0], gauss_newton_ab[0], 1e-8);
  EXPECT_NEAR(exact_ab[1], gauss_newton_ab[1], 1e-8);
  EXPECT_NEAR(exact_ab[0], 2.0, 0.25);
  EXPECT_NEAR(exact_ab[0] + exact_ab[1], 1.0, 1e-10);
  // With the loss curvature the last step contracts the KKT residual by
  // orders of magnitude (superlinear convergence: the damping, and with it
  // the Hessian's error, shrinks geometrically); the reweighted
  // least-squares steps of Ceres's model only by a constant factor, and
  // they take more than twice as many iterations.
  EXPECT_LT(LastContraction(exact.iterations), 1e-2);
  EXPECT_GT(LastContraction(gauss_newton.iterations), 0.1);
  EXPECT_LE(2 * exact.num_iterations, gauss_newton.num_iterations);
}

}  // namespace
}  // namespace proxnlp::internal::test
