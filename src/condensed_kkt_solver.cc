#include "condensed_kkt_solver.h"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "cholmod_cholesky.h"
#include "kkt_solver_base.h"
#include "sparse_ldlt_kkt_solver.h"

namespace proxnlp::internal {
namespace {

// K(δ) through S(δ): the driver's hooks for the condensed system, factored
// by CHOLMOD.
class CondensedSystemSolver final : public KktSolverBase {
 public:
  CondensedSystemSolver(const KktSolverOptions& options,
                        const SparseMatrix& hessian,
                        const SparseMatrix& jacobian)
      : KktSolverBase(options, hessian, jacobian) {}

  // S's pattern and CHOLMOD's symbolic analysis; false (with `error`) when
  // that fails.
  bool Initialize(const SparseMatrix& hessian, const SparseMatrix& jacobian,
                  std::string* error) {
    std::vector<int> column_starts;
    std::vector<int> rows;
    BuildPattern(hessian, jacobian, &column_starts, &rows);
    std::vector<int> entry_positions;
    if (!cholmod_.Analyze(n(), column_starts, rows, &entry_positions)) {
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

 private:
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
    if (m() == 0 && hessian.isCompressed() && HasLeadingDiagonal(hessian)) {
      // S = H + δI has H's own pattern: nothing to merge or sort.
      column_starts->assign(hessian.outerIndexPtr(),
                            hessian.outerIndexPtr() + n() + 1);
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
    std::vector<int> row_starts(m() + 1, 0);
    for (int j = 0; j < n(); ++j) {
      for (SparseMatrix::InnerIterator it(jacobian, j); it; ++it) {
        ++row_starts[it.row() + 1];
      }
    }
    for (int i = 0; i < m(); ++i) row_starts[i + 1] += row_starts[i];
    std::vector<std::pair<int, int>> row_entries(jacobian.nonZeros());
    {
      std::vector<int> next(row_starts.begin(), row_starts.end() - 1);
      int k = 0;
      for (int j = 0; j < n(); ++j) {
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
    keys.reserve(hessian.nonZeros() + n());
    for (int j = 0; j < n(); ++j) {
      keys.push_back(key(j, j));
      for (SparseMatrix::InnerIterator it(hessian, j); it; ++it) {
        keys.push_back(key(j, static_cast<int>(it.row())));
      }
    }
    pair_starts_.assign(m() + 1, 0);
    pair_first_.clear();
    pair_second_.clear();
    for (int i = 0; i < m(); ++i) {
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

    column_starts->assign(n() + 1, 0);
    rows->resize(keys.size());
    for (size_t p = 0; p < keys.size(); ++p) {
      ++(*column_starts)[(keys[p] >> 32) + 1];
      (*rows)[p] = static_cast<int>(keys[p] & 0xffffffff);
    }
    for (int j = 0; j < n(); ++j) {
      (*column_starts)[j + 1] += (*column_starts)[j];
    }
    auto position = [&](std::int64_t k) {
      return static_cast<int>(std::lower_bound(keys.begin(), keys.end(), k) -
                              keys.begin());
    };
    hessian_to_matrix_.clear();
    for (int j = 0; j < n(); ++j) {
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

  // S(0) = H + J_Aᵀ J_A / μ into CHOLMOD's value array.
  void AssembleValues(const SparseMatrix& hessian, const SparseMatrix& jacobian,
                      const std::vector<bool>& /*active*/,
                      double /*mu*/) override {
    double* values = cholmod_.values();
    std::fill_n(values, num_matrix_values_, 0.0);
    const double* h = hessian.valuePtr();
    for (size_t k = 0; k < hessian_to_matrix_.size(); ++k) {
      values[hessian_to_matrix_[k]] += h[k];
    }
    const double* jv = jacobian.valuePtr();
    for (int i = 0; i < m(); ++i) {
      if (mask()[i] == 0.0) continue;
      const double weight = 1.0 / mu();
      for (int p = pair_starts_[i]; p < pair_starts_[i + 1]; ++p) {
        values[pair_to_matrix_[p]] +=
            weight * jv[pair_first_[p]] * jv[pair_second_[p]];
      }
    }
    any_active_ = m() > 0 && mask().maxCoeff() > 0.0;
  }

  // By Haynsworth's theorem "the Cholesky factorisation of S(δ) succeeded"
  // is the inertia test. A nearly singular S with active constraints is
  // ambiguous: H may lack curvature (δ is needed), or the J_AᵀJ_A/μ term
  // may merely have swamped curvature that H has (the full system needs no
  // δ, and a δ would distort the step). Only the full LDLᵀ can tell.
  Inertia Factorize(double delta, std::string* rejection) override {
    switch (cholmod_.Factorize(delta, options().pivot_relative_tolerance)) {
      case CholmodCholesky::Factorization::kPositiveDefinite:
        return Inertia::kWanted;
      case CholmodCholesky::Factorization::kNearlySingular:
        *rejection =
            "the condensed matrix H + δI + J_Aᵀ J_A / μ is nearly singular";
        return any_active_ ? Inertia::kUndecided : Inertia::kWrong;
      case CholmodCholesky::Factorization::kNotPositiveDefinite:
        break;
    }
    *rejection =
        "the condensed matrix H + δI + J_Aᵀ J_A / μ is not positive definite";
    return Inertia::kWrong;
  }

  // z ← K(δ)⁻¹ z through the condensed system.
  bool SolveInPlace(const SparseMatrix& jacobian, Vector* z) override {
    Vector z_x = z->head(n());
    const Vector b_lambda = z->tail(m());
    if (m() > 0) {
      z_x.noalias() +=
          jacobian.transpose() * (mask().cwiseProduct(b_lambda) / mu());
    }
    if (!cholmod_.SolveInPlace(&z_x)) return false;
    z->head(n()) = z_x;
    if (m() > 0) {
      z->tail(m()) = (mask().cwiseProduct(jacobian * z_x) - b_lambda) / mu();
    }
    return z->allFinite();
  }

  // S(δ) grows ill-conditioned as μ shrinks, and refinement against K(δ)
  // may not recover the accuracy lost.
  bool AcceptsRefinedStep(double residual_norm,
                          const Vector& rhs) const override {
    return residual_norm <= options().condensed_acceptance_relative_tolerance *
                                (1.0 + rhs.lpNorm<Eigen::Infinity>());
  }

  CholmodCholesky cholmod_;
  int num_matrix_values_ = 0;
  std::vector<int> hessian_to_matrix_;
  // For row i of J, the pairs pair_starts_[i] .. pair_starts_[i+1]−1 of its
  // entries (indices into J's values) and where their product goes in S.
  std::vector<int> pair_starts_;
  std::vector<int> pair_first_;
  std::vector<int> pair_second_;
  std::vector<int> pair_to_matrix_;
  // This solve has an active row.
  bool any_active_ = false;
};

// SPARSE_CHOLESKY: the condensed system while it is accurate enough, the
// full-KKT sparse LDLᵀ at and below a μ where it was not.
class CondensedKktSolver final : public KktSolver {
 public:
  CondensedKktSolver(const KktSolverOptions& options,
                     const SparseMatrix& hessian, const SparseMatrix& jacobian)
      : options_(options),
        n_(static_cast<int>(hessian.cols())),
        m_(static_cast<int>(jacobian.rows())),
        condensed_(options, hessian, jacobian) {}

  bool Initialize(const SparseMatrix& hessian, const SparseMatrix& jacobian,
                  std::string* error) {
    return condensed_.Initialize(hessian, jacobian, error);
  }

  bool Solve(const SparseMatrix& hessian, const SparseMatrix& jacobian,
             const std::vector<bool>& active, double mu, const Vector& r_x,
             const Vector& r_lambda, Vector* dx, Vector* dlambda,
             KktSolveStats* stats, std::string* error) override {
    KktSolveStats local_stats;
    if (stats == nullptr) stats = &local_stats;
    *stats = KktSolveStats();
    // Without primal unknowns there is nothing to condense.
    const bool condensed_may_work =
        n_ > 0 && !(m_ > 0 && full_kkt_threshold_mu_ > 0.0 &&
                    mu <= full_kkt_threshold_mu_);
    if (!condensed_may_work) {
      // Checked here too because the full solver, when it is created
      // below, takes its pattern from these matrices.
      if (!condensed_.ValidateSolveInput(hessian, jacobian, active, mu, r_x,
                                         r_lambda, dx, dlambda, error)) {
        return false;
      }
      return SolveFull(hessian, jacobian, active, mu, r_x, r_lambda, dx,
                       dlambda, stats, error);
    }
    std::string condensed_error;
    const KktSolverBase::SolveOutcome outcome =
        condensed_.TrySolve(hessian, jacobian, active, mu, r_x, r_lambda, dx,
                            dlambda, stats, &condensed_error);
    if (outcome == KktSolverBase::SolveOutcome::kSolved) {
      stats->used_condensed_system = true;
      last_solve_ = LastSolve::kCondensed;
      return true;
    }
    if (outcome == KktSolverBase::SolveOutcome::kInvalidInput) {
      *error = condensed_error;
      return false;
    }
    last_solve_ = LastSolve::kNone;
    // S(δ) ≻ 0 exactly when K(δ) has the wanted inertia, so no δ would work
    // for the full system either.
    if (outcome == KktSolverBase::SolveOutcome::kNoRegularization) {
      *error = condensed_error;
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
    return SolveFull(hessian, jacobian, active, mu, r_x, r_lambda, dx, dlambda,
                     stats, error);
  }

  bool ApplyLastFactorization(const SparseMatrix& jacobian,
                              Vector* z) override {
    switch (last_solve_) {
      case LastSolve::kCondensed:
        return condensed_.ApplyLastFactorization(jacobian, z);
      case LastSolve::kFull:
        return full_->ApplyLastFactorization(jacobian, z);
      case LastSolve::kNone:
        break;
    }
    return false;
  }

  void StartSolve() override {
    KktSolver::StartSolve();
    condensed_.StartSolve();
    if (full_ != nullptr) full_->StartSolve();
    full_kkt_threshold_mu_ = 0.0;
    last_solve_ = LastSolve::kNone;
  }

  double last_factorization_regularization() const override {
    return last_solve_ == LastSolve::kFull
               ? full_->last_factorization_regularization()
               : condensed_.last_factorization_regularization();
  }

 private:
  bool SolveFull(const SparseMatrix& hessian, const SparseMatrix& jacobian,
                 const std::vector<bool>& active, double mu, const Vector& r_x,
                 const Vector& r_lambda, Vector* dx, Vector* dlambda,
                 KktSolveStats* stats, std::string* error) {
    if (full_ == nullptr) {
      KktSolverOptions full_options = options_;
      full_options.type = LinearSolverType::SPARSE_LDLT;
      full_ = CreateSparseLdltKktSolver(full_options, hessian, jacobian, error);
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

  const KktSolverOptions options_;
  const int n_;
  const int m_;
  CondensedSystemSolver condensed_;
  // State carried between Solve calls: the fallback solver once created,
  // and the largest μ at which the condensed solve was too inaccurate (0
  // while it never was).
  std::unique_ptr<KktSolver> full_;
  double full_kkt_threshold_mu_ = 0.0;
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
