// The condensed (CHOLMOD) KKT solver against an independent dense solve of
// the full KKT system, and its automatic switch to the full-KKT LDLᵀ.
#include "condensed_kkt_solver.h"

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "Eigen/Dense"
#include "Eigen/SparseCore"
#include "gtest/gtest.h"
#include "kkt_solver.h"

namespace proxnlp::internal {
namespace {

using Eigen::MatrixXd;

struct System {
  MatrixXd h;  // symmetric
  MatrixXd j;
  std::vector<bool> active;
  double mu = 1e-2;
  Vector r_x;
  Vector r_lambda;

  SparseMatrix HessianLower() const {
    return MatrixXd(h.triangularView<Eigen::Lower>()).sparseView(0.0, 0.0);
  }
  SparseMatrix Jacobian() const { return j.sparseView(0.0, 0.0); }

  MatrixXd Kkt() const {
    const int n = static_cast<int>(h.rows());
    const int m = static_cast<int>(j.rows());
    MatrixXd j_active = j;
    for (int i = 0; i < m; ++i) {
      if (!active[i]) j_active.row(i).setZero();
    }
    MatrixXd k(n + m, n + m);
    k << h, j_active.transpose(), j_active, -mu * MatrixXd::Identity(m, m);
    return k;
  }
  Vector Rhs() const {
    Vector rhs(r_x.size() + r_lambda.size());
    rhs << r_x, r_lambda;
    return rhs;
  }
  // The solution of the full system by a dense, pivoted LU.
  Vector Reference() const { return -Kkt().fullPivLu().solve(Rhs()); }
};

System RandomSystem(int n, int m, double mu, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  auto random = [&](int rows, int cols) {
    return MatrixXd::NullaryExpr(rows, cols, [&] { return uniform(rng); });
  };
  System s;
  const MatrixXd a = random(n, n);
  s.h = a * a.transpose() + 0.1 * MatrixXd::Identity(n, n);
  // A sparse Jacobian: each row touches three columns.
  s.j = MatrixXd::Zero(m, n);
  for (int i = 0; i < m; ++i) {
    for (int k = 0; k < 3; ++k) s.j(i, (i * 5 + k * 3) % n) = uniform(rng);
  }
  s.active.resize(m);
  for (int i = 0; i < m; ++i) s.active[i] = i % 3 != 1;
  s.mu = mu;
  s.r_x = random(n, 1);
  s.r_lambda = random(m, 1);
  return s;
}

std::unique_ptr<KktSolver> MakeCondensed(const System& s) {
  KktSolverOptions options;
  options.type = LinearSolverType::SPARSE_CHOLESKY;
  std::string error;
  auto solver =
      KktSolver::Create(options, s.HessianLower(), s.Jacobian(), &error);
  EXPECT_NE(solver, nullptr) << error;
  return solver;
}

Vector SolveOrDie(KktSolver* solver, const System& s, KktSolveStats* stats) {
  Vector dx;
  Vector dlambda;
  std::string error;
  EXPECT_TRUE(solver->Solve(s.HessianLower(), s.Jacobian(), s.active, s.mu,
                            s.r_x, s.r_lambda, &dx, &dlambda, stats, &error))
      << error;
  Vector stacked(dx.size() + dlambda.size());
  stacked << dx, dlambda;
  return stacked;
}

// Solves, expecting failure; returns the error.
std::string FailedSolveError(KktSolver* solver, const System& s) {
  Vector dx;
  Vector dlambda;
  std::string error;
  EXPECT_FALSE(solver->Solve(s.HessianLower(), s.Jacobian(), s.active, s.mu,
                             s.r_x, s.r_lambda, &dx, &dlambda, nullptr,
                             &error));
  return error;
}

TEST(CondensedKktSolver, MatchesTheFullSystemSolution) {
  const System s = RandomSystem(20, 12, 1e-2, 3);
  auto solver = MakeCondensed(s);
  ASSERT_NE(solver, nullptr);
  KktSolveStats stats;
  const Vector step = SolveOrDie(solver.get(), s, &stats);
  const Vector reference = s.Reference();
  EXPECT_TRUE(stats.used_condensed_system);
  EXPECT_EQ(stats.regularization, 0.0);
  EXPECT_EQ(stats.num_factorizations, 1);
  EXPECT_LE((step - reference).lpNorm<Eigen::Infinity>(),
            1e-10 * reference.lpNorm<Eigen::Infinity>());
}

TEST(CondensedKktSolver, WithoutConstraintsItIsTheCholeskyOfH) {
  System s = RandomSystem(15, 0, 1.0, 4);
  auto solver = MakeCondensed(s);
  ASSERT_NE(solver, nullptr);
  KktSolveStats stats;
  const Vector step = SolveOrDie(solver.get(), s, &stats);
  EXPECT_TRUE(stats.used_condensed_system);
  EXPECT_LE((s.h * step + s.r_x).lpNorm<Eigen::Infinity>(), 1e-12);
}

TEST(CondensedKktSolver, IndefiniteHessianIsRegularizedUntilCholeskySucceeds) {
  System s = RandomSystem(10, 4, 1e-2, 5);
  s.h -= 5.0 * MatrixXd::Identity(10, 10);  // H has negative eigenvalues.
  auto solver = MakeCondensed(s);
  ASSERT_NE(solver, nullptr);
  KktSolveStats stats;
  const Vector step = SolveOrDie(solver.get(), s, &stats);
  ASSERT_GT(stats.regularization, 0.0);
  // The regularized full system, solved independently.
  System regularized = s;
  regularized.h += stats.regularization * MatrixXd::Identity(10, 10);
  const Vector reference = regularized.Reference();
  EXPECT_LE((step - reference).lpNorm<Eigen::Infinity>(),
            1e-10 * reference.lpNorm<Eigen::Infinity>());
  // H + δI + J_AᵀJ_A/μ ≻ 0 with δ, and not with δ/100 (the previous trial).
  MatrixXd j_active = s.j;
  for (int i = 0; i < 4; ++i) {
    if (!s.active[i]) j_active.row(i).setZero();
  }
  const MatrixXd condensed = s.h + j_active.transpose() * j_active / s.mu;
  const double min_eigenvalue =
      Eigen::SelfAdjointEigenSolver<MatrixXd>(condensed).eigenvalues()[0];
  EXPECT_GT(min_eigenvalue + stats.regularization, 0.0);
  EXPECT_LE(min_eigenvalue + stats.regularization / 100.0, 0.0);
}

// With μ = 1e-11 and H nearly singular off the constraints' range, the
// condensed matrix has eigenvalues from ~1e-9 to ~1e11: refinement cannot
// recover full accuracy, so the solver switches to the full-KKT LDLᵀ, for
// that μ and every smaller one.
TEST(CondensedKktSolver, TinyMuFallsBackToTheFullSystem) {
  System s = RandomSystem(20, 12, 1e-11, 6);
  std::mt19937 rng(60);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const MatrixXd a = MatrixXd::NullaryExpr(20, 6, [&] { return uniform(rng); });
  s.h = a * a.transpose() + 1e-9 * MatrixXd::Identity(20, 20);
  auto solver = MakeCondensed(s);
  ASSERT_NE(solver, nullptr);
  KktSolveStats stats;
  const Vector step = SolveOrDie(solver.get(), s, &stats);
  EXPECT_FALSE(stats.used_condensed_system);
  System regularized = s;
  regularized.h += stats.regularization * MatrixXd::Identity(20, 20);
  // The full LDLᵀ is as accurate as this conditioning allows, and says so.
  const double residual =
      (regularized.Kkt() * step + s.Rhs()).lpNorm<Eigen::Infinity>();
  EXPECT_LE(residual, 1e-4);
  EXPECT_NEAR(residual, stats.residual_norm, 1e-3 * residual);

  // The next solve at this μ goes to the full system without trying the
  // condensed one (δ = 0 there, then the remembered δ/3: two LDLᵀ
  // factorisations, no Cholesky); a larger μ tries the condensed system
  // again.
  const Vector again = SolveOrDie(solver.get(), s, &stats);
  EXPECT_FALSE(stats.used_condensed_system);
  EXPECT_LE(stats.num_factorizations, 2);
  System larger = RandomSystem(20, 12, 1e-2, 6);
  larger.j = s.j;
  larger.active = s.active;
  SolveOrDie(solver.get(), larger, &stats);
  EXPECT_TRUE(stats.used_condensed_system);
}

// A bundle adjustment's focal lengths give H entries of 1e12 beside O(1)
// ones: no solve of K gets its residual below 1e-10 in absolute terms, the
// full LDLᵀ no more than the condensed one. The acceptance test is a
// backward error, relative to ‖K‖‖x‖, so the condensed solve is kept,
// and it is as accurate as a pivoted dense LU of the full system.
TEST(CondensedKktSolver, ABadlyScaledHessianKeepsTheCondensedSolve) {
  System s = RandomSystem(20, 12, 1e-4, 8);
  Vector scales = Vector::Ones(20);
  scales.head(3).setConstant(1e6);
  s.h = scales.asDiagonal() * s.h * scales.asDiagonal();
  auto solver = MakeCondensed(s);
  ASSERT_NE(solver, nullptr);
  KktSolveStats stats;
  const Vector step = SolveOrDie(solver.get(), s, &stats);
  EXPECT_TRUE(stats.used_condensed_system);
  const MatrixXd k = s.Kkt();
  const double scale = 1.0 + s.Rhs().lpNorm<Eigen::Infinity>() +
                       k.cwiseAbs().rowwise().sum().maxCoeff() *
                           step.lpNorm<Eigen::Infinity>();
  const double residual = (k * step + s.Rhs()).lpNorm<Eigen::Infinity>();
  // The case this test is about: a residual the absolute test rejected.
  EXPECT_GT(residual, 1e-10 * (1.0 + s.Rhs().lpNorm<Eigen::Infinity>()));
  EXPECT_LE(residual, 1e-14 * scale);
  const Vector reference = s.Reference();
  const double reference_residual =
      (k * reference + s.Rhs()).lpNorm<Eigen::Infinity>();
  EXPECT_LE(residual, 10.0 * reference_residual + 1e-14 * scale);
}

TEST(CondensedKktSolver, RejectsAMismatchedPattern) {
  const System s = RandomSystem(8, 3, 1e-2, 7);
  auto solver = MakeCondensed(s);
  ASSERT_NE(solver, nullptr);
  System other = RandomSystem(8, 4, 1e-2, 7);
  const std::string error = FailedSolveError(solver.get(), other);
  EXPECT_NE(error.find("pattern"), std::string::npos) << error;
}

// The same number of entries in other places is another pattern too: the
// condensed matrix's value maps would put the products in the wrong places.
TEST(CondensedKktSolver, RejectsAPatternWithTheSameNumberOfEntries) {
  const System s = RandomSystem(8, 3, 1e-2, 8);
  auto solver = MakeCondensed(s);
  ASSERT_NE(solver, nullptr);
  System moved = s;
  // Row 0's first entry, one column to the right (into an empty place).
  int column = 0;
  while (moved.j(0, column) == 0.0) ++column;
  ASSERT_EQ(moved.j(0, column + 1), 0.0);
  moved.j(0, column + 1) = moved.j(0, column);
  moved.j(0, column) = 0.0;
  ASSERT_EQ(moved.Jacobian().nonZeros(), s.Jacobian().nonZeros());
  const std::string error = FailedSolveError(solver.get(), moved);
  EXPECT_NE(error.find("pattern"), std::string::npos) << error;
}

}  // namespace
}  // namespace proxnlp::internal
