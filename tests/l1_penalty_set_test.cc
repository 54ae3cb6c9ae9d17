// Tests of L1PenaltySet: the soft-thresholding prox, its residual (the
// normal-cone analogue) and Jacobian against finite differences, the Moreau
// envelope's gradient, input checks, and LASSO problems solved by the
// solver against solutions known in closed form.

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "Eigen/LU"
#include "ceres/sized_cost_function.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "proxnlp/constraint_set.h"
#include "proxnlp/problem.h"
#include "proxnlp/solver.h"

namespace proxnlp {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::vector<double> Prox(const L1PenaltySet& set, std::vector<double> z,
                         double mu) {
  std::vector<double> out(z.size(), -123.0);
  set.Prox(z.data(), static_cast<int>(z.size()), mu, out.data());
  return out;
}

TEST(L1PenaltySet, ProxIsSoftThresholdingAtMuTimesWeight) {
  const L1PenaltySet set(2.0);
  // Threshold μw = 0.5 · 2 = 1.
  EXPECT_THAT(Prox(set, {3.0, -2.5, 0.4, -1.0, 1.0, 0.0}, 0.5),
              ElementsAre(2.0, -1.5, 0.0, 0.0, 0.0, 0.0));
  EXPECT_TRUE(std::isnan(
      Prox(set, {std::numeric_limits<double>::quiet_NaN()}, 0.5)[0]));
  // Aliasing is allowed.
  std::vector<double> z = {3.0, -0.2};
  set.Prox(z.data(), 2, 0.5, z.data());
  EXPECT_THAT(z, ElementsAre(2.0, 0.0));
}

TEST(L1PenaltySet, IsAPenaltyWithEverythingFeasible) {
  const L1PenaltySet set(3.0);
  EXPECT_FALSE(set.IsIndicator());
  EXPECT_TRUE(set.HasDiagonalJacobian());
  EXPECT_EQ(set.Name(), "L1PenaltySet");
  const double y[3] = {1.0, -2.0, 0.5};
  EXPECT_DOUBLE_EQ(set.Penalty(y, 3), 3.0 * 3.5);
  double projection[3];
  set.Project(y, 3, projection);
  EXPECT_THAT(projection, ElementsAre(1.0, -2.0, 0.5));
  double normal[3];
  set.ProjectOnNormalCone(y, 3, normal);
  EXPECT_THAT(normal, ElementsAre(0.0, 0.0, 0.0));
  bool active[3];
  set.ComputeActiveSet(y, 3, active);
  EXPECT_THAT(active, ElementsAre(false, false, false));
}

TEST(L1PenaltySet, ActiveWhereTheProxIsZero) {
  const L1PenaltySet set(1.0);
  const double z[5] = {0.05, -0.1, 0.3, -2.0, 0.1};
  bool active[5];
  set.ComputeProxActiveSet(z, 5, /*mu=*/0.1, active);
  // |z| <= 0.1: active (the kink at exactly 0.1 counts as active).
  EXPECT_THAT(active, ElementsAre(true, true, false, false, true));
}

TEST(L1PenaltySet, ResidualJacobianAndEnvelopeGradientMatchFiniteDifferences) {
  // r(z) = z − prox_{μh}(z) is the clamp of z to [−μw, μw]; its Jacobian is
  // the 0/1 diagonal of ComputeProxActiveSet, and r/μ is the gradient of the
  // Moreau envelope e(z) = h(prox(z)) + ‖z − prox(z)‖²/(2μ).
  const L1PenaltySet set(1.5);
  const double mu = 0.2;
  std::mt19937 rng(3);
  std::normal_distribution<double> normal(0.0, 0.5);
  auto residual = [&](const Eigen::VectorXd& z) {
    Eigen::VectorXd prox(z.size());
    set.Prox(z.data(), static_cast<int>(z.size()), mu, prox.data());
    return Eigen::VectorXd(z - prox);
  };
  auto envelope = [&](const Eigen::VectorXd& z) {
    Eigen::VectorXd prox(z.size());
    set.Prox(z.data(), static_cast<int>(z.size()), mu, prox.data());
    return set.Penalty(prox.data(), static_cast<int>(z.size())) +
           (z - prox).squaredNorm() / (2.0 * mu);
  };
  const int size = 4;
  for (int trial = 0; trial < 30; ++trial) {
    Eigen::VectorXd z(size);
    for (int i = 0; i < size; ++i) z[i] = normal(rng);
    if (((z.array().abs() - mu * 1.5).abs() < 1e-4).any()) continue;
    const Eigen::VectorXd r = residual(z);
    EXPECT_LE(r.lpNorm<Eigen::Infinity>(), mu * 1.5);
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>
        jacobian(size, size);
    set.ComputeNormalConeJacobian(z.data(), size, mu, jacobian.data());
    const double h = 1e-7;
    for (int j = 0; j < size; ++j) {
      Eigen::VectorXd plus = z, minus = z;
      plus[j] += h;
      minus[j] -= h;
      const Eigen::VectorXd column =
          (residual(plus) - residual(minus)) / (2 * h);
      EXPECT_LT((jacobian.col(j) - column).norm(), 1e-8);
      const double slope = (envelope(plus) - envelope(minus)) / (2 * h);
      EXPECT_NEAR(slope, r[j] / mu, 1e-7);
    }
  }
}

TEST(L1PenaltySet, RejectsWeightsThatAreNotPositiveAndFinite) {
  std::string error;
  EXPECT_TRUE(L1PenaltySet(0.5).IsCompatible(2, &error)) << error;
  for (double weight : {0.0, -1.0, std::numeric_limits<double>::infinity(),
                        std::numeric_limits<double>::quiet_NaN()}) {
    error.clear();
    EXPECT_FALSE(L1PenaltySet(weight).IsCompatible(2, &error));
    EXPECT_THAT(error, HasSubstr("L1PenaltySet: the weight"));
  }
  EXPECT_FALSE(L1PenaltySet().IsCompatible(0, &error));
}

// r(x) = A x − b, 3 residuals, 3 variables.
class AffineResidual final : public ceres::SizedCostFunction<3, 3> {
 public:
  AffineResidual(const Eigen::Matrix3d& a, const Eigen::Vector3d& b)
      : a_(a), b_(b) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Eigen::Map<const Eigen::Vector3d> x(parameters[0]);
    Eigen::Map<Eigen::Vector3d> r(residuals);
    r = a_ * x - b_;
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> j(jacobians[0]);
      j = a_;
    }
    return true;
  }

 private:
  Eigen::Matrix3d a_;
  Eigen::Vector3d b_;
};

// c(x) = x.
class Identity3 final : public ceres::SizedCostFunction<3, 3> {
 public:
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    for (int i = 0; i < 3; ++i) residuals[i] = parameters[0][i];
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> j(jacobians[0]);
      j.setIdentity();
    }
    return true;
  }
};

struct LassoSolution {
  Eigen::Vector3d x;
  Eigen::Vector3d lambda;
  Solver::Summary summary;
};

// min ½‖A x − b‖² + w‖x‖₁ from x = 0.
LassoSolution SolveLasso(const Eigen::Matrix3d& a, const Eigen::Vector3d& b,
                         double weight, LinearSolverType linear_solver) {
  LassoSolution solution;
  solution.x.setZero();
  Problem problem;
  problem.objective()->AddResidualBlock(new AffineResidual(a, b), nullptr,
                                        solution.x.data());
  const ConstraintBlockId id = problem.AddConstraintBlock(
      new Identity3, new L1PenaltySet(weight), solution.x.data());
  Solver::Options options;
  options.primal_tolerance = 1e-10;
  options.dual_tolerance = 1e-10;
  options.linear_solver_type = linear_solver;
  Solve(options, &problem, &solution.summary);
  const std::vector<double> lambda = problem.GetMultipliers(id);
  solution.lambda = Eigen::Map<const Eigen::Vector3d>(lambda.data());
  return solution;
}

TEST(L1PenaltySet, SolverFindsTheSoftThresholdedDiagonalLasso) {
  // A = I: x* = soft(b, w) = (2, 0, −1) for b = (3, 0.5, −2), w = 1, and
  // λ* = b − x* = (1, 0.5, −1) ∈ ∂‖x*‖₁.
  const LassoSolution s =
      SolveLasso(Eigen::Matrix3d::Identity(), Eigen::Vector3d(3.0, 0.5, -2.0),
                 1.0, LinearSolverType::DENSE_LDLT);
  ASSERT_EQ(s.summary.termination_type, TerminationType::CONVERGENCE)
      << s.summary.FullReport();
  EXPECT_LT((s.x - Eigen::Vector3d(2.0, 0.0, -1.0)).norm(), 1e-9)
      << s.x.transpose();
  // Zero to the primal tolerance: the method of multipliers reaches c = 0
  // on an active row as λ_e converges, not in one prox step.
  EXPECT_LT(std::abs(s.x[1]), 1e-10);
  EXPECT_LT((s.lambda - Eigen::Vector3d(1.0, 0.5, -1.0)).norm(), 1e-8);
  // The reported cost includes the penalty: ½(1 + 0.25 + 1) + 3.
  EXPECT_NEAR(s.summary.final_cost, 0.5 * 2.25 + 3.0, 1e-9);
  EXPECT_NEAR(s.summary.initial_cost, 0.5 * (9.0 + 0.25 + 4.0), 1e-12);
}

TEST(L1PenaltySet, SolverFindsACoupledLassoSolutionWithItsCertificate) {
  // Built from its KKT conditions Aᵀ(A x* − b) + λ* = 0, λ* ∈ w∂‖x*‖₁:
  // choosing x* and λ* (|λ*_2| < w where x*_2 = 0) gives b = A x* +
  // A⁻ᵀλ*. AᵀA ≻ 0, so x* is the unique minimiser.
  Eigen::Matrix3d a;
  a << 2.0, 0.5, -0.3,  //
      0.4, 1.5, 0.6,    //
      -0.2, 0.7, 1.8;
  const double w = 0.8;
  const Eigen::Vector3d x_star(1.5, 0.0, -0.7);
  const Eigen::Vector3d lambda_star(w, 0.35, -w);
  const Eigen::Vector3d b =
      a * x_star + a.transpose().partialPivLu().solve(lambda_star);
  for (LinearSolverType solver :
       {LinearSolverType::DENSE_LDLT, LinearSolverType::SPARSE_LDLT}) {
    const LassoSolution s = SolveLasso(a, b, w, solver);
    ASSERT_EQ(s.summary.termination_type, TerminationType::CONVERGENCE)
        << s.summary.FullReport();
    EXPECT_LT((s.x - x_star).norm(), 1e-9) << s.x.transpose();
    EXPECT_LT(std::abs(s.x[1]), 1e-10);
    EXPECT_LT((s.lambda - lambda_star).norm(), 1e-8) << s.lambda.transpose();
    const double cost =
        0.5 * (a * x_star - b).squaredNorm() + w * x_star.lpNorm<1>();
    EXPECT_NEAR(s.summary.final_cost, cost, 1e-9);
    // Converged within the default max_num_iterations (ASSERT above). The
    // nonmonotone line search may let the prox's active set cycle for a
    // few iterations; how many is the benchmarks' measure, not this test's.
  }
}

}  // namespace
}  // namespace proxnlp
