#include "kkt_solver.h"

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "Eigen/Dense"
#include "Eigen/SparseCore"
#include "gtest/gtest.h"
#include "kkt_test_utils.h"
#include "proxnlp/types.h"

namespace proxnlp::internal {
namespace {

using Eigen::MatrixXd;
using Eigen::Vector3d;

class KktSolverTest : public ::testing::TestWithParam<LinearSolverType> {};

TEST_P(KktSolverTest, SpdHessianSolvesExactlyWithoutRegularization) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE(seed);
    const KktProblem p = MakeProblem(LinSpaced(6, 0.5, 4.0), 3, 0.1, seed);
    auto solver = MakeSolver(GetParam(), p);
    ASSERT_NE(solver, nullptr);
    const KktStep step = SolveOrDie(solver.get(), p);
    EXPECT_EQ(step.stats.regularization, 0.0);
    EXPECT_EQ(step.stats.num_factorizations, 1);
    EXPECT_LE(RelativeResidual(p, 0.0, step), 1e-14);
    EXPECT_LE(step.stats.residual_norm,
              1e-14 * (1 + p.Rhs().lpNorm<Eigen::Infinity>()));
    // The reported residual is the true one (up to rounding in the product).
    const double true_residual =
        (DenseKkt(p, 0.0) * step.Stacked() + p.Rhs()).lpNorm<Eigen::Infinity>();
    EXPECT_NEAR(step.stats.residual_norm, true_residual, 1e-15);
    EXPECT_LE(RelativeError(step.Stacked(), ReferenceSolution(p, 0.0)), 1e-12);
  }
}

TEST(KktSolverCrossTest, DenseAndSparseAgree) {
  for (unsigned seed = 10; seed < 20; ++seed) {
    SCOPED_TRACE(seed);
    KktProblem p = MakeProblem(LinSpaced(6 + seed % 3, 0.1, 10.0), 3 + seed % 2,
                               0.01, seed);
    p.active[1] = false;
    auto dense = MakeSolver(LinearSolverType::DENSE_LDLT, p);
    auto sparse = MakeSolver(LinearSolverType::SPARSE_LDLT, p);
    ASSERT_NE(dense, nullptr);
    ASSERT_NE(sparse, nullptr);
    const KktStep a = SolveOrDie(dense.get(), p);
    const KktStep b = SolveOrDie(sparse.get(), p);
    EXPECT_LE(RelativeError(a.Stacked(), b.Stacked()), 1e-10);
    EXPECT_LE(RelativeResidual(p, 0.0, a), 1e-12);
    EXPECT_LE(RelativeResidual(p, 0.0, b), 1e-12);
  }
}

TEST_P(KktSolverTest, InactiveRowsDecouple) {
  KktProblem p = MakeProblem(LinSpaced(6, 1.0, 3.0), 4, 0.05, 7);
  p.active = {true, false, true, false};
  auto solver = MakeSolver(GetParam(), p);
  ASSERT_NE(solver, nullptr);
  const KktStep step = SolveOrDie(solver.get(), p);

  // −μ dλ_i = −r_λ,i on an inactive row.
  EXPECT_NEAR(step.dlambda[1], p.r_lambda[1] / p.mu,
              1e-13 * std::abs(p.r_lambda[1] / p.mu));
  EXPECT_NEAR(step.dlambda[3], p.r_lambda[3] / p.mu,
              1e-13 * std::abs(p.r_lambda[3] / p.mu));

  // The other unknowns solve the system with the inactive rows removed.
  KktProblem reduced = p;
  const MatrixXd j = MatrixXd(p.jacobian);
  MatrixXd j_active(2, p.n());
  j_active << j.row(0), j.row(2);
  reduced.jacobian = AllEntries(j_active);
  reduced.active = {true, true};
  reduced.r_lambda = Vector(2);
  reduced.r_lambda << p.r_lambda[0], p.r_lambda[2];
  const Vector expected = ReferenceSolution(reduced, 0.0);
  EXPECT_LE(RelativeError(step.dx, expected.head(p.n())), 1e-12);
  EXPECT_NEAR(step.dlambda[0], expected[p.n()], 1e-12);
  EXPECT_NEAR(step.dlambda[2], expected[p.n() + 1], 1e-12);

  // The values held in inactive rows must not matter at all.
  KktProblem scrambled = p;
  std::mt19937 rng(99);
  for (int c = 0; c < scrambled.jacobian.outerSize(); ++c) {
    for (SparseMatrix::InnerIterator it(scrambled.jacobian, c); it; ++it) {
      if (!p.active[it.row()]) it.valueRef() = 1e3 * Uniform(&rng, -1, 1);
    }
  }
  const KktStep step2 = SolveOrDie(solver.get(), scrambled);
  EXPECT_LE((step2.Stacked() - step.Stacked()).lpNorm<Eigen::Infinity>(),
            1e-13 * (1 + step.Stacked().lpNorm<Eigen::Infinity>()));
}

TEST_P(KktSolverTest, IndefiniteHessianIsRegularizedToTheRightInertia) {
  for (unsigned seed = 30; seed < 35; ++seed) {
    SCOPED_TRACE(seed);
    Vector eigenvalues(7);
    eigenvalues << -3.0, -0.5, 0.5, 1.0, 2.0, 3.0, 4.0;
    // Few, weakly weighted constraints (large μ): they cannot fix the
    // negative curvature, so δ > 0 is needed.
    KktProblem p = MakeProblem(eigenvalues, 2, 10.0, seed);
    auto solver = MakeSolver(GetParam(), p);
    ASSERT_NE(solver, nullptr);
    const KktStep step = SolveOrDie(solver.get(), p);
    const double delta = step.stats.regularization;
    EXPECT_GT(delta, 0.0);

    auto inertia = [&](double d, int* num_positive, int* num_negative) {
      const Vector ev =
          Eigen::SelfAdjointEigenSolver<MatrixXd>(DenseKkt(p, d)).eigenvalues();
      *num_positive = static_cast<int>((ev.array() > 1e-12).count());
      *num_negative = static_cast<int>((ev.array() < -1e-12).count());
    };
    int num_positive = 0;
    int num_negative = 0;
    inertia(delta, &num_positive, &num_negative);
    EXPECT_EQ(num_positive, p.n());
    EXPECT_EQ(num_negative, p.m());
    // δ is the first of 0, 1e-8, 1e-6, ... with the right inertia.
    EXPECT_EQ(step.stats.num_factorizations,
              2 + static_cast<int>(std::lround(std::log10(delta / 1e-8) / 2)));
    inertia(delta / 100, &num_positive, &num_negative);
    EXPECT_NE(num_positive, p.n());

    // The step solves the regularised system it was computed with.
    EXPECT_LE(RelativeResidual(p, delta, step), 1e-13);
    EXPECT_LE(RelativeError(step.Stacked(), ReferenceSolution(p, delta)),
              1e-11);
  }
}

TEST(KktSolverCrossTest, DenseAndSparseChooseTheSameRegularization) {
  for (unsigned seed = 40; seed < 45; ++seed) {
    SCOPED_TRACE(seed);
    Vector eigenvalues(6);
    eigenvalues << -2.0, 0.5, 1.0, 2.0, 3.0, 4.0;
    const KktProblem p = MakeProblem(eigenvalues, 3, 5.0, seed);
    auto dense = MakeSolver(LinearSolverType::DENSE_LDLT, p);
    auto sparse = MakeSolver(LinearSolverType::SPARSE_LDLT, p);
    const KktStep a = SolveOrDie(dense.get(), p);
    const KktStep b = SolveOrDie(sparse.get(), p);
    EXPECT_EQ(a.stats.regularization, b.stats.regularization);
    EXPECT_GT(a.stats.regularization, 0.0);
    EXPECT_LE(RelativeError(a.Stacked(), b.Stacked()), 1e-10);
  }
}

// With every row inactive the needed δ is exactly −λ_min(H) = 2, so the
// sequence of trials is predictable.
TEST_P(KktSolverTest, RegularizationTriesZeroThenStartsNearThePreviousOne) {
  Vector eigenvalues(6);
  eigenvalues << -2.0, 1.0, 2.0, 3.0, 4.0, 5.0;
  KktProblem indefinite = MakeProblem(eigenvalues, 3, 0.1, 50);
  indefinite.active.assign(3, false);
  auto solver = MakeSolver(GetParam(), indefinite);
  ASSERT_NE(solver, nullptr);

  // No previous δ: 0, 1e-8, 1e-6, 1e-4, 1e-2, 1 fail, 100 succeeds.
  KktStep step = SolveOrDie(solver.get(), indefinite);
  EXPECT_DOUBLE_EQ(step.stats.regularization, 100.0);
  EXPECT_EQ(step.stats.num_factorizations, 7);
  EXPECT_LE(RelativeResidual(indefinite, 100.0, step), 1e-14);

  // Then 0 (fails) and δ_prev/3 while that is enough: 33.3, 11.1, 3.70 ...
  for (int k = 1; k <= 3; ++k) {
    const double previous = step.stats.regularization;
    step = SolveOrDie(solver.get(), indefinite);
    EXPECT_EQ(step.stats.regularization, previous / 3);
    EXPECT_EQ(step.stats.num_factorizations, 2);
  }
  EXPECT_NEAR(step.stats.regularization, 100.0 / 27, 1e-12);
  // ... 0 and 1.23 < 2 fail, then ×10.
  const double previous = step.stats.regularization;
  step = SolveOrDie(solver.get(), indefinite);
  EXPECT_EQ(step.stats.regularization, previous / 3 * 10);
  EXPECT_EQ(step.stats.num_factorizations, 3);
  EXPECT_LE(RelativeResidual(indefinite, step.stats.regularization, step),
            1e-14);

  // Once H is positive definite the first trial, δ = 0, succeeds whatever
  // the previous δ: the exact Newton step at once.
  KktProblem definite = MakeProblem(LinSpaced(6, 1.0, 2.0), 3, 0.1, 51);
  definite.active.assign(3, false);
  step = SolveOrDie(solver.get(), definite);
  EXPECT_EQ(step.stats.regularization, 0.0);
  EXPECT_EQ(step.stats.num_factorizations, 1);
  EXPECT_LE(RelativeError(step.Stacked(), ReferenceSolution(definite, 0.0)),
            1e-13);
}

TEST_P(KktSolverTest, SingularHessianWithoutConstraintsGetsMinRegularization) {
  std::mt19937 rng(60);
  const MatrixXd a = RandomMatrix(4, 6, &rng);
  const MatrixXd h = a.transpose() * a;  // Rank 4.
  KktProblem p;
  p.hessian = LowerTriangle(h);
  p.jacobian = SparseMatrix(0, 6);
  p.r_x = h * RandomVector(6, &rng);  // In the range of H: bounded step.
  p.r_lambda = Vector(0);
  auto solver = MakeSolver(GetParam(), p);
  ASSERT_NE(solver, nullptr);
  const KktStep step = SolveOrDie(solver.get(), p);
  EXPECT_EQ(step.stats.regularization, 1e-8);
  EXPECT_EQ(step.stats.num_factorizations, 2);
  EXPECT_LE(RelativeResidual(p, 1e-8, step), 1e-12);
}

// A positive pivot of rounding-error size relative to its row means a
// numerically singular matrix: it must count as zero, not as positive.
TEST_P(KktSolverTest, NearlySingularHessianIsRegularized) {
  const std::vector<Eigen::Triplet<double>> triplets = {
      {0, 0, 1.0}, {1, 0, 1.0}, {1, 1, 1.0 + 1e-14}, {2, 2, 2.0}};
  KktProblem p;
  p.hessian = SparseMatrix(3, 3);
  p.hessian.setFromTriplets(triplets.begin(), triplets.end());
  p.jacobian = SparseMatrix(1, 3);
  p.jacobian.insert(0, 2) = 1.0;
  p.active = {true};
  p.mu = 0.1;
  p.r_x = Vector3d(1.0, 1.0, -1.0);
  p.r_lambda = Vector::Constant(1, 0.5);
  auto solver = MakeSolver(GetParam(), p);
  ASSERT_NE(solver, nullptr);
  const KktStep step = SolveOrDie(solver.get(), p);
  EXPECT_EQ(step.stats.regularization, 1e-8);
  // SPARSE_CHOLESKY and SPARSE_SCHUR cannot tell a singular H from
  // curvature swamped by J_AᵀJ_A/μ: a nearly singular condensed
  // factorisation sends the step to the full LDLᵀ, which then takes the
  // same two trials.
  const bool condensed = GetParam() == LinearSolverType::SPARSE_CHOLESKY ||
                         GetParam() == LinearSolverType::SPARSE_SCHUR;
  EXPECT_EQ(step.stats.num_factorizations, condensed ? 3 : 2);
  EXPECT_LE(RelativeResidual(p, 1e-8, step), 1e-13);
  EXPECT_LE(step.dx.lpNorm<Eigen::Infinity>(), 10.0);
}

// H = diag(0, 2, 3, 4) with the (0, 0) entry absent from the pattern: the
// sparse solver must still store the δ diagonal there.
TEST_P(KktSolverTest, HessianPatternWithoutSomeDiagonalEntries) {
  std::vector<Eigen::Triplet<double>> triplets = {
      {1, 1, 2.0}, {2, 2, 3.0}, {3, 3, 4.0}, {2, 0, 0.0}};
  KktProblem p;
  p.hessian = SparseMatrix(4, 4);
  p.hessian.setFromTriplets(triplets.begin(), triplets.end());
  MatrixXd j(1, 4);
  j << 1.0, 0.5, 0.0, 0.0;
  p.jacobian = AllEntries(j);
  p.active = {true};
  p.mu = 0.1;
  p.r_x = Vector::LinSpaced(4, -1.0, 1.0);
  p.r_lambda = Vector::Constant(1, 0.3);
  auto solver = MakeSolver(GetParam(), p);
  ASSERT_NE(solver, nullptr);

  // The constraint supplies the missing curvature, so K(0) has the right
  // inertia and the dense solver (which pivots) takes δ = 0. The sparse one
  // does not pivot and may meet the zero H(0, 0) as a pivot; δ_min is then
  // the price of the fixed ordering.
  KktStep step = SolveOrDie(solver.get(), p);
  if (GetParam() == LinearSolverType::DENSE_LDLT) {
    EXPECT_EQ(step.stats.regularization, 0.0);
  } else {
    EXPECT_LE(step.stats.regularization, 1e-8);
  }
  EXPECT_LE(RelativeResidual(p, step.stats.regularization, step), 1e-14);
  EXPECT_LE(RelativeError(step.Stacked(), ReferenceSolution(p, 0.0)), 1e-7);

  // Without it H is singular and δ_min is needed.
  p.active = {false};
  step = SolveOrDie(solver.get(), p);
  EXPECT_EQ(step.stats.regularization, 1e-8);
  EXPECT_EQ(step.stats.num_factorizations, 2);
  EXPECT_LE(RelativeResidual(p, 1e-8, step), 1e-13);
  EXPECT_NEAR(step.dx[0], -p.r_x[0] / 1e-8, 1e-12 * std::abs(p.r_x[0] / 1e-8));
}

// Pivots are judged against the scale of their own row of K, so a badly
// scaled but nonsingular matrix keeps δ = 0. The factorisations reorder the
// rows (the dense one by diagonal pivoting, the sparse one by AMD on the
// pattern), and a pivot compared with another row's scale would look like
// rounding error. Here every stored off-diagonal value is zero, so the
// pivots are exactly the diagonal, spread over 60 orders of magnitude,
// while the random pattern scrambles the sparse ordering.
TEST_P(KktSolverTest, BadlyScaledSystemIsNotMistakenForSingular) {
  const int n = 30;
  const int m = 10;
  std::mt19937 rng(75);
  std::vector<Eigen::Triplet<double>> h_triplets;
  std::vector<Eigen::Triplet<double>> j_triplets;
  Vector diagonal(n);
  for (int j = 0; j < n; ++j) {
    diagonal[j] = std::pow(10.0, Uniform(&rng, -30, 30));
    h_triplets.emplace_back(j, j, diagonal[j]);
    for (int i = j + 1; i < n; ++i) {
      if (Uniform(&rng, 0, 1) < 0.1) h_triplets.emplace_back(i, j, 0.0);
    }
    for (int i = 0; i < m; ++i) {
      if (Uniform(&rng, 0, 1) < 0.1) j_triplets.emplace_back(i, j, 0.0);
    }
  }
  KktProblem p;
  p.hessian = SparseMatrix(n, n);
  p.hessian.setFromTriplets(h_triplets.begin(), h_triplets.end());
  p.jacobian = SparseMatrix(m, n);
  p.jacobian.setFromTriplets(j_triplets.begin(), j_triplets.end());
  p.active.resize(m);
  for (int i = 0; i < m; ++i) p.active[i] = i % 2 == 0;
  // Decoupled rows are exact whatever μ, even far below the H scale.
  p.mu = 1e-15;
  p.r_x = RandomVector(n, &rng);
  p.r_lambda = RandomVector(m, &rng);
  auto solver = MakeSolver(GetParam(), p);
  ASSERT_NE(solver, nullptr);
  const KktStep step = SolveOrDie(solver.get(), p);
  EXPECT_EQ(step.stats.regularization, 0.0);
  EXPECT_EQ(step.stats.num_factorizations, 1);
  for (int j = 0; j < n; ++j) {
    EXPECT_NEAR(step.dx[j], -p.r_x[j] / diagonal[j],
                1e-15 * std::abs(p.r_x[j] / diagonal[j]));
  }
  for (int i = 0; i < m; ++i) {
    EXPECT_NEAR(step.dlambda[i], p.r_lambda[i] / p.mu,
                1e-15 * std::abs(p.r_lambda[i] / p.mu));
  }
}

// H indefinite but positive definite on the null space of the (active)
// constraints: with small μ the KKT matrix already has the right inertia,
// although it is not quasi-definite (the sparse factorisation does not
// pivot, so this exercises it beyond its comfort zone).
TEST_P(KktSolverTest, ConstraintsCanSupplyTheMissingCurvature) {
  for (unsigned seed = 70; seed < 75; ++seed) {
    SCOPED_TRACE(seed);
    std::mt19937 rng(seed);
    const int n = 6;
    const int m = 3;
    Eigen::HouseholderQR<MatrixXd> qr(RandomMatrix(n, n, &rng));
    const MatrixXd q = qr.householderQ();
    Vector eigenvalues(n);
    eigenvalues << -1.0, -0.5, 1.0, 2.0, 3.0, 4.0;
    // The first two constraint rows span the negative-curvature directions,
    // so H is positive definite on the null space of J.
    MatrixXd j(m, n);
    j.row(0) = q.col(0).transpose() + 0.1 * RandomMatrix(1, n, &rng);
    j.row(1) = q.col(1).transpose();
    j.row(2) = RandomMatrix(1, n, &rng);
    KktProblem p;
    p.hessian = LowerTriangle(q * eigenvalues.asDiagonal() * q.transpose());
    p.jacobian = AllEntries(j);
    p.active.assign(m, true);
    p.mu = 1e-6;
    p.r_x = RandomVector(n, &rng);
    p.r_lambda = RandomVector(m, &rng);
    auto solver = MakeSolver(GetParam(), p);
    ASSERT_NE(solver, nullptr);
    const KktStep step = SolveOrDie(solver.get(), p);
    EXPECT_EQ(step.stats.regularization, 0.0);
    EXPECT_LE(RelativeResidual(p, 0.0, step), 1e-12);
    EXPECT_LE(RelativeError(step.Stacked(), ReferenceSolution(p, 0.0)), 1e-9);
  }
}

TEST_P(KktSolverTest, TinyMuEqualityLikeSystemIsSolvedAccurately) {
  for (unsigned seed = 80; seed < 85; ++seed) {
    SCOPED_TRACE(seed);
    KktProblem p = MakeProblem(LinSpaced(8, 0.5, 5.0), 4, 1e-9, seed);
    p.active[2] = false;
    auto solver = MakeSolver(GetParam(), p);
    ASSERT_NE(solver, nullptr);
    const KktStep step = SolveOrDie(solver.get(), p);
    EXPECT_EQ(step.stats.regularization, 0.0);
    EXPECT_LE(RelativeResidual(p, 0.0, step), 1e-12);
    EXPECT_NEAR(step.dlambda[2], p.r_lambda[2] / p.mu,
                1e-13 * std::abs(p.r_lambda[2] / p.mu));
    // The active constraints are linearised almost exactly: J_A dx ≈ −r_λ
    // up to μ dλ.
    const Vector j_dx = MatrixXd(p.jacobian) * step.dx;
    for (int i : {0, 1, 3}) {
      EXPECT_NEAR(j_dx[i], -p.r_lambda[i], 1e-8);
    }
    const Vector reference = ReferenceSolution(p, 0.0);
    EXPECT_LE(RelativeError(step.dx, reference.head(p.n())), 1e-10);
    for (int i : {0, 1, 3}) {
      EXPECT_NEAR(step.dlambda[i], reference[p.n() + i],
                  1e-8 * (1 + std::abs(reference[p.n() + i])));
    }
  }
}

// Random sparse patterns with explicit zeros; the values (and the active
// set and μ) change between calls while the pattern stays fixed.
TEST_P(KktSolverTest, ValuesChangeBetweenCallsWithTheSamePattern) {
  const int n = 9;
  const int m = 4;
  std::mt19937 rng(90);
  std::vector<Eigen::Triplet<double>> h_pattern;
  std::vector<Eigen::Triplet<double>> j_pattern;
  for (int j = 0; j < n; ++j) {
    h_pattern.emplace_back(j, j, 0.0);
    for (int i = j + 1; i < n; ++i) {
      if (Uniform(&rng, 0, 1) < 0.3) h_pattern.emplace_back(i, j, 0.0);
    }
    for (int i = 0; i < m; ++i) {
      if (Uniform(&rng, 0, 1) < 0.4) j_pattern.emplace_back(i, j, 0.0);
    }
  }
  KktProblem p;
  p.hessian = SparseMatrix(n, n);
  p.hessian.setFromTriplets(h_pattern.begin(), h_pattern.end());
  p.jacobian = SparseMatrix(m, n);
  p.jacobian.setFromTriplets(j_pattern.begin(), j_pattern.end());

  // Values: some stored entries are exactly zero (probability 1/3); H is
  // made diagonally dominant.
  auto randomize = [&](KktProblem* q) {
    Vector off_sums = Vector::Zero(n);
    for (int c = 0; c < n; ++c) {
      for (SparseMatrix::InnerIterator it(q->hessian, c); it; ++it) {
        if (it.row() == c) continue;
        it.valueRef() =
            Uniform(&rng, 0, 1) < 1.0 / 3 ? 0.0 : Uniform(&rng, -1, 1);
        off_sums[c] += std::abs(it.value());
        off_sums[it.row()] += std::abs(it.value());
      }
    }
    for (int c = 0; c < n; ++c) {
      q->hessian.coeffRef(c, c) = off_sums[c] + Uniform(&rng, 0.1, 1.0);
      for (SparseMatrix::InnerIterator it(q->jacobian, c); it; ++it) {
        it.valueRef() =
            Uniform(&rng, 0, 1) < 1.0 / 3 ? 0.0 : Uniform(&rng, -2, 2);
      }
    }
    q->active.resize(m);
    for (int i = 0; i < m; ++i) q->active[i] = Uniform(&rng, 0, 1) < 0.7;
    q->mu = std::pow(10.0, Uniform(&rng, -6, 0));
    q->r_x = RandomVector(n, &rng);
    q->r_lambda = RandomVector(m, &rng);
  };
  const SparseMatrix h_pattern_copy = p.hessian;
  auto solver = MakeSolver(GetParam(), p);  // Created with all-zero values.
  ASSERT_NE(solver, nullptr);
  for (int call = 0; call < 5; ++call) {
    SCOPED_TRACE(call);
    randomize(&p);
    ASSERT_EQ(p.hessian.nonZeros(), h_pattern_copy.nonZeros());
    const KktStep step = SolveOrDie(solver.get(), p);
    EXPECT_EQ(step.stats.regularization, 0.0);
    EXPECT_LE(RelativeResidual(p, 0.0, step), 1e-12);
    EXPECT_LE(RelativeError(step.Stacked(), ReferenceSolution(p, 0.0)), 1e-10);
  }
}

TEST_P(KktSolverTest, ReportsErrors) {
  KktProblem p = MakeProblem(LinSpaced(5, 1.0, 2.0), 2, 0.1, 100);
  auto solver = MakeSolver(GetParam(), p);
  ASSERT_NE(solver, nullptr);
  Vector dx;
  Vector dlambda;
  KktSolveStats stats;
  std::string error;

  // A different pattern.
  SparseMatrix pruned = p.jacobian;
  pruned.coeffRef(0, 0) = 0.0;
  pruned.prune(0.0);
  EXPECT_FALSE(solver->Solve(p.hessian, pruned, p.active, p.mu, p.r_x,
                             p.r_lambda, &dx, &dlambda, &stats, &error));
  EXPECT_NE(error.find("pattern"), std::string::npos) << error;

  error.clear();
  EXPECT_FALSE(solver->Solve(p.hessian, p.jacobian, {true}, p.mu, p.r_x,
                             p.r_lambda, &dx, &dlambda, &stats, &error));
  EXPECT_FALSE(error.empty());

  error.clear();
  EXPECT_FALSE(solver->Solve(p.hessian, p.jacobian, p.active, 0.0, p.r_x,
                             p.r_lambda, &dx, &dlambda, &stats, &error));
  EXPECT_NE(error.find("mu"), std::string::npos) << error;

  error.clear();
  Vector bad_r_x = p.r_x;
  bad_r_x[1] = std::nan("");
  EXPECT_FALSE(solver->Solve(p.hessian, p.jacobian, p.active, p.mu, bad_r_x,
                             p.r_lambda, &dx, &dlambda, &stats, &error));
  EXPECT_NE(error.find("finite"), std::string::npos) << error;
}

TEST_P(KktSolverTest, FailsWhenMaxRegularizationIsTooSmall) {
  Vector eigenvalues(5);
  eigenvalues << -5.0, 1.0, 2.0, 3.0, 4.0;
  KktProblem p = MakeProblem(eigenvalues, 2, 0.1, 110);
  p.active.assign(2, false);
  KktSolverOptions options;
  options.max_regularization = 1.0;
  auto solver = MakeSolver(GetParam(), p, options);
  ASSERT_NE(solver, nullptr);
  Vector dx;
  Vector dlambda;
  KktSolveStats stats;
  std::string error;
  EXPECT_FALSE(solver->Solve(p.hessian, p.jacobian, p.active, p.mu, p.r_x,
                             p.r_lambda, &dx, &dlambda, &stats, &error));
  EXPECT_NE(error.find("inertia"), std::string::npos) << error;
  EXPECT_EQ(stats.num_factorizations, 6);  // 0, 1e-8, ..., 1.

  // A failed solve leaves no state: the next one starts again from δ = 0.
  const KktProblem definite = MakeProblem(LinSpaced(5, 1.0, 2.0), 2, 0.1, 111);
  const KktStep step = SolveOrDie(solver.get(), definite);
  EXPECT_EQ(step.stats.regularization, 0.0);
  EXPECT_EQ(step.stats.num_factorizations, 1);
}

TEST(KktSolverCreateTest, RejectsBadInput) {
  const KktProblem p = MakeProblem(LinSpaced(4, 1.0, 2.0), 2, 0.1, 120);
  std::string error;
  KktSolverOptions options;
  options.type = LinearSolverType::AUTO;
  EXPECT_EQ(KktSolver::Create(options, p.hessian, p.jacobian, &error), nullptr);
  EXPECT_FALSE(error.empty());

  options.type = LinearSolverType::SPARSE_LDLT;
  const SparseMatrix full = AllEntries(MatrixXd::Identity(4, 4));
  SparseMatrix upper = full;
  upper.coeffRef(0, 3) = 1.0;
  error.clear();
  EXPECT_EQ(KktSolver::Create(options, upper, p.jacobian, &error), nullptr);
  EXPECT_NE(error.find("lower triangle"), std::string::npos) << error;

  error.clear();
  EXPECT_EQ(KktSolver::Create(options, p.hessian, SparseMatrix(2, 3), &error),
            nullptr);
  EXPECT_FALSE(error.empty());
}

// The system for another active set, solved with the last factorisation as
// a preconditioner, matches a direct solve of that system at the same δ.
TEST_P(KktSolverTest, SolveWithLastFactorizationMatchesADirectSolve) {
  Vector eigenvalues(8);
  eigenvalues << 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0;
  KktProblem p = MakeProblem(eigenvalues, 5, 0.05, 70);
  p.active = {true, false, true, false, true};
  auto solver = MakeSolver(GetParam(), p);
  ASSERT_NE(solver, nullptr);
  KktStep step;
  // Nothing factored yet.
  EXPECT_FALSE(solver->SolveWithLastFactorization(
      p.hessian, p.jacobian, p.active, p.mu, p.r_x, p.r_lambda, 10, &step.dx,
      &step.dlambda));
  SolveOrDie(solver.get(), p);
  const double delta = solver->last_factorization_regularization();

  KktProblem other = p;
  // Three rows changed: K changes in those rows and columns, a change of
  // rank at most 2·3, so GMRES ends within 2·3 + 1 iterations.
  other.active = {false, true, true, true, true};
  other.r_x = 2.0 * p.r_x;
  other.r_lambda = -p.r_lambda;
  ASSERT_TRUE(solver->SolveWithLastFactorization(
      other.hessian, other.jacobian, other.active, other.mu, other.r_x,
      other.r_lambda, 2 * 3 + 1, &step.dx, &step.dlambda));
  EXPECT_LE(RelativeError(step.Stacked(), ReferenceSolution(other, delta)),
            1e-12);
  EXPECT_LE(RelativeResidual(other, delta, step), 1e-12);

  // Too few GMRES iterations for that change: refused, not guessed.
  KktStep short_step;
  EXPECT_FALSE(solver->SolveWithLastFactorization(
      other.hessian, other.jacobian, other.active, other.mu, other.r_x,
      other.r_lambda, 1, &short_step.dx, &short_step.dlambda));
}

// ‖K(δ)‖∞ from H's lower triangle, the masked J and μ, against the dense
// matrix; with a row of J inactive and an off-diagonal H entry that stands
// for two.
TEST(KktInfNormTest, MatchesTheDenseMatrix) {
  for (unsigned seed = 90; seed < 95; ++seed) {
    SCOPED_TRACE(seed);
    KktProblem p = MakeProblem(LinSpaced(7, -2.0, 5.0), 3, 1e-3, seed);
    p.active[1] = false;
    Vector mask(3);
    for (int i = 0; i < 3; ++i) mask[i] = p.active[i] ? 1.0 : 0.0;
    // Large enough to flip the sign of H's diagonal entries near −2.
    const double delta = 3.0;
    Vector row_sums;
    const double norm =
        KktInfNorm(p.hessian, p.jacobian, mask, p.mu, delta, &row_sums);
    const MatrixXd k = DenseKkt(p, delta);
    EXPECT_NEAR(norm, k.cwiseAbs().rowwise().sum().maxCoeff(), 1e-12 * norm);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Types, KktSolverTest,
    ::testing::Values(LinearSolverType::DENSE_LDLT,
                      LinearSolverType::SPARSE_LDLT,
                      LinearSolverType::SPARSE_CHOLESKY,
                      LinearSolverType::SPARSE_SCHUR),
    [](const ::testing::TestParamInfo<LinearSolverType>& param_info) {
      return std::string(ToString(param_info.param));
    });

}  // namespace
}  // namespace proxnlp::internal
