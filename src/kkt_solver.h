// Solves the primal-dual Newton (KKT) system of the pdAL method
//
//   [ H + δI   J_Aᵀ ] [dx]     [ r_x ]
//   [ J_A      −μI  ] [dλ] = − [ r_λ ]
//
// where J_A is J with its inactive rows zeroed (so an inactive row reads
// −μ dλ_i = −r_λ,i). δ ≥ 0 is chosen by inertia correction: δ = 0 first,
// then the sequence δ_min·growth^k (started near the previous successful
// δ), the first value for which the factorisation shows n positive and m
// negative pivots. The solution is then refined against K(δ), the matrix
// factored: when δ = 0 was rejected, K(0) is singular or has the wrong
// inertia and refining towards it would undo the correction (see
// kkt_solver_base.h, the driver every solver runs).

#ifndef PROXNLP_SRC_KKT_SOLVER_H_
#define PROXNLP_SRC_KKT_SOLVER_H_

#include <memory>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "Eigen/SparseCore"
#include "preconditioned_gmres.h"
#include "proxnlp/types.h"

namespace proxnlp::internal {

using Vector = Eigen::VectorXd;
// Column-major sparse matrix with int indices.
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

struct KktSolverOptions {
  // DENSE_LDLT, SPARSE_LDLT or SPARSE_CHOLESKY (the condensed system, see
  // condensed_kkt_solver.h). AUTO is resolved before.
  LinearSolverType type = LinearSolverType::DENSE_LDLT;
  double min_regularization = 1e-8;
  double max_regularization = 1e10;
  // Growth of δ after a failed trial with δ > 0 when the previous solve
  // needed δ > 0 ...
  double regularization_increase_factor = 10.0;
  // ... and when it did not (nothing is known about δ's size yet).
  double first_regularization_increase_factor = 100.0;
  // A primal pivot d_i with |d_i| ≤ this × (largest |entry| of row i of
  // K(δ)), or a constraint pivot with |d_i| ≤ this × μ, counts as zero,
  // i.e. as wrong inertia: the matrix is numerically singular.
  double pivot_relative_tolerance = 1e-13;
  int max_num_refinement_steps = 5;
  // Refinement stops when ‖residual‖∞ ≤ this × (1 + ‖rhs‖∞).
  double refinement_relative_tolerance = 1e-14;
  // SPARSE_CHOLESKY and SPARSE_SCHUR: a condensed solution x whose refined
  // residual is above this × (1 + ‖rhs‖∞ + ‖K(δ)‖∞‖x‖∞), a backward error,
  // is discarded and the step solved by LDLᵀ of the full system.
  double condensed_acceptance_relative_tolerance = 1e-10;
  // SPARSE_SCHUR: the columns to eliminate, one entry per primal unknown
  // (from Solver::Options::linear_solver_ordering); empty: the solver finds
  // its elimination group from the pattern.
  std::vector<bool> eliminated_columns;
};

// The values of δ the inertia correction tries, in order, as IPOPT's:
// δ = 0 first, so that the exact Newton step is taken whenever the
// curvature allows (a remembered δ that only decays by 3 per iteration makes
// the steps crawl for several iterations after one nonconvex point). After a
// failure at δ = 0 the next value is δ_prev/3 when that is at least
// min_regularization (the needed δ usually changes slowly between Newton
// iterations), min_regularization otherwise; after a failure at δ > 0, δ grows
// by regularization_increase_factor, or by the larger
// first_regularization_increase_factor when there is no previous δ, since
// then nothing is known about its size. The same sequence serves every
// solver.
class RegularizationTrials {
 public:
  RegularizationTrials(const KktSolverOptions& options, double previous)
      : min_(options.min_regularization),
        max_(options.max_regularization),
        growth_(previous > 0.0 ? options.regularization_increase_factor
                               : options.first_regularization_increase_factor),
        resume_(previous / 3.0 >= min_ ? previous / 3.0 : 0.0) {}

  double value() const { return trial_; }
  // Past max_regularization: nothing is left to try.
  bool exhausted() const { return trial_ > max_; }
  void Next() {
    if (trial_ == 0.0 && resume_ > 0.0) {
      trial_ = resume_;
    } else {
      trial_ = trial_ == 0.0 ? min_ : trial_ * growth_;
    }
  }

 private:
  const double min_;
  const double max_;
  const double growth_;
  // δ_prev/3, or 0 when that is below min_.
  const double resume_;
  double trial_ = 0.0;
};

struct KktSolveStats {
  // δ used for the returned step.
  double regularization = 0.0;
  int num_factorizations = 0;
  // Accepted refinement steps.
  int num_refinement_steps = 0;
  // ‖K(δ)·step + rhs‖∞ after refinement, δ = regularization.
  double residual_norm = 0.0;
  // True when the step came from the condensed system (SPARSE_CHOLESKY),
  // false when it came from an LDLᵀ of the full KKT matrix.
  bool used_condensed_system = false;
};

class KktSolver {
 public:
  virtual ~KktSolver() = default;

  // Creates a solver for n = hessian.cols() primal and m = jacobian.rows()
  // dual unknowns. The sparsity patterns of the `hessian` and `jacobian`
  // passed to Solve must equal those passed here (values may differ; the
  // pattern includes explicit zeros): the sparse solver computes its
  // fill-reducing ordering and symbolic factorisation here, once.
  // `hessian` holds the lower triangle (diagonal included) of H.
  static std::unique_ptr<KktSolver> Create(const KktSolverOptions& options,
                                           const SparseMatrix& hessian,
                                           const SparseMatrix& jacobian,
                                           std::string* error);

  // Solves the system above. `active` has m entries. On success fills
  // dx (n) and dlambda (m) and returns true; returns false (with `error`)
  // when no δ ≤ max_regularization gives the right inertia or the
  // factorisation fails numerically.
  virtual bool Solve(const SparseMatrix& hessian, const SparseMatrix& jacobian,
                     const std::vector<bool>& active, double mu,
                     const Vector& r_x, const Vector& r_lambda, Vector* dx,
                     Vector* dlambda, KktSolveStats* stats,
                     std::string* error) = 0;

  // Solves the system for the active set `active`, with H, J and μ as in
  // the last successful Solve (H holding the same values), by GMRES
  // preconditioned with that Solve's factorisation K₀(δ₀), at the same δ₀.
  // The two matrices differ in the rows and columns of the constraints
  // whose activity changed, a change of rank at most 2k for k such rows, so
  // GMRES needs at most 2k + 1 iterations (in exact arithmetic), each a
  // product with K and a solve with the factor, instead of a new
  // factorisation. It checks no inertia. False when there is no
  // factorisation yet or GMRES does not reach the refinement tolerance
  // within max_iterations.
  bool SolveWithLastFactorization(const SparseMatrix& hessian,
                                  const SparseMatrix& jacobian,
                                  const std::vector<bool>& active, double mu,
                                  const Vector& r_x, const Vector& r_lambda,
                                  int max_iterations, Vector* dx,
                                  Vector* dlambda);

  // Sizes SolveWithLastFactorization's workspace for n + m unknowns and up
  // to `max_iterations` GMRES iterations, so that those solves allocate
  // nothing.
  void ReserveLastFactorizationSolves(int n, int m, int max_iterations);

  // z ← K₀(δ₀)⁻¹ z with the factorisation of the last successful Solve;
  // false when there is none or the solve fails.
  virtual bool ApplyLastFactorization(const SparseMatrix& jacobian,
                                      Vector* z) = 0;
  // δ₀ of that factorisation.
  virtual double last_factorization_regularization() const {
    return previous_regularization_;
  }

  // What a Schur-complement solver eliminates (SPARSE_SCHUR): the blocks of
  // the elimination group and their columns; 0 and 0 for the others.
  struct Elimination {
    int num_blocks = 0;
    int num_columns = 0;
  };
  virtual Elimination elimination() const { return {}; }

  // A new solve starts: what one Solve call carries to the next (the δ
  // memory, the last factorisation, fallbacks chosen) is forgotten, while
  // the pattern and the symbolic analysis are kept. A solver reused this
  // way gives the steps of a new one.
  virtual void StartSolve() { previous_regularization_ = 0.0; }

 protected:
  // The δ of the last successful Solve: the next one starts its search
  // from it.
  double previous_regularization_ = 0.0;

 private:
  // SolveWithLastFactorization's vectors, kept so that an active-set round
  // allocates nothing once the sizes have been seen.
  struct GmresSolveWorkspace {
    Vector mask;
    Vector rhs;
    Vector solution;
    Vector residual;
    GmresWorkspace gmres;
  };
  GmresSolveWorkspace gmres_solve_;
};

// For the KktSolver implementations: the checks of Solve's arguments that do
// not depend on a solver's stored pattern (non-null outputs, sizes against
// n and m, μ > 0 when m > 0, finite values). False, with `error`, otherwise.
bool ValidateKktSolveArguments(int n, int m, const SparseMatrix& hessian,
                               const SparseMatrix& jacobian,
                               const std::vector<bool>& active, double mu,
                               const Vector& r_x, const Vector& r_lambda,
                               const Vector* dx, const Vector* dlambda,
                               std::string* error);

// out = K(δ)·v from H (lower triangle), J, the active mask (1 active, 0
// not) and μ directly, without the assembled matrix: the residual of
// iterative refinement, independent of any solver's assembly.
void MultiplyKkt(const SparseMatrix& hessian, const SparseMatrix& jacobian,
                 const Vector& mask, double mu, double delta, const Vector& v,
                 Vector* out);

// ‖K(δ)‖∞, the largest absolute row sum, from the same operands as
// MultiplyKkt; `row_sums` is its workspace (n + m entries).
double KktInfNorm(const SparseMatrix& hessian, const SparseMatrix& jacobian,
                  const Vector& mask, double mu, double delta,
                  Vector* row_sums);

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_KKT_SOLVER_H_
