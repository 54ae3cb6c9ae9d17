// KktSolver's factory and the helpers shared by every solver: argument
// checks, the product with K(δ), and the GMRES re-solve with the last
// factorisation. The solvers themselves: dense_ldlt_kkt_solver.h,
// sparse_ldlt_kkt_solver.h and condensed_kkt_solver.h, all run by the
// driver of kkt_solver_base.h.

#include "kkt_solver.h"

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "Eigen/SparseCore"
#include "condensed_kkt_solver.h"
#include "dense_ldlt_kkt_solver.h"
#include "preconditioned_gmres.h"
#include "schur_kkt_solver.h"
#include "sparse_ldlt_kkt_solver.h"

namespace proxnlp::internal {
namespace {

// Row indices must increase strictly within each column: the sparse solver
// builds K's columns by concatenation and needs them sorted, and a repeated
// index would be a duplicate entry.
bool HasSortedColumns(const SparseMatrix& matrix) {
  for (int j = 0; j < matrix.cols(); ++j) {
    Eigen::Index previous = -1;
    for (SparseMatrix::InnerIterator it(matrix, j); it; ++it) {
      if (it.row() <= previous) return false;
      previous = it.row();
    }
  }
  return true;
}

bool AllFinite(const SparseMatrix& matrix) {
  for (int j = 0; j < matrix.outerSize(); ++j) {
    for (SparseMatrix::InnerIterator it(matrix, j); it; ++it) {
      if (!std::isfinite(it.value())) return false;
    }
  }
  return true;
}

bool ValidateOptions(const KktSolverOptions& options, std::string* error) {
  if (options.type != LinearSolverType::DENSE_LDLT &&
      options.type != LinearSolverType::SPARSE_LDLT &&
      options.type != LinearSolverType::SPARSE_CHOLESKY &&
      options.type != LinearSolverType::SPARSE_SCHUR) {
    *error = std::string("KktSolver: unsupported linear solver type ") +
             ToString(options.type) + " (AUTO must be resolved before).";
    return false;
  }
  if (!(options.min_regularization > 0.0) ||
      !(options.max_regularization >= options.min_regularization)) {
    *error = "KktSolver: need 0 < min_regularization <= max_regularization.";
    return false;
  }
  if (!(options.regularization_increase_factor > 1.0) ||
      !(options.first_regularization_increase_factor > 1.0)) {
    *error = "KktSolver: the regularization increase factors must be > 1.";
    return false;
  }
  if (options.max_num_refinement_steps < 0 ||
      !(options.refinement_relative_tolerance >= 0.0) ||
      !(options.pivot_relative_tolerance >= 0.0)) {
    *error =
        "KktSolver: max_num_refinement_steps, refinement_relative_tolerance "
        "and pivot_relative_tolerance must be non-negative.";
    return false;
  }
  return true;
}

}  // namespace

bool ValidateKktSolveArguments(int n, int m, const SparseMatrix& hessian,
                               const SparseMatrix& jacobian,
                               const std::vector<bool>& active, double mu,
                               const Vector& r_x, const Vector& r_lambda,
                               const Vector* dx, const Vector* dlambda,
                               std::string* error) {
  if (dx == nullptr || dlambda == nullptr) {
    *error = "KktSolver: dx and dlambda must not be null.";
    return false;
  }
  if (static_cast<int>(active.size()) != m || r_x.size() != n ||
      r_lambda.size() != m) {
    *error = "KktSolver: expected active and r_lambda of size " +
             std::to_string(m) + " and r_x of size " + std::to_string(n) +
             ", got " + std::to_string(active.size()) + ", " +
             std::to_string(r_lambda.size()) + " and " +
             std::to_string(r_x.size()) + ".";
    return false;
  }
  // μ > 0 is what makes the (2,2) block definite; it is not needed when
  // there are no constraints.
  if (m > 0 && !(mu > 0.0 && std::isfinite(mu))) {
    *error = "KktSolver: mu must be positive and finite, got " +
             std::to_string(mu) + ".";
    return false;
  }
  if (!AllFinite(hessian) || !AllFinite(jacobian) || !r_x.allFinite() ||
      !r_lambda.allFinite()) {
    *error = "KktSolver: the Hessian, Jacobian or residuals are not finite.";
    return false;
  }
  return true;
}

void MultiplyKkt(const SparseMatrix& hessian, const SparseMatrix& jacobian,
                 const Vector& mask, double mu, double delta, const Vector& v,
                 Vector* out) {
  const int n = static_cast<int>(hessian.cols());
  const int m = static_cast<int>(jacobian.rows());
  const auto v_x = v.head(n);
  const auto v_lambda = v.tail(m);
  out->resize(n + m);
  out->head(n).noalias() = hessian.selfadjointView<Eigen::Lower>() * v_x;
  out->head(n) += delta * v_x;
  if (m == 0) return;
  out->head(n).noalias() += jacobian.transpose() * mask.cwiseProduct(v_lambda);
  out->tail(m) = mask.cwiseProduct(jacobian * v_x) - mu * v_lambda;
}

bool KktSolver::SolveWithLastFactorization(
    const SparseMatrix& hessian, const SparseMatrix& jacobian,
    const std::vector<bool>& active, double mu, const Vector& r_x,
    const Vector& r_lambda, int max_iterations, Vector* dx, Vector* dlambda) {
  const int n = static_cast<int>(hessian.cols());
  const int m = static_cast<int>(jacobian.rows());
  // Sizes only: H and J are those the last Solve validated in full
  // (ValidateKktSolveArguments), and this runs once per active-set round.
  if (static_cast<int>(active.size()) != m || r_x.size() != n ||
      r_lambda.size() != m || !(mu > 0.0 || m == 0)) {
    return false;
  }
  Vector mask(m);
  for (int i = 0; i < m; ++i) mask[i] = active[i] ? 1.0 : 0.0;
  const double delta = last_factorization_regularization();
  Vector rhs(n + m);
  rhs << r_x, r_lambda;
  auto multiply = [&](const Vector& v, Vector* out) {
    MultiplyKkt(hessian, jacobian, mask, mu, delta, v, out);
  };
  auto precondition = [&](Vector* v) {
    return ApplyLastFactorization(jacobian, v);
  };
  Vector solution;
  const GmresResult gmres = SolveWithPreconditionedGmres(
      multiply, precondition, -rhs, max_iterations, 1e-13, &solution);
  if (gmres.num_iterations == 0 || !solution.allFinite()) return false;
  Vector residual;
  multiply(solution, &residual);
  residual += rhs;
  const double residual_norm = residual.lpNorm<Eigen::Infinity>();
  const double scale = 1.0 + rhs.lpNorm<Eigen::Infinity>();
  // The acceptance test of the condensed solver.
  if (!(residual_norm <= 1e-10 * scale)) return false;
  *dx = solution.head(n);
  *dlambda = solution.tail(m);
  return true;
}

std::unique_ptr<KktSolver> KktSolver::Create(const KktSolverOptions& options,
                                             const SparseMatrix& hessian,
                                             const SparseMatrix& jacobian,
                                             std::string* error) {
  if (!ValidateOptions(options, error)) return nullptr;
  if (hessian.rows() != hessian.cols() || jacobian.cols() != hessian.cols()) {
    *error =
        "KktSolver: expected a square Hessian and a Jacobian with as "
        "many columns, got " +
        std::to_string(hessian.rows()) + "x" + std::to_string(hessian.cols()) +
        " and " + std::to_string(jacobian.rows()) + "x" +
        std::to_string(jacobian.cols()) + ".";
    return nullptr;
  }
  if (!HasSortedColumns(hessian) || !HasSortedColumns(jacobian)) {
    *error =
        "KktSolver: the Hessian and Jacobian must not have duplicate "
        "entries (row indices must increase within each column).";
    return nullptr;
  }
  for (int j = 0; j < hessian.cols(); ++j) {
    for (SparseMatrix::InnerIterator it(hessian, j); it; ++it) {
      if (it.row() < j) {
        *error =
            "KktSolver: the Hessian must hold only its lower triangle; "
            "found entry (" +
            std::to_string(it.row()) + ", " + std::to_string(j) + ").";
        return nullptr;
      }
    }
  }
  if (options.type == LinearSolverType::DENSE_LDLT) {
    return CreateDenseLdltKktSolver(options, hessian, jacobian);
  }
  if (options.type == LinearSolverType::SPARSE_CHOLESKY) {
    return CreateCondensedKktSolver(options, hessian, jacobian, error);
  }
  if (options.type == LinearSolverType::SPARSE_SCHUR) {
    return CreateSchurKktSolver(options, hessian, jacobian, error);
  }
  return CreateSparseLdltKktSolver(options, hessian, jacobian, error);
}

}  // namespace proxnlp::internal
