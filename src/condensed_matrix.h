// The condensed matrix S = H + J_Aᵀ J_A / μ of the pdAL Newton system, on a
// pattern fixed once per solve: the lower triangles of H, of every JᵢᵀJᵢ
// (i any row of J, active or not, so that a change of the active set never
// changes the pattern) and the diagonal. Shared by the solvers that factor
// S (condensed_kkt_solver.h, schur_kkt_solver.h), which differ only in
// where S's entries go.

#ifndef PROXNLP_SRC_CONDENSED_MATRIX_H_
#define PROXNLP_SRC_CONDENSED_MATRIX_H_

#include <vector>

#include "Eigen/Core"
#include "kkt_solver.h"

namespace proxnlp::internal {

class CondensedMatrixPattern {
 public:
  // Builds S's pattern for H (lower triangle, sorted columns) and J.
  CondensedMatrixPattern(const SparseMatrix& hessian,
                         const SparseMatrix& jacobian);

  int num_columns() const { return num_columns_; }
  // S's lower triangle in CSC form: sorted rows, diagonal included.
  const std::vector<int>& column_starts() const { return column_starts_; }
  const std::vector<int>& rows() const { return rows_; }
  int num_entries() const { return num_entries_; }

  // Replaces entry k of the pattern by `positions[k]` in the value array
  // that Assemble writes (e.g. a factorisation's own layout).
  void Relocate(const std::vector<int>& positions);

  // Frees column_starts() and rows(), which only the symbolic analysis
  // needs; num_entries() and Assemble stay valid.
  void ReleasePattern();

  // Adds H + J_Aᵀ J_A / μ (the rows with mask[i] ≠ 0) to `values`, which
  // must be zero where S's entries go; `hessian` and `jacobian` have the
  // patterns of the constructor.
  void Assemble(const SparseMatrix& hessian, const SparseMatrix& jacobian,
                const Eigen::VectorXd& mask, double mu, double* values) const;

 private:
  int num_columns_ = 0;
  int num_entries_ = 0;
  std::vector<int> column_starts_;
  std::vector<int> rows_;
  // Position in the value array of each of H's entries.
  std::vector<int> hessian_to_matrix_;
  // For row i of J, the pairs pair_starts_[i] .. pair_starts_[i+1]−1 of its
  // entries (indices into J's values) and where their product goes.
  std::vector<int> pair_starts_;
  std::vector<int> pair_first_;
  std::vector<int> pair_second_;
  std::vector<int> pair_to_matrix_;
};

// The vectors of SolveThroughCondensedMatrix, kept by its caller so that a
// solve allocates nothing once they have the sizes.
struct CondensedSolveWorkspace {
  Eigen::VectorXd z_x;
  Eigen::VectorXd b_lambda;
  Eigen::VectorXd scaled_b_lambda;
  Eigen::VectorXd j_z_x;
};

// z ← K(δ)⁻¹ z through the condensed system: with z = (b_x, b_λ),
// S(δ) z_x = b_x + J_Aᵀ b_λ / μ by `solve_condensed` (in place; false on
// failure), then z_λ = (J_A z_x − b_λ) / μ. `mask` is 1 on the active rows.
template <typename SolveCondensed>
bool SolveThroughCondensedMatrix(const SparseMatrix& jacobian,
                                 const Eigen::VectorXd& mask, double mu,
                                 SolveCondensed&& solve_condensed,
                                 CondensedSolveWorkspace* workspace,
                                 Eigen::VectorXd* z) {
  const int n = static_cast<int>(jacobian.cols());
  const int m = static_cast<int>(jacobian.rows());
  Eigen::VectorXd& z_x = workspace->z_x;
  Eigen::VectorXd& b_lambda = workspace->b_lambda;
  z_x = z->head(n);
  b_lambda = z->tail(m);
  if (m > 0) {
    workspace->scaled_b_lambda = mask.cwiseProduct(b_lambda) / mu;
    z_x.noalias() += jacobian.transpose() * workspace->scaled_b_lambda;
  }
  if (!solve_condensed(&z_x)) return false;
  z->head(n) = z_x;
  if (m > 0) {
    workspace->j_z_x.noalias() = jacobian * z_x;
    z->tail(m) = (mask.cwiseProduct(workspace->j_z_x) - b_lambda) / mu;
  }
  return z->allFinite();
}

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_CONDENSED_MATRIX_H_
