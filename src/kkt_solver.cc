// Dense and sparse LDLᵀ solvers for the pdAL Newton (KKT) system.
//
// Both solvers share the driver in KktSolverBase: input validation, the
// inertia-correction loop, iterative refinement and the residual, all
// computed from H and J directly rather than from the assembled matrix, so
// the residual is an independent check of the assembly. The subclasses only
// copy values into their matrix, factor it for a given δ and apply the
// inverse.
//
// Choice of the refinement target. DESIGN §3 proposes refining against the
// unregularised K(0). We refine against K(δ), the matrix actually factored,
// because:
//  * when δ = 0 had the right inertia the two coincide;
//  * when δ = 0 was tried and rejected, K(0) is singular or has the wrong
//    inertia; its solution is a saddle or ascent direction (or undefined),
//    and refining towards it would undo the very correction that makes the
//    step a descent direction for the merit function — and the refinement
//    iteration x ← x − K(δ)⁻¹(K(0)x + b) need not even converge;
//  * when δ > 0 was used without trying 0 (the start near δ_prev), K(0) has
//    not been checked, so the same objection applies.
// Refinement against K(δ) still removes the rounding error of the
// factorisation, which matters because SPARSE_LDLT does not pivot and
// K(δ) with the right inertia need not be quasi-definite.

#include "kkt_solver.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "Eigen/Cholesky"
#include "Eigen/Core"
#include "Eigen/OrderingMethods"
#include "Eigen/SparseCholesky"
#include "Eigen/SparseCore"
#include "condensed_kkt_solver.h"
#include "iterative_refinement.h"
#include "preconditioned_gmres.h"

namespace proxnlp::internal {
namespace {

// A copy of a sparse matrix's pattern, used to reject a Solve whose
// matrices do not have the pattern the solver was created for (the sparse
// solver's symbolic factorisation and value maps depend on it).
struct SparsityPattern {
  int rows = 0;
  int cols = 0;
  std::vector<int> column_starts;  // cols + 1 entries
  std::vector<int> row_indices;

  explicit SparsityPattern(const SparseMatrix& matrix)
      : rows(static_cast<int>(matrix.rows())),
        cols(static_cast<int>(matrix.cols())) {
    column_starts.reserve(cols + 1);
    row_indices.reserve(matrix.nonZeros());
    for (int j = 0; j < cols; ++j) {
      column_starts.push_back(static_cast<int>(row_indices.size()));
      for (SparseMatrix::InnerIterator it(matrix, j); it; ++it) {
        row_indices.push_back(static_cast<int>(it.row()));
      }
    }
    column_starts.push_back(static_cast<int>(row_indices.size()));
  }

  bool Matches(const SparseMatrix& matrix) const {
    if (matrix.rows() != rows || matrix.cols() != cols ||
        matrix.nonZeros() != static_cast<Eigen::Index>(row_indices.size())) {
      return false;
    }
    for (int j = 0; j < cols; ++j) {
      int k = column_starts[j];
      for (SparseMatrix::InnerIterator it(matrix, j); it; ++it, ++k) {
        if (k >= column_starts[j + 1] || it.row() != row_indices[k]) {
          return false;
        }
      }
      if (k != column_starts[j + 1]) return false;
    }
    return true;
  }
};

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

std::string InertiaString(int num_positive, int num_negative, int num_zero) {
  return "(" + std::to_string(num_positive) + ", " +
         std::to_string(num_negative) + ", " + std::to_string(num_zero) + ")";
}

class KktSolverBase : public KktSolver {
 public:
  KktSolverBase(const KktSolverOptions& options, const SparseMatrix& hessian,
                const SparseMatrix& jacobian)
      : options_(options),
        n_(static_cast<int>(hessian.cols())),
        m_(static_cast<int>(jacobian.rows())),
        hessian_pattern_(hessian),
        jacobian_pattern_(jacobian),
        hessian_diagonal_(n_),
        off_diagonal_row_max_(n_ + m_),
        mask_(m_) {}

  bool Solve(const SparseMatrix& hessian, const SparseMatrix& jacobian,
             const std::vector<bool>& active, double mu, const Vector& r_x,
             const Vector& r_lambda, Vector* dx, Vector* dlambda,
             KktSolveStats* stats, std::string* error) final {
    KktSolveStats local_stats;
    if (stats == nullptr) stats = &local_stats;
    *stats = KktSolveStats();
    if (!ValidateSolveInput(hessian, jacobian, active, mu, r_x, r_lambda, dx,
                            dlambda, error)) {
      return false;
    }
    const int size = n_ + m_;
    if (size == 0) {
      dx->resize(0);
      dlambda->resize(0);
      return true;
    }

    has_factorization_ = false;
    for (int i = 0; i < m_; ++i) mask_[i] = active[i] ? 1.0 : 0.0;
    mu_ = mu;
    PrepareScales(hessian, jacobian);
    AssembleValues(hessian, jacobian, active, mu);

    Vector rhs(size);
    rhs << r_x, r_lambda;

    double delta = 0.0;
    if (!FindRegularization(stats, &delta, error)) return false;
    stats->regularization = delta;

    Vector solution = -rhs;
    SolveInPlace(&solution);
    if (!solution.allFinite()) {
      *error = "KktSolver: the factorisation with regularization " +
               std::to_string(delta) + " produced a non-finite solution.";
      return false;
    }
    Refine(hessian, jacobian, delta, rhs, &solution, stats);

    previous_regularization_ = delta;
    has_factorization_ = true;
    *dx = solution.head(n_);
    *dlambda = solution.tail(m_);
    return true;
  }

  bool ApplyLastFactorization(const SparseMatrix& /*jacobian*/,
                              Vector* z) final {
    if (!has_factorization_ || z->size() != n_ + m_) return false;
    SolveInPlace(z);
    return z->allFinite();
  }

 protected:
  // Copies the values of H, J_A and −μI into the solver's matrix, with
  // δ = 0. hessian_diagonal_ is already filled.
  virtual void AssembleValues(const SparseMatrix& hessian,
                              const SparseMatrix& jacobian,
                              const std::vector<bool>& active, double mu) = 0;
  // Factors K(δ). Returns false when the factorisation broke down; otherwise
  // fills the pivots D, permuted back to the order of K's rows, so that
  // pivot i can be compared with the scale of row i.
  virtual bool Factorize(double delta, Vector* pivots) = 0;
  // Overwrites b with K(δ)⁻¹ b for the last successful Factorize.
  virtual void SolveInPlace(Vector* b) const = 0;

  int n() const { return n_; }
  int m() const { return m_; }
  const Vector& hessian_diagonal() const { return hessian_diagonal_; }
  double mu() const { return mu_; }

 private:
  bool ValidateSolveInput(const SparseMatrix& hessian,
                          const SparseMatrix& jacobian,
                          const std::vector<bool>& active, double mu,
                          const Vector& r_x, const Vector& r_lambda,
                          const Vector* dx, const Vector* dlambda,
                          std::string* error) const {
    if (!hessian_pattern_.Matches(hessian)) {
      *error =
          "KktSolver: the Hessian's size or sparsity pattern differs from "
          "the one the solver was created with.";
      return false;
    }
    if (!jacobian_pattern_.Matches(jacobian)) {
      *error =
          "KktSolver: the Jacobian's size or sparsity pattern differs from "
          "the one the solver was created with.";
      return false;
    }
    return ValidateKktSolveArguments(n_, m_, hessian, jacobian, active, mu, r_x,
                                     r_lambda, dx, dlambda, error);
  }

  // Fills hessian_diagonal_ and, for each row of K, the largest magnitude of
  // an off-diagonal entry: together with the diagonal it is the scale
  // against which a pivot counts as zero.
  void PrepareScales(const SparseMatrix& hessian,
                     const SparseMatrix& jacobian) {
    hessian_diagonal_.setZero();
    off_diagonal_row_max_.setZero();
    for (int j = 0; j < n_; ++j) {
      for (SparseMatrix::InnerIterator it(hessian, j); it; ++it) {
        const int i = static_cast<int>(it.row());
        const double value = std::abs(it.value());
        if (i == j) {
          hessian_diagonal_[j] = it.value();
        } else {
          off_diagonal_row_max_[i] = std::max(off_diagonal_row_max_[i], value);
          off_diagonal_row_max_[j] = std::max(off_diagonal_row_max_[j], value);
        }
      }
      for (SparseMatrix::InnerIterator it(jacobian, j); it; ++it) {
        const int i = n_ + static_cast<int>(it.row());
        const double value = mask_[it.row()] * std::abs(it.value());
        off_diagonal_row_max_[i] = std::max(off_diagonal_row_max_[i], value);
        off_diagonal_row_max_[j] = std::max(off_diagonal_row_max_[j], value);
      }
    }
  }

  // Inertia correction: the δ of RegularizationTrials (kkt_solver.h), the
  // first whose factorisation has the right inertia.
  bool FindRegularization(KktSolveStats* stats, double* delta,
                          std::string* error) {
    Vector pivots;
    std::string last_outcome;
    for (RegularizationTrials trials(options_, previous_regularization_);
         !trials.exhausted(); trials.Next()) {
      const double trial = trials.value();
      ++stats->num_factorizations;
      if (!Factorize(trial, &pivots)) {
        last_outcome = "the factorisation broke down (zero pivot)";
        continue;
      }
      int num_positive = 0;
      int num_negative = 0;
      int num_zero = 0;
      CountInertia(trial, pivots, &num_positive, &num_negative, &num_zero);
      if (num_positive == n_ && num_negative == m_) {
        *delta = trial;
        return true;
      }
      last_outcome = "inertia (+, -, 0) = " +
                     InertiaString(num_positive, num_negative, num_zero) +
                     ", need " + InertiaString(n_, m_, 0);
    }
    *error = "KktSolver: no regularization up to max_regularization = " +
             std::to_string(options_.max_regularization) +
             " gives a factorisation with the right inertia; at the largest "
             "regularization tried, " +
             last_outcome + ".";
    return false;
  }

  // A pivot whose magnitude is at most pivot_relative_tolerance times the
  // largest entry of its row of K(δ) counts as zero: such a pivot is
  // rounding error left over from a (numerically) singular matrix, and
  // dividing by it would produce a meaningless, huge step. The scale is the
  // row's, not the largest pivot's, because small pivots are legitimate:
  // with small μ a constraint row eliminated first has pivot −μ and makes
  // the pivots of its variables ~‖J_i‖²/μ.
  void CountInertia(double delta, const Vector& pivots, int* num_positive,
                    int* num_negative, int* num_zero) const {
    for (int i = 0; i < n_ + m_; ++i) {
      const double diagonal = i < n_ ? hessian_diagonal_[i] + delta : -mu_;
      // K(δ) is singular exactly when H + δI + J_AᵀJ_A/μ is (the −μI block
      // is always regular), which shows in the primal pivots. A constraint
      // row's pivot is −μ minus positive terms: measured against its row's
      // Jacobian entries it would count as zero whenever μ ≪ ‖J_i‖ (small μ,
      // badly scaled constraints), so it is measured against μ itself.
      const double scale =
          i < n_ ? std::max(off_diagonal_row_max_[i], std::abs(diagonal))
                 : std::abs(diagonal);
      const double d = pivots[i];
      if (!(std::abs(d) > options_.pivot_relative_tolerance * scale)) {
        ++*num_zero;  // Also catches NaN.
      } else if (d > 0.0) {
        ++*num_positive;
      } else {
        ++*num_negative;
      }
    }
  }

  // Iterative refinement against K(δ) (see the comment at the top of the
  // file for why not K(0)).
  void Refine(const SparseMatrix& hessian, const SparseMatrix& jacobian,
              double delta, const Vector& rhs, Vector* solution,
              KktSolveStats* stats) const {
    const RefinementResult refinement = RefineSolution(
        [&](const Vector& v, Vector* out) {
          MultiplyKkt(hessian, jacobian, mask_, mu_, delta, v, out);
        },
        [&](Vector* b) {
          SolveInPlace(b);
          return true;
        },
        rhs, options_.refinement_relative_tolerance,
        options_.max_num_refinement_steps, solution);
    stats->num_refinement_steps = refinement.num_steps;
    stats->residual_norm = refinement.residual_norm;
  }

  const KktSolverOptions options_;
  const int n_;
  const int m_;
  const SparsityPattern hessian_pattern_;
  const SparsityPattern jacobian_pattern_;
  // State carried between Solve calls: the δ of the last successful solve
  // (previous_regularization_, which seeds the next inertia correction) and
  // its factorisation (for SolveWithLastFactorization).

  // Per-Solve scratch, kept to avoid reallocation.
  Vector hessian_diagonal_;
  Vector off_diagonal_row_max_;
  Vector mask_;  // 1 for an active row, 0 otherwise.
  double mu_ = 0.0;
  // A Solve succeeded, so the factor holds K(δ) of that solve.
  bool has_factorization_ = false;
};

// Assembles the dense (n+m)² K and factors it with Eigen's LDLᵀ, which
// pivots on the largest remaining diagonal entry (1×1 pivots only); by
// Sylvester's law of inertia the signs of D are the inertia of K(δ)
// whenever the factorisation exists.
class DenseKktSolver final : public KktSolverBase {
 public:
  DenseKktSolver(const KktSolverOptions& options, const SparseMatrix& hessian,
                 const SparseMatrix& jacobian)
      : KktSolverBase(options, hessian, jacobian),
        matrix_(n() + m(), n() + m()),
        ldlt_(n() + m()) {}

 private:
  void AssembleValues(const SparseMatrix& hessian, const SparseMatrix& jacobian,
                      const std::vector<bool>& active, double mu) override {
    // Only the lower triangle is read by Eigen::LDLT<..., Lower>.
    matrix_.setZero();
    for (int j = 0; j < n(); ++j) {
      for (SparseMatrix::InnerIterator it(hessian, j); it; ++it) {
        matrix_(it.row(), j) = it.value();
      }
      for (SparseMatrix::InnerIterator it(jacobian, j); it; ++it) {
        if (active[it.row()]) matrix_(n() + it.row(), j) = it.value();
      }
    }
    matrix_.diagonal().tail(m()).setConstant(-mu);
  }

  bool Factorize(double delta, Vector* pivots) override {
    matrix_.diagonal().head(n()) = hessian_diagonal().array() + delta;
    ldlt_.compute(matrix_);
    condensed_ = false;
    if (ldlt_.info() == Eigen::Success) {
      // LDLT factors P K Pᵀ = L D Lᵀ.
      *pivots = ldlt_.transpositionsP().transpose() * ldlt_.vectorD();
      return true;
    }
    // Eigen's LDLᵀ pivots on the largest diagonal entry, 1×1 only, so it
    // can eliminate H's null direction before the constraint rows that
    // make K regular, and break down on a zero pivot although K has the
    // right inertia (TP 28: H singular, positive definite on J's null
    // space). K has the right inertia exactly when the condensed matrix
    // S = H + δI + J_AᵀJ_A/μ is positive definite (the −μI block is
    // regular), which Cholesky decides; its pivots then stand for K's.
    if (m() == 0 || !(mu() > 0.0)) return false;
    const auto j_a = matrix_.bottomLeftCorner(m(), n());
    Eigen::MatrixXd condensed =
        matrix_.topLeftCorner(n(), n()).selfadjointView<Eigen::Lower>();
    condensed.noalias() += j_a.transpose() * j_a / mu();
    llt_.compute(condensed);
    if (llt_.info() != Eigen::Success) return false;
    pivots->resize(n() + m());
    pivots->head(n()) =
        Eigen::MatrixXd(llt_.matrixL()).diagonal().array().square();
    pivots->tail(m()).setConstant(-mu());
    condensed_ = true;
    return true;
  }

  void SolveInPlace(Vector* b) const override {
    if (!condensed_) {
      *b = ldlt_.solve(*b);
      return;
    }
    // K z = b through S: S z_x = b_x + J_Aᵀ b_λ/μ, z_λ = (J_A z_x − b_λ)/μ.
    const auto j_a = matrix_.bottomLeftCorner(m(), n());
    const Vector b_lambda = b->tail(m());
    Vector z_x = b->head(n());
    z_x.noalias() += j_a.transpose() * b_lambda / mu();
    z_x = llt_.solve(z_x);
    b->tail(m()) = (j_a * z_x - b_lambda) / mu();
    b->head(n()) = z_x;
  }

  Eigen::MatrixXd matrix_;
  Eigen::LDLT<Eigen::MatrixXd, Eigen::Lower> ldlt_;
  // Fallback when the LDLᵀ breaks down: the Cholesky factor of S, used
  // when condensed_.
  Eigen::LLT<Eigen::MatrixXd, Eigen::Lower> llt_;
  bool condensed_ = false;
};

// Assembles the lower triangle of K directly from the patterns of H and J
// and factors it with a simplicial LDLᵀ in an AMD ordering. The ordering
// and symbolic factorisation are computed once at construction: K's
// pattern is fixed because inactive rows are zeroed (not removed) and the
// δ and −μ diagonals are always stored. Each Solve is then a linear-time
// value copy through precomputed position maps plus numeric factorisations.
// There is no pivoting: any ordering is stable for quasi-definite K, and
// refinement cleans up the rest.
class SparseKktSolver final : public KktSolverBase {
 public:
  SparseKktSolver(const KktSolverOptions& options, const SparseMatrix& hessian,
                  const SparseMatrix& jacobian)
      : KktSolverBase(options, hessian, jacobian) {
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
    // The primal diagonal is (re)written by Factorize, from
    // hessian_diagonal() (0 where H's pattern lacks the entry).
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

  bool Factorize(double delta, Vector* pivots) override {
    double* values = matrix_.valuePtr();
    const Vector& diagonal = hessian_diagonal();
    for (int j = 0; j < n(); ++j) {
      values[diagonal_position_[j]] = diagonal[j] + delta;
    }
    ldlt_.factorize(matrix_);
    if (ldlt_.info() != Eigen::Success) return false;
    // The factorisation is P K P⁻¹ = L D Lᵀ.
    *pivots = ldlt_.permutationPinv() * ldlt_.vectorD();
    return true;
  }

  void SolveInPlace(Vector* b) const override { *b = ldlt_.solve(*b); }

  SparseMatrix matrix_;  // Lower triangle of K(δ).
  // Position in matrix_'s value array of each stored entry of H and J, in
  // column-major iteration order, and of each diagonal entry of K.
  std::vector<int> hessian_to_matrix_;
  std::vector<int> jacobian_to_matrix_;
  std::vector<int> diagonal_position_;
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>>
      ldlt_;
};

bool ValidateOptions(const KktSolverOptions& options, std::string* error) {
  if (options.type != LinearSolverType::DENSE_LDLT &&
      options.type != LinearSolverType::SPARSE_LDLT &&
      options.type != LinearSolverType::SPARSE_CHOLESKY) {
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
    return std::make_unique<DenseKktSolver>(options, hessian, jacobian);
  }
  if (options.type == LinearSolverType::SPARSE_CHOLESKY) {
    return CreateCondensedKktSolver(options, hessian, jacobian, error);
  }
  auto solver = std::make_unique<SparseKktSolver>(options, hessian, jacobian);
  if (!solver->analysis_ok()) {
    *error = "KktSolver: the symbolic sparse LDLT analysis failed.";
    return nullptr;
  }
  return solver;
}

}  // namespace proxnlp::internal
