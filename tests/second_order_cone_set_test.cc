// Tests of SecondOrderConeSet: projection (examples and the Moreau
// decomposition), normal cone, the Jacobian of Π_N against finite
// differences in every region, and system tests with analytic solutions:
// projecting a point on the cone, and a friction cone ‖f_t‖ <= μ f_n.

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "Eigen/Eigenvalues"
#include "ceres/sized_cost_function.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "proxnlp/constraint_set.h"
#include "proxnlp/problem.h"
#include "proxnlp/solver.h"

namespace proxnlp {
namespace {

using ::testing::ElementsAre;
using Matrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

Eigen::VectorXd Project(const Eigen::VectorXd& z) {
  Eigen::VectorXd out(z.size());
  SecondOrderConeSet().Project(z.data(), static_cast<int>(z.size()),
                               out.data());
  return out;
}

Eigen::VectorXd Normal(const Eigen::VectorXd& z) {
  Eigen::VectorXd out(z.size());
  SecondOrderConeSet().ProjectOnNormalCone(z.data(), static_cast<int>(z.size()),
                                           out.data());
  return out;
}

Matrix Jacobian(const Eigen::VectorXd& z) {
  Matrix p(z.size(), z.size());
  SecondOrderConeSet().ComputeNormalConeJacobian(
      z.data(), static_cast<int>(z.size()), /*mu=*/0.1, p.data());
  return p;
}

// ‖u‖ − t: <= 0 exactly on the cone.
double ConeGap(const Eigen::VectorXd& z) {
  return z.tail(z.size() - 1).norm() - z[0];
}

Eigen::VectorXd Vec(std::vector<double> values) {
  return Eigen::Map<Eigen::VectorXd>(values.data(), values.size());
}

TEST(SecondOrderConeSet, ProjectsExamplesInEachRegion) {
  // Inside: unchanged; polar cone: 0; between: onto the boundary ray.
  EXPECT_EQ(Project(Vec({2.0, 1.0, -1.0})), Vec({2.0, 1.0, -1.0}));
  EXPECT_EQ(Project(Vec({-5.0, 3.0, 4.0})), Vec({0.0, 0.0, 0.0}));
  // (1, 3, 4): ‖u‖ = 5, α = (1 + 5)/2 = 3, (3, 3·(0.6, 0.8)).
  const Eigen::VectorXd between = Project(Vec({1.0, 3.0, 4.0}));
  EXPECT_NEAR((between - Vec({3.0, 1.8, 2.4})).norm(), 0.0, 1e-15);
  EXPECT_NEAR((Normal(Vec({1.0, 3.0, 4.0})) - Vec({-2.0, 1.2, 1.6})).norm(),
              0.0, 1e-15);
  // k = 1 is the half-line c₀ >= 0.
  EXPECT_EQ(Project(Vec({-2.0})), Vec({0.0}));
  EXPECT_EQ(Project(Vec({2.0})), Vec({2.0}));
  // The projection may alias its input.
  Eigen::VectorXd z = Vec({1.0, 3.0, 4.0});
  SecondOrderConeSet().Project(z.data(), 3, z.data());
  EXPECT_NEAR((z - Vec({3.0, 1.8, 2.4})).norm(), 0.0, 1e-15);
  // NaN passes through.
  EXPECT_TRUE(std::isnan(Project(Vec({NAN, 1.0}))[0]));
}

TEST(SecondOrderConeSet, MoreauDecompositionOnRandomPoints) {
  // z = Π_K(z) + Π_K°(z) with the two parts orthogonal, Π_K(z) ∈ K, and
  // Π_N(z) ∈ K° = −K (the cone is self-dual); Π_K is a projection.
  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  for (int size : {2, 3, 5}) {
    for (int trial = 0; trial < 50; ++trial) {
      Eigen::VectorXd z(size);
      for (int i = 0; i < size; ++i) z[i] = normal(rng);
      const Eigen::VectorXd p = Project(z);
      const Eigen::VectorXd n = Normal(z);
      EXPECT_LE(ConeGap(p), 1e-14);
      EXPECT_LE(ConeGap(-n), 1e-14);
      EXPECT_NEAR(p.dot(n), 0.0, 1e-14);
      EXPECT_NEAR((p + n - z).norm(), 0.0, 1e-15);
      EXPECT_NEAR((Project(p) - p).norm(), 0.0, 1e-15);
      // Π_K(z) is the nearest point of K: no random cone point is closer.
      for (int k = 0; k < 5; ++k) {
        Eigen::VectorXd y(size);
        for (int i = 0; i < size; ++i) y[i] = normal(rng);
        y[0] = y.tail(size - 1).norm() + std::abs(normal(rng));
        EXPECT_GE((z - y).norm(), (z - p).norm() - 1e-14);
      }
    }
  }
}

TEST(SecondOrderConeSet, ActiveSetIsEmptyOnlyStrictlyInside) {
  SecondOrderConeSet set;
  bool active[3];
  const double inside[3] = {2.0, 1.0, 1.0};
  set.ComputeActiveSet(inside, 3, active);
  EXPECT_THAT(active, ElementsAre(false, false, false));
  const double boundary[3] = {5.0, 3.0, 4.0};
  set.ComputeActiveSet(boundary, 3, active);
  EXPECT_THAT(active, ElementsAre(true, true, true));
  const double outside[3] = {1.0, 3.0, 4.0};
  set.ComputeActiveSet(outside, 3, active);
  EXPECT_THAT(active, ElementsAre(true, true, true));
  EXPECT_FALSE(set.HasDiagonalJacobian());
  EXPECT_TRUE(set.IsIndicator());
  EXPECT_EQ(set.Penalty(inside, 3), 0.0);
}

TEST(SecondOrderConeSet, JacobianMatchesFiniteDifferencesInEveryRegion) {
  std::mt19937 rng(9);
  std::normal_distribution<double> normal;
  int counts[3] = {0, 0, 0};  // inside, polar, between
  for (int size : {2, 3, 4}) {
    for (int trial = 0; trial < 60; ++trial) {
      Eigen::VectorXd z(size);
      for (int i = 0; i < size; ++i) z[i] = normal(rng);
      const double r = z.tail(size - 1).norm();
      // Stay away from the kinks, where no derivative exists.
      if (std::abs(r - std::abs(z[0])) < 1e-3 || r < 1e-3) continue;
      ++counts[r < z[0] ? 0 : (r < -z[0] ? 1 : 2)];
      const Matrix p = Jacobian(z);
      const double h = 1e-6;
      Matrix numeric(size, size);
      for (int j = 0; j < size; ++j) {
        Eigen::VectorXd plus = z, minus = z;
        plus[j] += h;
        minus[j] -= h;
        numeric.col(j) = (Normal(plus) - Normal(minus)) / (2.0 * h);
      }
      EXPECT_LT((p - numeric).norm(), 1e-8) << "z = " << z.transpose();
      // Symmetric with eigenvalues in [0, 1], as the solver requires.
      EXPECT_LT((p - p.transpose()).norm(), 1e-15);
      const Eigen::VectorXd eigenvalues =
          Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(p).eigenvalues();
      EXPECT_GE(eigenvalues.minCoeff(), -1e-15);
      EXPECT_LE(eigenvalues.maxCoeff(), 1.0 + 1e-15);
    }
  }
  // Every region was sampled.
  EXPECT_GT(counts[0], 10);
  EXPECT_GT(counts[1], 10);
  EXPECT_GT(counts[2], 30);
}

TEST(SecondOrderConeSet, JacobianAtTheKinksIsTheOneFromOutside) {
  // On the boundary ‖u‖ = t > 0: n nᵀ with n = (1, −ū)/√2, the limit of the
  // between-region formula (β → 0).
  const Matrix boundary = Jacobian(Vec({5.0, 3.0, 4.0}));
  const Eigen::Vector3d n = Eigen::Vector3d(1.0, -0.6, -0.8) / std::sqrt(2.0);
  EXPECT_LT((boundary - n * n.transpose()).norm(), 1e-15);
  // The apex takes the polar side: the identity.
  EXPECT_EQ(Jacobian(Vec({0.0, 0.0, 0.0})), Matrix::Identity(3, 3));
}

// c(x) = D x with D = diag(scale), so the cone is ‖(s₁x₁, s₂x₂)‖ <= s₀x₀.
class ScaledIdentity3 final : public ceres::SizedCostFunction<3, 3> {
 public:
  explicit ScaledIdentity3(const Eigen::Vector3d& scale) : scale_(scale) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    for (int i = 0; i < 3; ++i) residuals[i] = scale_[i] * parameters[0][i];
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> jacobian(
          jacobians[0]);
      jacobian = scale_.asDiagonal();
    }
    return true;
  }

 private:
  Eigen::Vector3d scale_;
};

// r(x) = x − p.
class Offset3 final : public ceres::SizedCostFunction<3, 3> {
 public:
  explicit Offset3(const Eigen::Vector3d& p) : p_(p) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    for (int i = 0; i < 3; ++i) residuals[i] = parameters[0][i] - p_[i];
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> jacobian(
          jacobians[0]);
      jacobian.setIdentity();
    }
    return true;
  }

 private:
  Eigen::Vector3d p_;
};

struct ConeSolution {
  Eigen::Vector3d x;
  Eigen::Vector3d lambda;
  Solver::Summary summary;
};

// min ½‖x − p‖² s.t. D x ∈ K, from x0.
ConeSolution SolveConeProblem(
    const Eigen::Vector3d& p, const Eigen::Vector3d& scale,
    const Eigen::Vector3d& x0, LinearSolverType linear_solver,
    HessianApproximation hessian = HessianApproximation::EXACT) {
  ConeSolution solution;
  solution.x = x0;
  Problem problem;
  problem.objective()->AddResidualBlock(new Offset3(p), nullptr,
                                        solution.x.data());
  const ConstraintBlockId id = problem.AddConstraintBlock(
      new ScaledIdentity3(scale), new SecondOrderConeSet, solution.x.data());
  Solver::Options options;
  options.primal_tolerance = 1e-10;
  options.dual_tolerance = 1e-10;
  options.linear_solver_type = linear_solver;
  options.hessian_approximation = hessian;
  Solve(options, &problem, &solution.summary);
  const std::vector<double> lambda = problem.GetMultipliers(id);
  solution.lambda = Eigen::Map<const Eigen::Vector3d>(lambda.data());
  return solution;
}

TEST(SecondOrderConeSet, SolverProjectsAPointOutsideTheConeOntoIt) {
  // x* = Π_K(p) = (3, 1.8, 2.4) for p = (1, 3, 4), and from x − p + λ = 0
  // the multiplier is λ* = p − x* = Π_N(p) = (−2, 1.2, 1.6), in K° = −K and
  // orthogonal to x*.
  const Eigen::Vector3d p(1.0, 3.0, 4.0);
  for (LinearSolverType solver :
       {LinearSolverType::DENSE_LDLT, LinearSolverType::SPARSE_LDLT}) {
    for (const Eigen::Vector3d& x0 :
         {Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(1.0, 3.0, 4.0),
          Eigen::Vector3d(10.0, -1.0, 2.0)}) {
      const ConeSolution s =
          SolveConeProblem(p, Eigen::Vector3d::Ones(), x0, solver);
      ASSERT_EQ(s.summary.termination_type, TerminationType::CONVERGENCE)
          << ToString(solver) << "\n"
          << s.summary.FullReport();
      EXPECT_LT((s.x - Eigen::Vector3d(3.0, 1.8, 2.4)).norm(), 1e-9)
          << s.x.transpose();
      EXPECT_LT((s.lambda - Eigen::Vector3d(-2.0, 1.2, 1.6)).norm(), 1e-8)
          << s.lambda.transpose();
      EXPECT_NEAR(s.summary.final_cost,
                  0.5 * (2.0 * 2.0 + 1.2 * 1.2 + 1.6 * 1.6), 1e-9);
      // Converged within the default max_num_iterations (ASSERT above);
      // how many it takes is the benchmarks' measure, not this test's.
    }
  }
}

TEST(SecondOrderConeSet, SolverProjectsWithEveryHessianApproximation) {
  for (HessianApproximation hessian :
       {HessianApproximation::GAUSS_NEWTON, HessianApproximation::BFGS}) {
    const ConeSolution s = SolveConeProblem(
        Eigen::Vector3d(1.0, 3.0, 4.0), Eigen::Vector3d::Ones(),
        Eigen::Vector3d(10.0, -1.0, 2.0), LinearSolverType::AUTO, hessian);
    ASSERT_EQ(s.summary.termination_type, TerminationType::CONVERGENCE)
        << ToString(hessian) << "\n"
        << s.summary.FullReport();
    EXPECT_LT((s.x - Eigen::Vector3d(3.0, 1.8, 2.4)).norm(), 1e-9)
        << ToString(hessian);
    EXPECT_LT((s.lambda - Eigen::Vector3d(-2.0, 1.2, 1.6)).norm(), 1e-8)
        << ToString(hessian);
  }
}

// x[0] − 100 <= 0: never active, only there to shift the cones' rows.
class FarUpperBound final : public ceres::SizedCostFunction<1, 3> {
 public:
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    residuals[0] = parameters[0][0] - 100.0;
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      jacobians[0][0] = 1.0;
      jacobians[0][1] = 0.0;
      jacobians[0][2] = 0.0;
    }
    return true;
  }
};

// The projections of `points` onto the cone, solved as one problem: each
// point's own variables, a FarUpperBound row, then its cone's rows.
struct Projections {
  std::vector<Eigen::Vector3d> x;
  std::vector<Eigen::Vector3d> lambda;
  Solver::Summary summary;
};

Projections SolveProjections(const std::vector<Eigen::Vector3d>& points,
                             LinearSolverType solver) {
  Projections projections;
  projections.x.assign(points.size(), Eigen::Vector3d::Zero());
  std::vector<ConstraintBlockId> cones;
  Problem problem;
  for (size_t i = 0; i < points.size(); ++i) {
    problem.objective()->AddResidualBlock(new Offset3(points[i]), nullptr,
                                          projections.x[i].data());
    problem.AddInequalityConstraintBlock(new FarUpperBound,
                                         projections.x[i].data());
    cones.push_back(problem.AddConstraintBlock(
        new ScaledIdentity3(Eigen::Vector3d::Ones()), new SecondOrderConeSet,
        projections.x[i].data()));
  }
  Solver::Options options;
  options.primal_tolerance = 1e-10;
  options.dual_tolerance = 1e-10;
  options.linear_solver_type = solver;
  Solve(options, &problem, &projections.summary);
  for (ConstraintBlockId cone : cones) {
    const std::vector<double> lambda = problem.GetMultipliers(cone);
    projections.lambda.push_back(
        Eigen::Map<const Eigen::Vector3d>(lambda.data()));
  }
  return projections;
}

TEST(SecondOrderConeSet, ManyConesInOneSystemEachGetTheirProjection) {
  // Independent projections in one problem: dense blocks at several row
  // offsets, between other rows, in every region of the cone (including a
  // point exactly on the boundary, where strict complementarity fails).
  const std::vector<Eigen::Vector3d> points = {
      {1.0, 3.0, 4.0},  {3.0, 1.0, -2.0}, {-3.0, 1.0, -2.0},
      {0.5, -1.0, 0.2}, {5.0, 3.0, 4.0},  {-0.2, 0.0, 3.0}};
  for (LinearSolverType solver :
       {LinearSolverType::DENSE_LDLT, LinearSolverType::SPARSE_LDLT}) {
    const Projections all = SolveProjections(points, solver);
    ASSERT_EQ(all.summary.termination_type, TerminationType::CONVERGENCE)
        << all.summary.FullReport();
    for (size_t i = 0; i < points.size(); ++i) {
      // Independent reference: the closed-form projection and λ = p − x*.
      const Eigen::VectorXd expected = Project(points[i]);
      EXPECT_LT((all.x[i] - expected).norm(), 1e-8) << "point " << i;
      EXPECT_LT((all.lambda[i] - (points[i] - expected)).norm(), 1e-7)
          << "point " << i;
    }
    // Being solved together slows none of them down: the system takes no
    // more iterations than the slowest projection solved alone.
    int slowest = 0;
    for (const Eigen::Vector3d& point : points) {
      const Projections alone = SolveProjections({point}, solver);
      ASSERT_EQ(alone.summary.termination_type, TerminationType::CONVERGENCE)
          << point.transpose() << "\n"
          << alone.summary.FullReport();
      slowest = std::max(slowest, alone.summary.num_iterations);
    }
    EXPECT_LE(all.summary.num_iterations, slowest);
  }
}

TEST(SecondOrderConeSet, SolverLeavesAPointInsideTheConeWithZeroMultiplier) {
  const ConeSolution s = SolveConeProblem(
      Eigen::Vector3d(3.0, 1.0, -2.0), Eigen::Vector3d::Ones(),
      Eigen::Vector3d(-1.0, 5.0, 0.0), LinearSolverType::DENSE_LDLT);
  ASSERT_EQ(s.summary.termination_type, TerminationType::CONVERGENCE)
      << s.summary.FullReport();
  EXPECT_LT((s.x - Eigen::Vector3d(3.0, 1.0, -2.0)).norm(), 1e-9);
  EXPECT_LT(s.lambda.norm(), 1e-8);
}

TEST(SecondOrderConeSet, SolverProjectsTheApexForAPointInThePolarCone) {
  const ConeSolution s = SolveConeProblem(
      Eigen::Vector3d(-3.0, 1.0, -2.0), Eigen::Vector3d::Ones(),
      Eigen::Vector3d(1.0, 0.0, 0.0), LinearSolverType::DENSE_LDLT);
  ASSERT_EQ(s.summary.termination_type, TerminationType::CONVERGENCE)
      << s.summary.FullReport();
  EXPECT_LT(s.x.norm(), 1e-8);
  EXPECT_LT((s.lambda - Eigen::Vector3d(-3.0, 1.0, -2.0)).norm(), 1e-7);
}

TEST(SecondOrderConeSet, FrictionConeProjectionOfADesiredForce) {
  // Force f = (f_n, f_x, f_y) with ‖(f_x, f_y)‖ <= μ f_n, μ = 0.5, written
  // as c = (μ f_n, f_x, f_y) ∈ K. For f_des = (1, 2, 0) (outside the cone
  // and its polar) the nearest admissible force is on the boundary ray
  // (1, μ, 0): f* = ((1 + μ·2)/(1 + μ²))(1, μ, 0) = (1.6, 0.8, 0). From
  // f − f_des + Jᵀλ = 0 with J = diag(μ, 1, 1): λ* = (−1.2, 1.2, 0).
  const double mu_friction = 0.5;
  for (LinearSolverType solver :
       {LinearSolverType::DENSE_LDLT, LinearSolverType::SPARSE_LDLT}) {
    const ConeSolution s = SolveConeProblem(
        Eigen::Vector3d(1.0, 2.0, 0.0), Eigen::Vector3d(mu_friction, 1.0, 1.0),
        Eigen::Vector3d(1.0, 0.0, 0.0), solver);
    ASSERT_EQ(s.summary.termination_type, TerminationType::CONVERGENCE)
        << s.summary.FullReport();
    EXPECT_LT((s.x - Eigen::Vector3d(1.6, 0.8, 0.0)).norm(), 1e-9)
        << s.x.transpose();
    EXPECT_LT((s.lambda - Eigen::Vector3d(-1.2, 1.2, 0.0)).norm(), 1e-8)
        << s.lambda.transpose();
  }
}

// c(f) = f_n − 1.
class UnitNormalForce final : public ceres::SizedCostFunction<1, 3> {
 public:
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    residuals[0] = parameters[0][0] - 1.0;
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      jacobians[0][0] = 1.0;
      jacobians[0][1] = 0.0;
      jacobians[0][2] = 0.0;
    }
    return true;
  }
};

TEST(SecondOrderConeSet, FrictionConeAfterAnEqualityBlockWithBothMultipliers) {
  // The cone's rows come after an equality's (row offset 1), so its dense
  // block sits inside a larger KKT system. With f_n = 1 imposed, the cone
  // ‖f_t‖ <= μ f_n (μ = 0.5) is the disc of radius μ: for f_des = (0.5, 2, 1)
  // the solution is f* = (1, μ ū), ū = (2, 1)/√5. Stationarity
  // f − f_des + λ_e e₀ + diag(μ, 1, 1) λ_c = 0 with λ_c = γ(−1, ū) in the
  // polar cone gives γ = √5 − μ and λ_e = μγ − 0.5.
  const double mu_friction = 0.5;
  const double root5 = std::sqrt(5.0);
  const Eigen::Vector3d u_bar(0.0, 2.0 / root5, 1.0 / root5);
  const double gamma = root5 - mu_friction;
  for (LinearSolverType solver :
       {LinearSolverType::DENSE_LDLT, LinearSolverType::SPARSE_LDLT}) {
    Eigen::Vector3d f(0.0, 0.0, 0.0);
    Problem problem;
    problem.objective()->AddResidualBlock(
        new Offset3(Eigen::Vector3d(0.5, 2.0, 1.0)), nullptr, f.data());
    const ConstraintBlockId equality =
        problem.AddEqualityConstraintBlock(new UnitNormalForce, f.data());
    const ConstraintBlockId cone = problem.AddConstraintBlock(
        new ScaledIdentity3(Eigen::Vector3d(mu_friction, 1.0, 1.0)),
        new SecondOrderConeSet, f.data());
    Solver::Options options;
    options.primal_tolerance = 1e-10;
    options.dual_tolerance = 1e-10;
    options.linear_solver_type = solver;
    Solver::Summary summary;
    Solve(options, &problem, &summary);
    ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
        << summary.FullReport();
    EXPECT_LT(
        (f - (Eigen::Vector3d(1.0, 0.0, 0.0) + mu_friction * u_bar)).norm(),
        1e-9)
        << f.transpose();
    EXPECT_NEAR(problem.GetMultipliers(equality)[0], mu_friction * gamma - 0.5,
                1e-8);
    const std::vector<double> lambda = problem.GetMultipliers(cone);
    const Eigen::Vector3d expected =
        gamma * (Eigen::Vector3d(-1.0, 0.0, 0.0) + u_bar);
    EXPECT_LT(
        (Eigen::Map<const Eigen::Vector3d>(lambda.data()) - expected).norm(),
        1e-8);
    // Converged within the default max_num_iterations (ASSERT above).
  }
}

}  // namespace
}  // namespace proxnlp
