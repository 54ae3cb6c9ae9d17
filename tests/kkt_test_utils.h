// KKT systems for the KKT solver tests, with dense reference solutions and
// residuals.

#ifndef PROXNLP_TESTS_KKT_TEST_UTILS_H_
#define PROXNLP_TESTS_KKT_TEST_UTILS_H_

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "Eigen/Dense"
#include "Eigen/SparseCore"
#include "gtest/gtest.h"
#include "kkt_solver.h"
#include "proxnlp/types.h"

namespace proxnlp::internal {

// One instance of the KKT system, with H given densely (symmetric) so that
// references can be computed independently of the solver's assembly.
struct KktProblem {
  SparseMatrix hessian;  // Lower triangle of H (pattern may hold zeros).
  SparseMatrix jacobian;
  std::vector<bool> active;
  double mu = 1.0;
  Vector r_x;
  Vector r_lambda;

  int n() const { return static_cast<int>(hessian.cols()); }
  int m() const { return static_cast<int>(jacobian.rows()); }
  Vector Rhs() const {
    Vector rhs(n() + m());
    rhs << r_x, r_lambda;
    return rhs;
  }
};

struct KktStep {
  Vector dx;
  Vector dlambda;
  KktSolveStats stats;
  Vector Stacked() const {
    Vector s(dx.size() + dlambda.size());
    s << dx, dlambda;
    return s;
  }
};

inline double Uniform(std::mt19937* rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(*rng);
}

inline Vector RandomVector(int size, std::mt19937* rng) {
  Vector v(size);
  for (int i = 0; i < size; ++i) v[i] = Uniform(rng, -1.0, 1.0);
  return v;
}

inline Eigen::MatrixXd RandomMatrix(int rows, int cols, std::mt19937* rng) {
  Eigen::MatrixXd a(rows, cols);
  for (int j = 0; j < cols; ++j) {
    for (int i = 0; i < rows; ++i) a(i, j) = Uniform(rng, -1.0, 1.0);
  }
  return a;
}

// Random orthogonal Q, so that Q diag(eigenvalues) Qᵀ has known spectrum.
inline Eigen::MatrixXd SymmetricWithEigenvalues(const Vector& eigenvalues,
                                                std::mt19937* rng) {
  const int n = static_cast<int>(eigenvalues.size());
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(RandomMatrix(n, n, rng));
  const Eigen::MatrixXd q = qr.householderQ();
  return q * eigenvalues.asDiagonal() * q.transpose();
}

// The lower triangle of the dense symmetric `h`, every entry stored
// (including exact zeros).
inline SparseMatrix LowerTriangle(const Eigen::MatrixXd& h) {
  std::vector<Eigen::Triplet<double>> triplets;
  for (int j = 0; j < h.cols(); ++j) {
    for (int i = j; i < h.rows(); ++i) triplets.emplace_back(i, j, h(i, j));
  }
  SparseMatrix lower(h.rows(), h.cols());
  lower.setFromTriplets(triplets.begin(), triplets.end());
  return lower;
}

inline SparseMatrix AllEntries(const Eigen::MatrixXd& a) {
  std::vector<Eigen::Triplet<double>> triplets;
  for (int j = 0; j < a.cols(); ++j) {
    for (int i = 0; i < a.rows(); ++i) triplets.emplace_back(i, j, a(i, j));
  }
  SparseMatrix s(a.rows(), a.cols());
  s.setFromTriplets(triplets.begin(), triplets.end());
  return s;
}

// Dense K(δ) = [[H + δI, J_Aᵀ], [J_A, −μI]] built from the problem.
inline Eigen::MatrixXd DenseKkt(const KktProblem& p, double delta) {
  const int n = p.n();
  const int m = p.m();
  const Eigen::MatrixXd lower = Eigen::MatrixXd(p.hessian);
  Eigen::MatrixXd h = lower + lower.transpose();
  h.diagonal() = lower.diagonal();
  Eigen::MatrixXd j_a = Eigen::MatrixXd(p.jacobian);
  for (int i = 0; i < m; ++i) {
    if (!p.active[i]) j_a.row(i).setZero();
  }
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n + m, n + m);
  k.topLeftCorner(n, n) = h + delta * Eigen::MatrixXd::Identity(n, n);
  k.bottomLeftCorner(m, n) = j_a;
  k.topRightCorner(n, m) = j_a.transpose();
  k.bottomRightCorner(m, m) = -p.mu * Eigen::MatrixXd::Identity(m, m);
  return k;
}

inline Vector ReferenceSolution(const KktProblem& p, double delta) {
  return DenseKkt(p, delta).fullPivLu().solve(-p.Rhs());
}

// ‖K(δ)·step + rhs‖∞ / (1 + ‖rhs‖∞).
inline double RelativeResidual(const KktProblem& p, double delta,
                               const KktStep& step) {
  const Vector rhs = p.Rhs();
  const Vector residual = DenseKkt(p, delta) * step.Stacked() + rhs;
  return residual.lpNorm<Eigen::Infinity>() /
         (1.0 + rhs.lpNorm<Eigen::Infinity>());
}

inline double RelativeError(const Vector& actual, const Vector& expected) {
  return (actual - expected).lpNorm<Eigen::Infinity>() /
         (1.0 + expected.lpNorm<Eigen::Infinity>());
}

// Small dense-pattern problem with H = Q diag(eigenvalues) Qᵀ and random J.
inline KktProblem MakeProblem(const Vector& eigenvalues, int m, double mu,
                              unsigned seed) {
  std::mt19937 rng(seed);
  const int n = static_cast<int>(eigenvalues.size());
  KktProblem p;
  p.hessian = LowerTriangle(SymmetricWithEigenvalues(eigenvalues, &rng));
  p.jacobian = AllEntries(RandomMatrix(m, n, &rng));
  p.active.assign(m, true);
  p.mu = mu;
  p.r_x = RandomVector(n, &rng);
  p.r_lambda = RandomVector(m, &rng);
  return p;
}

inline Vector LinSpaced(int size, double lo, double hi) {
  return Vector::LinSpaced(size, lo, hi);
}

inline std::unique_ptr<KktSolver> MakeSolver(LinearSolverType type,
                                             const KktProblem& p,
                                             KktSolverOptions options = {}) {
  options.type = type;
  std::string error;
  std::unique_ptr<KktSolver> solver =
      KktSolver::Create(options, p.hessian, p.jacobian, &error);
  EXPECT_NE(solver, nullptr) << error;
  return solver;
}

// Solves, expecting success.
inline KktStep SolveOrDie(KktSolver* solver, const KktProblem& p) {
  KktStep step;
  std::string error;
  const bool ok =
      solver->Solve(p.hessian, p.jacobian, p.active, p.mu, p.r_x, p.r_lambda,
                    &step.dx, &step.dlambda, &step.stats, &error);
  EXPECT_TRUE(ok) << error;
  EXPECT_EQ(step.dx.size(), p.n());
  EXPECT_EQ(step.dlambda.size(), p.m());
  if (!ok) {
    // Keep the caller's checks failing instead of reading out of bounds.
    step.dx = Vector::Constant(p.n(), std::nan(""));
    step.dlambda = Vector::Constant(p.m(), std::nan(""));
  }
  return step;
}

}  // namespace proxnlp::internal

#endif  // PROXNLP_TESTS_KKT_TEST_UTILS_H_
