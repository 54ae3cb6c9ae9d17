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
#include "all_finite.h"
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

bool AllEntriesFinite(const SparseMatrix& matrix) {
  if (matrix.isCompressed()) {
    return AllFinite(matrix.valuePtr(), matrix.nonZeros());
  }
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
  if (!AllEntriesFinite(hessian) || !AllEntriesFinite(jacobian) ||
      !r_x.allFinite() || !r_lambda.allFinite()) {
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
  // By hand, one pass over each pattern: Eigen's sparse products would
  // evaluate the masked operands into temporaries. The sums run in the
  // order of Eigen's kernels, so that the rounding is theirs.
  out->setZero(n + m);
  double* out_x = out->data();
  double* out_lambda = out->data() + n;
  const double* v_x = v.data();
  const double* v_lambda = v.data() + n;
  // H v from H's lower triangle: entry (i, j), i > j, stands for (j, i).
  for (int j = 0; j < n; ++j) {
    SparseMatrix::InnerIterator it(hessian, j);
    while (it && it.row() < j) ++it;
    if (it && it.row() == j) {
      out_x[j] += it.value() * v_x[j];
      ++it;
    }
    double column_sum = 0.0;
    for (; it; ++it) {
      const int i = static_cast<int>(it.row());
      column_sum += it.value() * v_x[i];
      out_x[i] += it.value() * v_x[j];
    }
    out_x[j] += column_sum;
  }
  for (int j = 0; j < n; ++j) out_x[j] += delta * v_x[j];
  if (m == 0) return;
  // J_Aᵀ v_λ and J v_x in one pass over J (each sum still in Eigen's
  // order), then J v_x masked, less μ v_λ.
  for (int j = 0; j < n; ++j) {
    double row_sum = 0.0;
    for (SparseMatrix::InnerIterator it(jacobian, j); it; ++it) {
      const int i = static_cast<int>(it.row());
      row_sum += it.value() * (mask[i] * v_lambda[i]);
      out_lambda[i] += it.value() * v_x[j];
    }
    out_x[j] += row_sum;
  }
  for (int i = 0; i < m; ++i) {
    out_lambda[i] = mask[i] * out_lambda[i] - mu * v_lambda[i];
  }
}

void KktSolver::ReserveLastFactorizationSolves(int n, int m,
                                               int max_iterations) {
  GmresSolveWorkspace& w = gmres_solve_;
  w.mask.resize(m);
  for (Vector* v : {&w.rhs, &w.solution, &w.residual}) v->resize(n + m);
  ReserveGmres(n + m, max_iterations, &w.gmres);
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
  GmresSolveWorkspace& w = gmres_solve_;
  Vector& mask = w.mask;
  mask.resize(m);
  for (int i = 0; i < m; ++i) mask[i] = active[i] ? 1.0 : 0.0;
  const double delta = last_factorization_regularization();
  Vector& rhs = w.rhs;
  rhs.resize(n + m);
  rhs.head(n) = -r_x;
  rhs.tail(m) = -r_lambda;
  auto multiply = [&](const Vector& v, Vector* out) {
    MultiplyKkt(hessian, jacobian, mask, mu, delta, v, out);
  };
  auto precondition = [&](Vector* v) {
    return ApplyLastFactorization(jacobian, v);
  };
  // rhs holds −(r_x, r_λ), the right-hand side of K z = −r.
  Vector& solution = w.solution;
  const GmresResult gmres =
      SolveWithPreconditionedGmres(multiply, precondition, rhs, max_iterations,
                                   1e-13, &solution, &w.gmres);
  if (gmres.num_iterations == 0 || !solution.allFinite()) return false;
  Vector& residual = w.residual;
  multiply(solution, &residual);
  residual -= rhs;
  const double residual_norm = residual.lpNorm<Eigen::Infinity>();
  const double scale = 1.0 + rhs.lpNorm<Eigen::Infinity>();
  // The acceptance test of the condensed solver.
  if (!(residual_norm <= 1e-10 * scale)) return false;
  *dx = solution.head(n);
  *dlambda = solution.tail(m);
  return true;
}

double KktInfNorm(const SparseMatrix& hessian, const SparseMatrix& jacobian,
                  const Vector& mask, double mu, double delta,
                  Vector* row_sums) {
  const int n = static_cast<int>(hessian.cols());
  const int m = static_cast<int>(jacobian.rows());
  row_sums->setZero(n + m);
  double* x_sums = row_sums->data();
  double* lambda_sums = row_sums->data() + n;
  for (int j = 0; j < n; ++j) {
    double diagonal = delta;
    for (SparseMatrix::InnerIterator it(hessian, j); it; ++it) {
      const int i = static_cast<int>(it.row());
      if (i == j) {
        diagonal += it.value();
      } else if (i > j) {
        x_sums[i] += std::abs(it.value());
        x_sums[j] += std::abs(it.value());
      }
    }
    x_sums[j] += std::abs(diagonal);
  }
  for (int j = 0; j < n; ++j) {
    for (SparseMatrix::InnerIterator it(jacobian, j); it; ++it) {
      const int i = static_cast<int>(it.row());
      x_sums[j] += mask[i] * std::abs(it.value());
      lambda_sums[i] += mask[i] * std::abs(it.value());
    }
  }
  for (int i = 0; i < m; ++i) lambda_sums[i] += mu;
  return n + m == 0 ? 0.0 : row_sums->lpNorm<Eigen::Infinity>();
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
