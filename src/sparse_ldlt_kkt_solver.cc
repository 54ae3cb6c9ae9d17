#include "sparse_ldlt_kkt_solver.h"

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "Eigen/OrderingMethods"
#include "Eigen/SparseCholesky"
#include "Eigen/SparseCore"
#include "kkt_solver_base.h"
#include "pivot_inertia.h"

namespace proxnlp::internal {
namespace {

// The ordering and symbolic factorisation are computed once, at
// construction: K's pattern is fixed because inactive rows are zeroed (not
// removed) and the δ and −μ diagonals are always stored. Each Solve is then
// a linear-time value copy through precomputed position maps plus numeric
// factorisations. There is no pivoting: any ordering is stable for
// quasi-definite K, and refinement cleans up the rest.
class SparseLdltKktSolver final : public KktSolverBase {
 public:
  SparseLdltKktSolver(const KktSolverOptions& options,
                      const SparseMatrix& hessian, const SparseMatrix& jacobian)
      : KktSolverBase(options, hessian, jacobian), inertia_(n(), m()) {
    BuildPattern(hessian, jacobian);
    ldlt_.analyzePattern(matrix_);
  }

  bool analysis_ok() const { return ldlt_.info() == Eigen::Success; }

 private:
  // Lays out each column j < n of K as [diagonal if H lacks it, H(:, j)
  // lower entries, J(:, j) shifted by n]; column n + i holds only −μ.
  void BuildPattern(const SparseMatrix& hessian, const SparseMatrix& jacobian) {
    const int size = n() + m();
    int num_nonzeros = m() + static_cast<int>(jacobian.nonZeros());
    for (int j = 0; j < n(); ++j) {
      SparseMatrix::InnerIterator it(hessian, j);
      const bool has_diagonal = it && it.row() == j;
      num_nonzeros += has_diagonal ? 0 : 1;
    }
    num_nonzeros += static_cast<int>(hessian.nonZeros());

    matrix_.resize(size, size);
    matrix_.resizeNonZeros(num_nonzeros);
    int* column_starts = matrix_.outerIndexPtr();
    int* rows = matrix_.innerIndexPtr();
    hessian_to_matrix_.clear();
    hessian_to_matrix_.reserve(hessian.nonZeros());
    jacobian_to_matrix_.clear();
    jacobian_to_matrix_.reserve(jacobian.nonZeros());
    diagonal_position_.assign(size, -1);

    int position = 0;
    for (int j = 0; j < n(); ++j) {
      column_starts[j] = position;
      SparseMatrix::InnerIterator it(hessian, j);
      if (!(it && it.row() == j)) {
        diagonal_position_[j] = position;
        rows[position++] = j;
      }
      for (; it; ++it) {
        if (it.row() == j) diagonal_position_[j] = position;
        hessian_to_matrix_.push_back(position);
        rows[position++] = static_cast<int>(it.row());
      }
      for (SparseMatrix::InnerIterator jt(jacobian, j); jt; ++jt) {
        jacobian_to_matrix_.push_back(position);
        rows[position++] = n() + static_cast<int>(jt.row());
      }
    }
    for (int i = n(); i < size; ++i) {
      column_starts[i] = position;
      diagonal_position_[i] = position;
      rows[position++] = i;
    }
    column_starts[size] = position;
    std::fill_n(matrix_.valuePtr(), num_nonzeros, 0.0);
  }

  void AssembleValues(const SparseMatrix& hessian, const SparseMatrix& jacobian,
                      const std::vector<bool>& active, double mu) override {
    inertia_.PrepareScales(hessian, jacobian, mask());
    // The primal diagonal is (re)written by Factorize, from H's diagonal
    // (0 where H's pattern lacks the entry).
    double* values = matrix_.valuePtr();
    int k = 0;
    for (int j = 0; j < n(); ++j) {
      for (SparseMatrix::InnerIterator it(hessian, j); it; ++it) {
        values[hessian_to_matrix_[k++]] = it.value();
      }
    }
    k = 0;
    for (int j = 0; j < n(); ++j) {
      for (SparseMatrix::InnerIterator it(jacobian, j); it; ++it) {
        values[jacobian_to_matrix_[k++]] = active[it.row()] ? it.value() : 0.0;
      }
    }
    for (int i = n(); i < n() + m(); ++i) values[diagonal_position_[i]] = -mu;
  }

  Inertia Factorize(double delta, std::string* rejection) override {
    double* values = matrix_.valuePtr();
    const Vector& diagonal = inertia_.hessian_diagonal();
    for (int j = 0; j < n(); ++j) {
      values[diagonal_position_[j]] = diagonal[j] + delta;
    }
    ldlt_.factorize(matrix_);
    if (ldlt_.info() != Eigen::Success) {
      *rejection = "the factorisation broke down (zero pivot)";
      return Inertia::kWrong;
    }
    // The factorisation is P K P⁻¹ = L D Lᵀ.
    pivots_ = ldlt_.permutationPinv() * ldlt_.vectorD();
    return inertia_.HasWantedInertia(delta, mu(), pivots_,
                                     options().pivot_relative_tolerance,
                                     rejection)
               ? Inertia::kWanted
               : Inertia::kWrong;
  }

  bool SolveInPlace(const SparseMatrix& /*jacobian*/, Vector* b) override {
    *b = ldlt_.solve(*b);
    return true;
  }

  PivotInertia inertia_;
  SparseMatrix matrix_;  // Lower triangle of K(δ).
  // Position in matrix_'s value array of each stored entry of H and J, in
  // column-major iteration order, and of each diagonal entry of K.
  std::vector<int> hessian_to_matrix_;
  std::vector<int> jacobian_to_matrix_;
  std::vector<int> diagonal_position_;
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>>
      ldlt_;
  Vector pivots_;
};

}  // namespace

std::unique_ptr<KktSolver> CreateSparseLdltKktSolver(
    const KktSolverOptions& options, const SparseMatrix& hessian,
    const SparseMatrix& jacobian, std::string* error) {
  auto solver =
      std::make_unique<SparseLdltKktSolver>(options, hessian, jacobian);
  if (!solver->analysis_ok()) {
    *error = "KktSolver: the symbolic sparse LDLT analysis failed.";
    return nullptr;
  }
  return solver;
}

}  // namespace proxnlp::internal
