// The sparse LDLᵀ KKT solver on what is particular to it: a large sparse
// system factored in its fixed pattern, new values in that pattern.
#include "sparse_ldlt_kkt_solver.h"

#include <algorithm>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "Eigen/SparseCholesky"
#include "Eigen/SparseCore"
#include "gtest/gtest.h"
#include "kkt_solver.h"
#include "kkt_test_utils.h"

namespace proxnlp::internal {
namespace {

std::unique_ptr<KktSolver> MakeSparse(const KktProblem& p) {
  KktSolverOptions options;
  options.type = LinearSolverType::SPARSE_LDLT;
  std::string error;
  auto solver =
      CreateSparseLdltKktSolver(options, p.hessian, p.jacobian, &error);
  EXPECT_NE(solver, nullptr) << error;
  return solver;
}

// Banded n = 2000 problem, checked against the condensed (Schur complement)
// system (H + J_AᵀJ_A/μ) dx = −(r_x + J_Aᵀ r_λ/μ), dλ = (J_A dx + r_λ)/μ,
// solved independently with a sparse Cholesky.
TEST(SparseLdltKktSolver, LargeBandedProblem) {
  const int n = 2000;
  const int m = 500;
  const int bandwidth = 3;
  std::mt19937 rng(130);
  std::vector<Eigen::Triplet<double>> h_triplets;
  std::vector<Eigen::Triplet<double>> j_triplets;
  for (int j = 0; j < n; ++j) {
    h_triplets.emplace_back(j, j, 2 * bandwidth * 0.5 + Uniform(&rng, 0.1, 1));
    for (int i = j + 1; i <= std::min(n - 1, j + bandwidth); ++i) {
      h_triplets.emplace_back(i, j, Uniform(&rng, -0.5, 0.5));
    }
  }
  for (int i = 0; i < m; ++i) {
    for (int c : {4 * i, 4 * i + 1, (4 * i + 7) % n}) {
      j_triplets.emplace_back(i, c, Uniform(&rng, -1, 1));
    }
  }
  KktProblem p;
  p.hessian = SparseMatrix(n, n);
  p.hessian.setFromTriplets(h_triplets.begin(), h_triplets.end());
  p.jacobian = SparseMatrix(m, n);
  p.jacobian.setFromTriplets(j_triplets.begin(), j_triplets.end());
  p.mu = 1e-4;

  auto solver = MakeSparse(p);
  ASSERT_NE(solver, nullptr);
  for (int call = 0; call < 2; ++call) {
    SCOPED_TRACE(call);
    p.active.resize(m);
    for (int i = 0; i < m; ++i) p.active[i] = Uniform(&rng, 0, 1) < 0.8;
    p.r_x = RandomVector(n, &rng);
    p.r_lambda = RandomVector(m, &rng);
    if (call == 1) {  // New values, same pattern.
      for (int c = 0; c < n; ++c) {
        for (SparseMatrix::InnerIterator it(p.jacobian, c); it; ++it) {
          it.valueRef() *= Uniform(&rng, 0.5, 2.0);
        }
      }
    }
    const KktStep step = SolveOrDie(solver.get(), p);
    EXPECT_EQ(step.stats.regularization, 0.0);
    EXPECT_EQ(step.stats.num_factorizations, 1);

    Vector mask(m);
    for (int i = 0; i < m; ++i) mask[i] = p.active[i] ? 1.0 : 0.0;
    const SparseMatrix j_a = mask.asDiagonal() * p.jacobian;
    const SparseMatrix h_full =
        SparseMatrix(p.hessian.selfadjointView<Eigen::Lower>());
    const SparseMatrix condensed =
        h_full + SparseMatrix(j_a.transpose() * j_a) / p.mu;
    Eigen::SimplicialLLT<SparseMatrix> llt(condensed);
    ASSERT_EQ(llt.info(), Eigen::Success);
    const Vector dx = llt.solve(-(p.r_x + j_a.transpose() * p.r_lambda / p.mu));
    const Vector dlambda = (j_a * dx + p.r_lambda) / p.mu;
    EXPECT_LE(RelativeError(step.dx, dx), 1e-9);
    EXPECT_LE(RelativeError(step.dlambda, dlambda), 1e-9);

    const Vector rhs = p.Rhs();
    Vector residual(n + m);
    residual << h_full * step.dx + j_a.transpose() * step.dlambda + p.r_x,
        j_a * step.dx - p.mu * step.dlambda + p.r_lambda;
    EXPECT_LE(residual.lpNorm<Eigen::Infinity>(),
              1e-12 * (1 + rhs.lpNorm<Eigen::Infinity>()));
  }
}

}  // namespace
}  // namespace proxnlp::internal
