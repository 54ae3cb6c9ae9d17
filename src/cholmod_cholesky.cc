#include "cholmod_cholesky.h"

#include <algorithm>
#include <cstddef>
#include <vector>

namespace proxnlp::internal {
namespace {

// Calls visit(k, d_k) for every column k of the (permuted) factor, d_k the
// pivot: L_kk² of an LLᵀ factor, D_kk of an LDLᵀ one.
template <typename Visitor>
void ForEachFactorDiagonal(const cholmod_factor& factor, Visitor visit) {
  const double* x = static_cast<const double*>(factor.x);
  if (factor.is_super) {
    // Supernode s covers columns super[s] .. super[s+1]−1 and stores them
    // as a dense column-major block of pi[s+1] − pi[s] rows at px[s].
    const int* super = static_cast<const int*>(factor.super);
    const int* pi = static_cast<const int*>(factor.pi);
    const int* px = static_cast<const int*>(factor.px);
    for (size_t s = 0; s < factor.nsuper; ++s) {
      const int num_rows = pi[s + 1] - pi[s];
      for (int k = super[s]; k < super[s + 1]; ++k) {
        const int local = k - super[s];
        const double l_kk = x[px[s] + local * num_rows + local];
        visit(k, l_kk * l_kk);
      }
    }
  } else {
    const int* column_starts = static_cast<const int*>(factor.p);
    for (size_t k = 0; k < factor.n; ++k) {
      const double diagonal = x[column_starts[k]];
      visit(k, factor.is_ll ? diagonal * diagonal : diagonal);
    }
  }
}

}  // namespace

CholmodCholesky::CholmodCholesky() {
  cholmod_start(&common_);
  // Errors are returned through `status`, not printed: a non-positive-
  // definite matrix is an expected outcome of inertia correction.
  common_.print = 0;
  common_.error_handler = nullptr;
  // Supernodal where it pays (CHOLMOD's flop-count rule, as Ceres leaves
  // it), simplicial for very sparse factors such as 2D pose graphs.
  common_.supernodal = CHOLMOD_AUTO;
  common_.quick_return_if_not_posdef = 1;
}

CholmodCholesky::~CholmodCholesky() {
  if (factor_ != nullptr) cholmod_free_factor(&factor_, &common_);
  if (matrix_ != nullptr) cholmod_free_sparse(&matrix_, &common_);
  for (cholmod_dense** dense : {&rhs_, &solution_, &work_y_, &work_e_}) {
    if (*dense != nullptr) cholmod_free_dense(dense, &common_);
  }
  cholmod_finish(&common_);
}

// CHOLMOD's fill-reducing ordering P is computed once, here, and
// the matrix is then stored already permuted, P S Pᵀ, with a factor
// analysed in the natural order: the numeric factorisation then works on
// our array directly, where cholmod_factorize with the ordering inside
// the factor builds one or two permuted transposes (new memory the size
// of S) at every factorisation. The stored layout is the one those
// transposes produce (found by transposing entry indices once): triu for
// CHOLMOD's simplicial LDLᵀ, tril for the supernodal LLᵀ.
bool CholmodCholesky::Analyze(int n, const std::vector<int>& column_starts,
                              const std::vector<int>& rows,
                              std::vector<int>* entry_positions) {
  const size_t nnz = rows.size();
  cholmod_sparse* indices =
      cholmod_allocate_sparse(n, n, nnz, /*sorted=*/1, /*packed=*/1,
                              /*stype=*/-1, CHOLMOD_REAL, &common_);
  if (indices == nullptr) return false;
  std::copy(column_starts.begin(), column_starts.end(),
            static_cast<int*>(indices->p));
  std::copy(rows.begin(), rows.end(), static_cast<int*>(indices->i));
  double* index_values = static_cast<double*>(indices->x);
  for (size_t p = 0; p < nnz; ++p) index_values[p] = static_cast<double>(p);
  cholmod_factor* ordering = cholmod_analyze(indices, &common_);
  if (ordering == nullptr || common_.status != CHOLMOD_OK) {
    if (ordering != nullptr) cholmod_free_factor(&ordering, &common_);
    cholmod_free_sparse(&indices, &common_);
    return false;
  }
  const int* perm = static_cast<const int*>(ordering->Perm);
  permutation_.assign(perm, perm + n);
  supernodal_ = ordering->is_super != 0;
  cholmod_free_factor(&ordering, &common_);
  // What cholmod_factorize does to a lower-triangular input with the
  // ordering in the factor: triu(P S Pᵀ) for the simplicial LDLᵀ, and
  // that transposed again, tril(P S Pᵀ), for the supernodal LLᵀ.
  cholmod_sparse* upper =
      cholmod_ptranspose(indices, 2, permutation_.data(), nullptr, 0, &common_);
  cholmod_free_sparse(&indices, &common_);
  if (upper == nullptr) return false;
  if (supernodal_) {
    matrix_ = cholmod_ptranspose(upper, 2, nullptr, nullptr, 0, &common_);
    cholmod_free_sparse(&upper, &common_);
  } else {
    matrix_ = upper;
  }
  rhs_ = cholmod_allocate_dense(n, 1, n, CHOLMOD_REAL, &common_);
  if (matrix_ == nullptr || rhs_ == nullptr) return false;
  const int* starts = static_cast<const int*>(matrix_->p);
  const int* permuted_rows = static_cast<const int*>(matrix_->i);
  entry_positions->assign(nnz, -1);
  diagonal_positions_.assign(n, -1);
  for (int j = 0; j < n; ++j) {
    for (int p = starts[j]; p < starts[j + 1]; ++p) {
      (*entry_positions)[static_cast<size_t>(values()[p])] = p;
      if (permuted_rows[p] == j) diagonal_positions_[j] = p;
    }
  }
  std::fill_n(values(), nnz, 0.0);

  // Analyse P S Pᵀ as it is: natural order, no postorder (P already
  // holds CHOLMOD's postorder).
  common_.nmethods = 1;
  common_.method[0].ordering = CHOLMOD_NATURAL;
  common_.postorder = 0;
  factor_ = cholmod_analyze(matrix_, &common_);
  return factor_ != nullptr && common_.status == CHOLMOD_OK &&
         (factor_->is_super != 0) == supernodal_;
}

CholmodCholesky::Factorization CholmodCholesky::Factorize(
    double delta, double pivot_relative_tolerance) {
  double beta[2] = {delta, 0.0};
  int ok = 0;
  if (supernodal_) {
    // CHOLMOD's analysis and layout, our numeric phase (see
    // supernodal_cholesky.h for why).
    const int failed_column =
        supernodal_cholesky_.Factorize(*matrix_, delta, factor_, &common_);
    ok = failed_column == -1;
  } else {
    ok = cholmod_factorize_p(matrix_, beta, nullptr, 0, factor_, &common_);
  }
  if (!ok || common_.status != CHOLMOD_OK || factor_->minor < factor_->n) {
    return Factorization::kNotPositiveDefinite;
  }
  ComputeMatrixDiagonal();
  // The identity: matrix_ is stored permuted (see Analyze).
  const int* permutation = static_cast<const int*>(factor_->Perm);
  // A simplicial LDLᵀ factor succeeds on indefinite matrices: a negative
  // D_kk is "not positive definite" as much as CHOLMOD's own failure.
  bool positive = true;
  bool regular = true;
  ForEachFactorDiagonal(*factor_, [&](int k, double pivot) {
    const double a_kk = diagonal_[permutation[k]] + delta;
    if (!(pivot > 0.0)) positive = false;
    if (!(pivot > pivot_relative_tolerance * a_kk)) regular = false;
  });
  if (!positive) return Factorization::kNotPositiveDefinite;
  return regular ? Factorization::kPositiveDefinite
                 : Factorization::kNearlySingular;
}

bool CholmodCholesky::SolveInPlace(Eigen::VectorXd* b) {
  // (P S Pᵀ) y = P b, b ← Pᵀ y.
  double* rhs = static_cast<double*>(rhs_->x);
  const int n = static_cast<int>(b->size());
  for (int k = 0; k < n; ++k) rhs[k] = (*b)[permutation_[k]];
  if (!cholmod_solve2(CHOLMOD_A, factor_, rhs_, nullptr, &solution_, nullptr,
                      &work_y_, &work_e_, &common_)) {
    return false;
  }
  const double* y = static_cast<const double*>(solution_->x);
  for (int k = 0; k < n; ++k) (*b)[permutation_[k]] = y[k];
  // The simplicial solve asks for a workspace of 4 right-hand sides and
  // then marks it as holding the one it used; the next call, seeing that
  // shape, would free and allocate it again. Its storage still holds 4
  // (nzmax), so the shape it was allocated with is restored.
  if (!supernodal_ && work_y_ != nullptr && work_y_->nrow < 4 &&
      work_y_->nzmax >= 4 * work_y_->ncol) {
    work_y_->nrow = 4;
    work_y_->d = 4;
  }
  return true;
}

void CholmodCholesky::ComputeMatrixDiagonal() {
  const int n = static_cast<int>(matrix_->ncol);
  const double* x = values();
  diagonal_.assign(n, 0.0);
  for (int j = 0; j < n; ++j) {
    if (diagonal_positions_[j] >= 0) diagonal_[j] = x[diagonal_positions_[j]];
  }
}

}  // namespace proxnlp::internal
