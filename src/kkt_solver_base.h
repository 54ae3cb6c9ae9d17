// The driver every KKT solver runs, so that they differ only in how they
// store, factor and apply K(δ): argument and pattern checks, the inertia
// correction (the δ of RegularizationTrials, the first whose factorisation
// has the wanted inertia), the solve and its iterative refinement, and the
// factorisation kept for ApplyLastFactorization.
//
// The refinement residual is computed from H and J directly (MultiplyKkt),
// not from a solver's assembled matrix, so it is also an independent check
// of the assembly. It is the residual of K(δ), the matrix factored, not of
// the unregularised K(0):
//  * when δ = 0 had the wanted inertia the two coincide;
//  * when δ = 0 was tried and rejected, K(0) is singular or has the wrong
//    inertia; its solution is a saddle or ascent direction (or undefined),
//    and refining towards it would undo the very correction that makes the
//    step a descent direction for the merit function — and the refinement
//    iteration x ← x − K(δ)⁻¹(K(0)x + b) need not even converge;
//  * when δ > 0 was used without trying 0 (the start near δ_prev), K(0) has
//    not been checked, so the same objection applies.
// Refinement against K(δ) still removes the rounding error of the
// factorisation, which matters because SPARSE_LDLT does not pivot and K(δ)
// with the wanted inertia need not be quasi-definite.

#ifndef PROXNLP_SRC_KKT_SOLVER_BASE_H_
#define PROXNLP_SRC_KKT_SOLVER_BASE_H_

#include <cstdint>
#include <string>
#include <vector>

#include "iterative_refinement.h"
#include "kkt_solver.h"

namespace proxnlp::internal {

// A fingerprint of a sparse matrix's pattern (sizes, the number of entries
// and a 64-bit hash of each entry's column and row, in storage order), to
// reject a Solve whose matrices do not have the pattern a solver was created
// for: the solvers' value maps and symbolic factorisations depend on it. A
// copy of the pattern would be as large as the Hessian's index arrays, tens
// of MiB on a bundle adjustment.
class SparsityPattern {
 public:
  explicit SparsityPattern(const SparseMatrix& matrix);
  bool Matches(const SparseMatrix& matrix) const;

 private:
  static std::uint64_t Hash(const SparseMatrix& matrix);

  Eigen::Index rows_ = 0;
  Eigen::Index cols_ = 0;
  Eigen::Index num_entries_ = 0;
  std::uint64_t hash_ = 0;
};

class KktSolverBase : public KktSolver {
 public:
  void StartSolve() override {
    KktSolver::StartSolve();
    has_factorization_ = false;
  }
  enum class SolveOutcome {
    kSolved,
    // The arguments failed ValidateKktSolveArguments or the pattern check.
    kInvalidInput,
    // No δ ≤ max_regularization gave the wanted inertia.
    kNoRegularization,
    // The factorisation could not decide the inertia, its solution was not
    // finite, or the refined step failed AcceptsRefinedStep.
    kInaccurate,
  };

  // Solve, telling why it failed (with `error`), for a solver that falls
  // back on another one for some outcomes.
  SolveOutcome TrySolve(const SparseMatrix& hessian,
                        const SparseMatrix& jacobian,
                        const std::vector<bool>& active, double mu,
                        const Vector& r_x, const Vector& r_lambda, Vector* dx,
                        Vector* dlambda, KktSolveStats* stats,
                        std::string* error);

  bool Solve(const SparseMatrix& hessian, const SparseMatrix& jacobian,
             const std::vector<bool>& active, double mu, const Vector& r_x,
             const Vector& r_lambda, Vector* dx, Vector* dlambda,
             KktSolveStats* stats, std::string* error) final;

  bool ApplyLastFactorization(const SparseMatrix& jacobian, Vector* z) final;

  // Solve's checks of its arguments: the patterns the solver was created
  // with, then ValidateKktSolveArguments. False, with `error`, otherwise.
  bool ValidateSolveInput(const SparseMatrix& hessian,
                          const SparseMatrix& jacobian,
                          const std::vector<bool>& active, double mu,
                          const Vector& r_x, const Vector& r_lambda,
                          const Vector* dx, const Vector* dlambda,
                          std::string* error) const;

 protected:
  KktSolverBase(const KktSolverOptions& options, const SparseMatrix& hessian,
                const SparseMatrix& jacobian);

  // What a factorisation of K(δ) says about K(δ)'s inertia.
  enum class Inertia {
    kWanted,  // (n, m, 0): the factor is used.
    kWrong,   // Try the next δ.
    // Neither can be told (the condensed solver: a nearly singular S with
    // active constraints); the solve ends with kInaccurate.
    kUndecided,
  };

  // Copies the values of H, J_A and −μI into the solver's matrix; mask()
  // and mu() are already this solve's.
  virtual void AssembleValues(const SparseMatrix& hessian,
                              const SparseMatrix& jacobian,
                              const std::vector<bool>& active, double mu) = 0;
  // Factors K(δ) (or what stands for it). Unless kWanted, `rejection`
  // says what the factorisation showed.
  virtual Inertia Factorize(double delta, std::string* rejection) = 0;
  // b ← K(δ)⁻¹ b with the last successful Factorize, J being the solve's;
  // false when the solve failed.
  virtual bool SolveInPlace(const SparseMatrix& jacobian, Vector* b) = 0;
  // Whether a refined step with residual ‖K(δ)·step + rhs‖∞ = residual_norm
  // is accurate enough to return, `scale` being 1 + ‖rhs‖∞ +
  // ‖K(δ)‖∞‖step‖∞: a residual of rounding size relative to it is all a
  // backward-stable factorisation of K(δ) would give. Every step is, by
  // default.
  virtual bool AcceptsRefinedStep(double /*residual_norm*/,
                                  double /*scale*/) const {
    return true;
  }

  const KktSolverOptions& options() const { return options_; }
  int n() const { return n_; }
  int m() const { return m_; }
  // 1 for an active row, 0 otherwise.
  const Vector& mask() const { return mask_; }
  double mu() const { return mu_; }

 private:
  // The inertia correction: the first δ of RegularizationTrials whose
  // factorisation has the wanted inertia.
  SolveOutcome FindRegularization(KktSolveStats* stats, double* delta,
                                  std::string* error);

  const KktSolverOptions options_;
  const int n_;
  const int m_;
  const SparsityPattern hessian_pattern_;
  const SparsityPattern jacobian_pattern_;
  // This solve's active rows and μ, kept with the factorisation.
  Vector mask_;
  double mu_ = 0.0;
  // A Solve succeeded, so the factor holds K(δ) of that solve; its δ is
  // previous_regularization_, which also seeds the next inertia correction.
  bool has_factorization_ = false;
  // TrySolve's right-hand side, solution and refinement vectors, kept so
  // that a solve allocates nothing once the sizes have been seen.
  Vector rhs_;
  Vector solution_;
  RefinementWorkspace refinement_;
  // KktInfNorm's row sums.
  Vector row_sums_;
  // What the last rejected δ showed (a member: its capacity is kept).
  std::string rejection_;
};

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_KKT_SOLVER_BASE_H_
