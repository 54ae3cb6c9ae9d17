#include "full_kkt_fallback.h"

#include <algorithm>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sparse_ldlt_kkt_solver.h"

namespace proxnlp::internal {
namespace {

// The condensed system while it is accurate enough, the full-KKT sparse
// LDLᵀ at and below a μ where it was not.
class FullKktFallbackSolver final : public KktSolver {
 public:
  FullKktFallbackSolver(const KktSolverOptions& options,
                        const SparseMatrix& hessian,
                        const SparseMatrix& jacobian,
                        std::unique_ptr<KktSolverBase> condensed)
      : options_(options),
        n_(static_cast<int>(hessian.cols())),
        m_(static_cast<int>(jacobian.rows())),
        condensed_(std::move(condensed)) {}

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
      if (!condensed_->ValidateSolveInput(hessian, jacobian, active, mu, r_x,
                                         r_lambda, dx, dlambda, error)) {
        return false;
      }
      return SolveFull(hessian, jacobian, active, mu, r_x, r_lambda, dx,
                       dlambda, stats, error);
    }
    std::string condensed_error;
    const KktSolverBase::SolveOutcome outcome =
        condensed_->TrySolve(hessian, jacobian, active, mu, r_x, r_lambda, dx,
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
        return condensed_->ApplyLastFactorization(jacobian, z);
      case LastSolve::kFull:
        return full_->ApplyLastFactorization(jacobian, z);
      case LastSolve::kNone:
        break;
    }
    return false;
  }

  void StartSolve() override {
    KktSolver::StartSolve();
    condensed_->StartSolve();
    if (full_ != nullptr) full_->StartSolve();
    full_kkt_threshold_mu_ = 0.0;
    last_solve_ = LastSolve::kNone;
  }

  Elimination elimination() const override {
    return condensed_->elimination();
  }

  double last_factorization_regularization() const override {
    return last_solve_ == LastSolve::kFull
               ? full_->last_factorization_regularization()
               : condensed_->last_factorization_regularization();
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
  std::unique_ptr<KktSolverBase> condensed_;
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

std::unique_ptr<KktSolver> CreateFullKktFallbackSolver(
    const KktSolverOptions& options, const SparseMatrix& hessian,
    const SparseMatrix& jacobian, std::unique_ptr<KktSolverBase> condensed) {
  return std::make_unique<FullKktFallbackSolver>(options, hessian, jacobian,
                                                 std::move(condensed));
}

}  // namespace proxnlp::internal
