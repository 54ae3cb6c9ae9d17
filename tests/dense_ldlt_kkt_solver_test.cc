// The dense LDLᵀ KKT solver on what is particular to it: Eigen's 1×1
// diagonal pivoting can break down on a K(0) with the wanted inertia, and
// the Cholesky factor of the condensed matrix then decides and solves.
#include "dense_ldlt_kkt_solver.h"

#include <memory>

#include "Eigen/Dense"
#include "gtest/gtest.h"
#include "kkt_solver.h"
#include "kkt_test_utils.h"

namespace proxnlp::internal {
namespace {

using Eigen::MatrixXd;
using Eigen::Vector3d;

std::unique_ptr<KktSolver> MakeDense(const KktProblem& p) {
  KktSolverOptions options;
  options.type = LinearSolverType::DENSE_LDLT;
  return CreateDenseLdltKktSolver(options, p.hessian, p.jacobian);
}

// TP 28's structure: H positive semidefinite with a null direction that the
// constraint fixes, so K(0) is regular with the right inertia although
// Eigen's 1×1-pivoted LDLᵀ of K(0) meets a zero pivot.
KktProblem ConstraintFixesTheNullDirectionOfH() {
  MatrixXd h(3, 3);
  h << 2.0, 2.0, 0.0,  //
      2.0, 4.0, 2.0,   //
      0.0, 2.0, 2.0;   // null direction (1, −1, 1)
  MatrixXd j(1, 3);
  j << 1.0, 2.0, 3.0;  // J (1, −1, 1)ᵀ = 2 ≠ 0
  KktProblem p;
  p.hessian = LowerTriangle(h);
  p.jacobian = AllEntries(j);
  p.active = {true};
  p.mu = 1e-2;
  p.r_x = Vector3d(1.0, -2.0, 0.5);
  p.r_lambda = Vector::Constant(1, 0.3);
  return p;
}

// The solver then decides by the Cholesky factor of H + J_AᵀJ_A/μ, and
// takes the exact step at δ = 0.
TEST(DenseLdltKktSolver, TakesDeltaZeroWhenTheLdltBreaksDownOnARegularK) {
  KktProblem p = ConstraintFixesTheNullDirectionOfH();
  auto solver = MakeDense(p);
  ASSERT_NE(solver, nullptr);
  const KktStep step = SolveOrDie(solver.get(), p);
  EXPECT_EQ(step.stats.regularization, 0.0);
  EXPECT_EQ(step.stats.num_factorizations, 1);
  EXPECT_LE(RelativeError(step.Stacked(), ReferenceSolution(p, 0.0)), 1e-12);
  EXPECT_LE(RelativeResidual(p, 0.0, step), 1e-14);
  // With the constraint inactive, K(0) is singular: δ is needed.
  p.active = {false};
  const KktStep inactive = SolveOrDie(solver.get(), p);
  EXPECT_GT(inactive.stats.regularization, 0.0);
}

// The factorisation kept is then the Cholesky factor of S, and applying it
// must still apply K(0)⁻¹, through the condensed system.
TEST(DenseLdltKktSolver, TheCondensedFactorAppliesTheInverseOfK) {
  const KktProblem p = ConstraintFixesTheNullDirectionOfH();
  auto solver = MakeDense(p);
  ASSERT_NE(solver, nullptr);
  SolveOrDie(solver.get(), p);
  ASSERT_EQ(solver->last_factorization_regularization(), 0.0);
  Vector z(4);
  z << 0.5, -1.0, 2.0, 0.25;
  const Vector expected = DenseKkt(p, 0.0).fullPivLu().solve(z);
  ASSERT_TRUE(solver->ApplyLastFactorization(p.jacobian, &z));
  EXPECT_LE(RelativeError(z, expected), 1e-12);
}

}  // namespace
}  // namespace proxnlp::internal
