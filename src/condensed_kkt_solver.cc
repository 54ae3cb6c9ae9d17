#include "condensed_kkt_solver.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "cholmod.h"
#include "supernodal_cholesky.h"

namespace proxnlp::internal {
namespace {

double InfNorm(const Vector& v) {
  return v.size() == 0 ? 0.0 : v.lpNorm<Eigen::Infinity>();
}

// Owns a cholmod_common and what was allocated with it, so that every exit
// path frees them.
class Cholmod {
 public:
  Cholmod() {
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
  ~Cholmod() {
    if (factor_ != nullptr) cholmod_free_factor(&factor_, &common_);
    if (matrix_ != nullptr) cholmod_free_sparse(&matrix_, &common_);
    for (cholmod_dense** dense : {&rhs_, &solution_, &work_y_, &work_e_}) {
      if (*dense != nullptr) cholmod_free_dense(dense, &common_);
    }
    cholmod_finish(&common_);
  }
  Cholmod(const Cholmod&) = delete;
  Cholmod& operator=(const Cholmod&) = delete;

  // Analyses the n×n symmetric matrix S whose lower triangle has the given
  // CSC pattern (sorted, diagonal included) and creates CHOLMOD's matrix
  // for it. CHOLMOD's fill-reducing ordering P is computed once, here, and
  // the matrix is then stored already permuted, P S Pᵀ, with a factor
  // analysed in the natural order: the numeric factorisation then works on
  // our array directly, where cholmod_factorize with the ordering inside
  // the factor builds one or two permuted transposes (new memory the size
  // of S) at every factorisation. The stored layout is the one those
  // transposes produce (found by transposing entry indices once): triu for
  // CHOLMOD's simplicial LDLᵀ, tril for the supernodal LLᵀ.
  // `entry_positions` receives, for each entry of the given pattern, its
  // index in values(). Returns false when CHOLMOD fails.
  bool Analyze(int n, const std::vector<int>& column_starts,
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
    cholmod_sparse* upper = cholmod_ptranspose(indices, 2, permutation_.data(),
                                               nullptr, 0, &common_);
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

  double* values() { return static_cast<double*>(matrix_->x); }

  enum class Factorization {
    kPositiveDefinite,
    kNotPositiveDefinite,
    kNearlySingular
  };

  // Factors matrix + δI. Not positive definite: CHOLMOD met a non-positive
  // pivot. Nearly singular: some pivot L_kk² is at most
  // `pivot_relative_tolerance` times its diagonal entry, i.e. it is what
  // cancellation leaves rather than curvature. The test is per pivot, as in
  // the LDLᵀ solvers, so that a badly scaled but regular matrix is not
  // mistaken for a singular one.
  Factorization Factorize(double delta, double pivot_relative_tolerance) {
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
    ForEachFactorDiagonal([&](int k, double pivot) {
      const double a_kk = diagonal_[permutation[k]] + delta;
      if (!(pivot > 0.0)) positive = false;
      if (!(pivot > pivot_relative_tolerance * a_kk)) regular = false;
    });
    if (!positive) return Factorization::kNotPositiveDefinite;
    return regular ? Factorization::kPositiveDefinite
                   : Factorization::kNearlySingular;
  }

  // b ← (matrix + δI)⁻¹ b for the last successful Factorize.
  bool SolveInPlace(Vector* b) {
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
    return true;
  }

 private:
  void ComputeMatrixDiagonal() {
    const int n = static_cast<int>(matrix_->ncol);
    const double* x = values();
    diagonal_.assign(n, 0.0);
    for (int j = 0; j < n; ++j) {
      if (diagonal_positions_[j] >= 0) diagonal_[j] = x[diagonal_positions_[j]];
    }
  }

  // Calls visit(k, d_k) for every column k of the (permuted) factor, d_k
  // the pivot: L_kk² of an LLᵀ factor, D_kk of an LDLᵀ one.
  template <typename Visitor>
  void ForEachFactorDiagonal(Visitor visit) const {
    const double* x = static_cast<const double*>(factor_->x);
    if (factor_->is_super) {
      // Supernode s covers columns super[s] .. super[s+1]−1 and stores them
      // as a dense column-major block of pi[s+1] − pi[s] rows at px[s].
      const int* super = static_cast<const int*>(factor_->super);
      const int* pi = static_cast<const int*>(factor_->pi);
      const int* px = static_cast<const int*>(factor_->px);
      for (size_t s = 0; s < factor_->nsuper; ++s) {
        const int num_rows = pi[s + 1] - pi[s];
        for (int k = super[s]; k < super[s + 1]; ++k) {
          const int local = k - super[s];
          const double l_kk = x[px[s] + local * num_rows + local];
          visit(k, l_kk * l_kk);
        }
      }
    } else {
      const int* column_starts = static_cast<const int*>(factor_->p);
      for (size_t k = 0; k < factor_->n; ++k) {
        const double diagonal = x[column_starts[k]];
        visit(k, factor_->is_ll ? diagonal * diagonal : diagonal);
      }
    }
  }

  cholmod_common common_;
  cholmod_sparse* matrix_ = nullptr;
  cholmod_factor* factor_ = nullptr;
  cholmod_dense* rhs_ = nullptr;
  cholmod_dense* solution_ = nullptr;
  cholmod_dense* work_y_ = nullptr;
  cholmod_dense* work_e_ = nullptr;
  std::vector<double> diagonal_;
  // Index in values() of each diagonal entry (−1 where there is none).
  std::vector<int> diagonal_positions_;
  // CHOLMOD's fill-reducing ordering: row k of matrix_ is row
  // permutation_[k] of S.
  std::vector<int> permutation_;
  bool supernodal_ = false;
  SupernodalCholesky supernodal_cholesky_;
};

class CondensedKktSolver final : public KktSolver {
 public:
  CondensedKktSolver(const KktSolverOptions& options,
                     const SparseMatrix& hessian, const SparseMatrix& jacobian)
      : options_(options),
        n_(static_cast<int>(hessian.cols())),
        m_(static_cast<int>(jacobian.rows())),
        hessian_nonzeros_(hessian.nonZeros()),
        jacobian_nonzeros_(jacobian.nonZeros()),
        mask_(m_) {}

  bool Initialize(const SparseMatrix& hessian, const SparseMatrix& jacobian,
                  std::string* error) {
    std::vector<int> column_starts;
    std::vector<int> rows;
    BuildPattern(hessian, jacobian, &column_starts, &rows);
    std::vector<int> entry_positions;
    if (!cholmod_.Analyze(n_, column_starts, rows, &entry_positions)) {
      *error =
          "KktSolver: CHOLMOD's symbolic analysis of the condensed "
          "system failed.";
      return false;
    }
    for (int& position : hessian_to_matrix_) {
      position = entry_positions[position];
    }
    for (int& position : pair_to_matrix_) position = entry_positions[position];
    return true;
  }

  bool Solve(const SparseMatrix& hessian, const SparseMatrix& jacobian,
             const std::vector<bool>& active, double mu, const Vector& r_x,
             const Vector& r_lambda, Vector* dx, Vector* dlambda,
             KktSolveStats* stats, std::string* error) override {
    KktSolveStats local_stats;
    if (stats == nullptr) stats = &local_stats;
    *stats = KktSolveStats();
    if (!ValidateSolveInput(hessian, jacobian, active, mu, r_x, r_lambda, dx,
                            dlambda, error)) {
      return false;
    }
    // Without primal unknowns there is nothing to condense.
    const bool condensed_may_work =
        n_ > 0 && !(m_ > 0 && full_kkt_threshold_mu_ > 0.0 &&
                    mu <= full_kkt_threshold_mu_);
    if (condensed_may_work) {
      const Outcome outcome = SolveCondensed(hessian, jacobian, active, mu, r_x,
                                             r_lambda, dx, dlambda, stats);
      if (outcome == Outcome::kSolved) return true;
      // S(δ) ≻ 0 exactly when K(δ) has the right inertia, so no δ would
      // work for the full system either.
      if (outcome == Outcome::kNoInertia) {
        *error = NoInertiaMessage();
        return false;
      }
      // Not accurate enough: at this μ and below, go to the full system
      // directly. (Without constraints S = H + δI is the full system, so a
      // failure there is final.)
      if (m_ == 0) {
        *error =
            "KktSolver: the Cholesky solve of H + δI did not reach the "
            "refinement tolerance.";
        return false;
      }
      full_kkt_threshold_mu_ = std::max(full_kkt_threshold_mu_, mu);
    }
    return SolveFull(hessian, jacobian, active, mu, r_x, r_lambda, dx, dlambda,
                     stats, error);
  }

 private:
  enum class Outcome { kSolved, kNoInertia, kInaccurate };

  // Whether every column of the (sorted, lower-triangular) H starts with
  // its diagonal entry.
  static bool HasLeadingDiagonal(const SparseMatrix& hessian) {
    const int* starts = hessian.outerIndexPtr();
    const int* rows = hessian.innerIndexPtr();
    for (int j = 0; j < hessian.cols(); ++j) {
      if (starts[j] == starts[j + 1] || rows[starts[j]] != j) return false;
    }
    return true;
  }

  // S's pattern: the lower triangles of H, of every JᵢᵀJᵢ (i a row of J)
  // and the diagonal. Fills the maps from H's entries and from the pairs of
  // entries of each row of J to positions in S's value array.
  void BuildPattern(const SparseMatrix& hessian, const SparseMatrix& jacobian,
                    std::vector<int>* column_starts, std::vector<int>* rows) {
    if (m_ == 0 && hessian.isCompressed() && HasLeadingDiagonal(hessian)) {
      // S = H + δI has H's own pattern: nothing to merge or sort.
      column_starts->assign(hessian.outerIndexPtr(),
                            hessian.outerIndexPtr() + n_ + 1);
      rows->assign(hessian.innerIndexPtr(),
                   hessian.innerIndexPtr() + hessian.nonZeros());
      hessian_to_matrix_.resize(hessian.nonZeros());
      for (int k = 0; k < static_cast<int>(hessian.nonZeros()); ++k) {
        hessian_to_matrix_[k] = k;
      }
      pair_starts_.assign(1, 0);
      pair_first_.clear();
      pair_second_.clear();
      pair_to_matrix_.clear();
      num_matrix_values_ = static_cast<int>(hessian.nonZeros());
      return;
    }
    // J's entries grouped by row, each as (column, index in J's values).
    std::vector<int> row_starts(m_ + 1, 0);
    for (int j = 0; j < n_; ++j) {
      for (SparseMatrix::InnerIterator it(jacobian, j); it; ++it) {
        ++row_starts[it.row() + 1];
      }
    }
    for (int i = 0; i < m_; ++i) row_starts[i + 1] += row_starts[i];
    std::vector<std::pair<int, int>> row_entries(jacobian.nonZeros());
    {
      std::vector<int> next(row_starts.begin(), row_starts.end() - 1);
      int k = 0;
      for (int j = 0; j < n_; ++j) {
        for (SparseMatrix::InnerIterator it(jacobian, j); it; ++it, ++k) {
          row_entries[next[it.row()]++] = {j, k};
        }
      }
    }

    // Coordinates (column, row) of S's lower triangle, as 64-bit keys.
    auto key = [](int column, int row) {
      return (static_cast<std::int64_t>(column) << 32) |
             static_cast<std::uint32_t>(row);
    };
    std::vector<std::int64_t> keys;
    keys.reserve(hessian.nonZeros() + n_);
    for (int j = 0; j < n_; ++j) {
      keys.push_back(key(j, j));
      for (SparseMatrix::InnerIterator it(hessian, j); it; ++it) {
        keys.push_back(key(j, static_cast<int>(it.row())));
      }
    }
    pair_starts_.assign(m_ + 1, 0);
    pair_first_.clear();
    pair_second_.clear();
    for (int i = 0; i < m_; ++i) {
      for (int a = row_starts[i]; a < row_starts[i + 1]; ++a) {
        for (int b = row_starts[i]; b <= a; ++b) {
          // Entries of a row come in increasing column order.
          keys.push_back(key(row_entries[b].first, row_entries[a].first));
          pair_first_.push_back(row_entries[a].second);
          pair_second_.push_back(row_entries[b].second);
        }
      }
      pair_starts_[i + 1] = static_cast<int>(pair_first_.size());
    }
    const std::vector<std::int64_t> pair_keys(keys.end() - pair_first_.size(),
                                              keys.end());
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());

    column_starts->assign(n_ + 1, 0);
    rows->resize(keys.size());
    for (size_t p = 0; p < keys.size(); ++p) {
      ++(*column_starts)[(keys[p] >> 32) + 1];
      (*rows)[p] = static_cast<int>(keys[p] & 0xffffffff);
    }
    for (int j = 0; j < n_; ++j) {
      (*column_starts)[j + 1] += (*column_starts)[j];
    }
    auto position = [&](std::int64_t k) {
      return static_cast<int>(std::lower_bound(keys.begin(), keys.end(), k) -
                              keys.begin());
    };
    hessian_to_matrix_.clear();
    for (int j = 0; j < n_; ++j) {
      for (SparseMatrix::InnerIterator it(hessian, j); it; ++it) {
        hessian_to_matrix_.push_back(
            position(key(j, static_cast<int>(it.row()))));
      }
    }
    pair_to_matrix_.resize(pair_keys.size());
    for (size_t p = 0; p < pair_keys.size(); ++p) {
      pair_to_matrix_[p] = position(pair_keys[p]);
    }
    num_matrix_values_ = static_cast<int>(keys.size());
  }

  bool ValidateSolveInput(const SparseMatrix& hessian,
                          const SparseMatrix& jacobian,
                          const std::vector<bool>& active, double mu,
                          const Vector& r_x, const Vector& r_lambda,
                          const Vector* dx, const Vector* dlambda,
                          std::string* error) const {
    // The value maps assume the pattern given at construction; the number
    // of entries is the cheap part of that check.
    if (hessian.cols() != n_ || jacobian.rows() != m_ ||
        jacobian.cols() != n_ || hessian.nonZeros() != hessian_nonzeros_ ||
        jacobian.nonZeros() != jacobian_nonzeros_) {
      *error =
          "KktSolver: the Hessian's or Jacobian's size or sparsity pattern "
          "differs from the one the solver was created with.";
      return false;
    }
    return ValidateKktSolveArguments(n_, m_, hessian, jacobian, active, mu, r_x,
                                     r_lambda, dx, dlambda, error);
  }

  // S(0) = H + J_Aᵀ J_A / μ into CHOLMOD's value array.
  void AssembleCondensed(const SparseMatrix& hessian,
                         const SparseMatrix& jacobian) {
    double* values = cholmod_.values();
    std::fill_n(values, num_matrix_values_, 0.0);
    const double* h = hessian.valuePtr();
    for (size_t k = 0; k < hessian_to_matrix_.size(); ++k) {
      values[hessian_to_matrix_[k]] += h[k];
    }
    const double* jv = jacobian.valuePtr();
    for (int i = 0; i < m_; ++i) {
      if (mask_[i] == 0.0) continue;
      const double weight = 1.0 / mu_;
      for (int p = pair_starts_[i]; p < pair_starts_[i + 1]; ++p) {
        values[pair_to_matrix_[p]] +=
            weight * jv[pair_first_[p]] * jv[pair_second_[p]];
      }
    }
  }

  // The same δ sequence as the LDLᵀ solvers (kkt_solver.h), with
  // "Cholesky succeeded" as the inertia test. A nearly singular S with
  // active constraints is ambiguous: H may lack curvature (δ is needed), or
  // the J_AᵀJ_A/μ term may merely have swamped curvature that H has (the
  // full system needs no δ, and a δ would distort the step). Only the full
  // LDLᵀ can tell, so that case returns kInaccurate.
  Outcome FindRegularization(KktSolveStats* stats, double* delta) {
    const bool any_active = mask_.size() > 0 && mask_.maxCoeff() > 0.0;
    for (RegularizationTrials trials(options_, previous_regularization_);
         !trials.exhausted(); trials.Next()) {
      const double trial = trials.value();
      ++stats->num_factorizations;
      const Cholmod::Factorization factorization =
          cholmod_.Factorize(trial, options_.pivot_relative_tolerance);
      if (factorization == Cholmod::Factorization::kPositiveDefinite) {
        *delta = trial;
        return Outcome::kSolved;
      }
      if (factorization == Cholmod::Factorization::kNearlySingular &&
          any_active) {
        return Outcome::kInaccurate;
      }
    }
    return Outcome::kNoInertia;
  }

  // z ← K(δ)⁻¹ z through the condensed system.
  bool ApplyInverse(const SparseMatrix& jacobian, Vector* z) {
    Vector z_x = z->head(n_);
    const Vector b_lambda = z->tail(m_);
    if (m_ > 0) {
      z_x.noalias() +=
          jacobian.transpose() * (mask_.cwiseProduct(b_lambda) / mu_);
    }
    if (!cholmod_.SolveInPlace(&z_x)) return false;
    z->head(n_) = z_x;
    if (m_ > 0) {
      z->tail(m_) = (mask_.cwiseProduct(jacobian * z_x) - b_lambda) / mu_;
    }
    return z->allFinite();
  }

  Outcome SolveCondensed(const SparseMatrix& hessian,
                         const SparseMatrix& jacobian,
                         const std::vector<bool>& active, double mu,
                         const Vector& r_x, const Vector& r_lambda, Vector* dx,
                         Vector* dlambda, KktSolveStats* stats) {
    last_solve_ = LastSolve::kNone;
    for (int i = 0; i < m_; ++i) mask_[i] = active[i] ? 1.0 : 0.0;
    mu_ = mu;
    AssembleCondensed(hessian, jacobian);
    double delta = 0.0;
    const Outcome regularization = FindRegularization(stats, &delta);
    if (regularization != Outcome::kSolved) return regularization;

    Vector rhs(n_ + m_);
    rhs << r_x, r_lambda;
    Vector solution = -rhs;
    if (!ApplyInverse(jacobian, &solution)) return Outcome::kInaccurate;

    // Refinement against K(δ), keeping the best iterate.
    Vector residual;
    MultiplyKkt(hessian, jacobian, mask_, mu_, delta, solution, &residual);
    residual += rhs;
    double residual_norm = InfNorm(residual);
    const double scale = 1.0 + InfNorm(rhs);
    const double target = options_.refinement_relative_tolerance * scale;
    Vector candidate;
    Vector candidate_residual;
    int steps = 0;
    while (residual_norm > target &&
           steps < options_.max_num_refinement_steps) {
      if (!ApplyInverse(jacobian, &residual)) break;
      candidate = solution - residual;
      MultiplyKkt(hessian, jacobian, mask_, mu_, delta, candidate,
                  &candidate_residual);
      candidate_residual += rhs;
      const double candidate_norm = InfNorm(candidate_residual);
      if (!(candidate_norm < residual_norm)) break;
      ++steps;
      solution.swap(candidate);
      residual.swap(candidate_residual);
      residual_norm = candidate_norm;
    }
    if (!(residual_norm <=
          options_.condensed_acceptance_relative_tolerance * scale)) {
      return Outcome::kInaccurate;
    }
    previous_regularization_ = delta;
    last_solve_ = LastSolve::kCondensed;
    stats->regularization = delta;
    stats->num_refinement_steps = steps;
    stats->residual_norm = residual_norm;
    stats->used_condensed_system = true;
    *dx = solution.head(n_);
    *dlambda = solution.tail(m_);
    return Outcome::kSolved;
  }

  bool SolveFull(const SparseMatrix& hessian, const SparseMatrix& jacobian,
                 const std::vector<bool>& active, double mu, const Vector& r_x,
                 const Vector& r_lambda, Vector* dx, Vector* dlambda,
                 KktSolveStats* stats, std::string* error) {
    if (full_ == nullptr) {
      KktSolverOptions full_options = options_;
      full_options.type = LinearSolverType::SPARSE_LDLT;
      full_ = KktSolver::Create(full_options, hessian, jacobian, error);
      if (full_ == nullptr) return false;
    }
    last_solve_ = LastSolve::kNone;
    const int condensed_factorizations = stats->num_factorizations;
    const bool solved = full_->Solve(hessian, jacobian, active, mu, r_x,
                                     r_lambda, dx, dlambda, stats, error);
    stats->num_factorizations += condensed_factorizations;
    stats->used_condensed_system = false;
    if (solved) last_solve_ = LastSolve::kFull;
    return solved;
  }

 public:
  bool ApplyLastFactorization(const SparseMatrix& jacobian,
                              Vector* z) override {
    switch (last_solve_) {
      case LastSolve::kCondensed:
        return z->size() == n_ + m_ && ApplyInverse(jacobian, z);
      case LastSolve::kFull:
        return full_->ApplyLastFactorization(jacobian, z);
      case LastSolve::kNone:
        break;
    }
    return false;
  }

  double last_factorization_regularization() const override {
    return last_solve_ == LastSolve::kFull
               ? full_->last_factorization_regularization()
               : previous_regularization_;
  }

 private:
  std::string NoInertiaMessage() const {
    return "KktSolver: no regularization up to max_regularization = " +
           std::to_string(options_.max_regularization) +
           " makes the condensed matrix H + δI + J_Aᵀ J_A / μ positive "
           "definite, i.e. gives the KKT matrix the right inertia.";
  }

  const KktSolverOptions options_;
  const int n_;
  const int m_;
  const Eigen::Index hessian_nonzeros_;
  const Eigen::Index jacobian_nonzeros_;

  Cholmod cholmod_;
  int num_matrix_values_ = 0;
  std::vector<int> hessian_to_matrix_;
  // For row i of J, the pairs pair_starts_[i] .. pair_starts_[i+1]−1 of its
  // entries (indices into J's values) and where their product goes in S.
  std::vector<int> pair_starts_;
  std::vector<int> pair_first_;
  std::vector<int> pair_second_;
  std::vector<int> pair_to_matrix_;

  // State carried between Solve calls: the δ of the last condensed solve
  // (previous_regularization_), the fallback solver once created, and the
  // largest μ at which the condensed solve was too inaccurate (0 while it
  // never was).
  std::unique_ptr<KktSolver> full_;
  double full_kkt_threshold_mu_ = 0.0;

  Vector mask_;
  double mu_ = 0.0;
  // Which factorisation the last successful Solve left behind.
  enum class LastSolve { kNone, kCondensed, kFull };
  LastSolve last_solve_ = LastSolve::kNone;
};

}  // namespace

std::unique_ptr<KktSolver> CreateCondensedKktSolver(
    const KktSolverOptions& options, const SparseMatrix& hessian,
    const SparseMatrix& jacobian, std::string* error) {
  auto solver =
      std::make_unique<CondensedKktSolver>(options, hessian, jacobian);
  if (!solver->Initialize(hessian, jacobian, error)) return nullptr;
  return solver;
}

}  // namespace proxnlp::internal
