#include "kkt_solver_base.h"

#include <cstdint>
#include <string>
#include <vector>

#include "iterative_refinement.h"

namespace proxnlp::internal {

SparsityPattern::SparsityPattern(const SparseMatrix& matrix)
    : rows_(matrix.rows()),
      cols_(matrix.cols()),
      num_entries_(matrix.nonZeros()),
      hash_(Hash(matrix)) {}

namespace {

// FNV-1a in four interleaved lanes, word k going to lane k mod 4: the lanes
// keep four multiplications in flight instead of chaining each on the one
// before. Order-sensitive within each lane.
class LaneHash {
 public:
  void Add(const SparseMatrix::StorageIndex* words, Eigen::Index size) {
    Eigen::Index k = 0;
    for (; k < size && position_ % 4 != 0; ++k) AddOne(words[k]);
    const Eigen::Index groups_begin = k;
    for (; k + 4 <= size; k += 4) {
      for (int lane = 0; lane < 4; ++lane) {
        lanes_[lane] = Mix(lanes_[lane], words[k + lane]);
      }
    }
    position_ += k - groups_begin;
    for (; k < size; ++k) AddOne(words[k]);
  }
  void AddOne(SparseMatrix::StorageIndex word) {
    lanes_[position_ % 4] = Mix(lanes_[position_ % 4], word);
    ++position_;
  }
  std::uint64_t Value() const {
    std::uint64_t hash = kBasis;
    for (std::uint64_t lane : lanes_) hash = (hash ^ lane) * kPrime;
    return hash;
  }

 private:
  static constexpr std::uint64_t kPrime = 0x100000001b3ull;
  static constexpr std::uint64_t kBasis = 0xcbf29ce484222325ull;
  static std::uint64_t Mix(std::uint64_t lane,
                           SparseMatrix::StorageIndex word) {
    return (lane ^ static_cast<std::uint32_t>(word)) * kPrime;
  }
  std::uint64_t lanes_[4] = {kBasis, kBasis ^ 1, kBasis ^ 2, kBasis ^ 3};
  Eigen::Index position_ = 0;
};

}  // namespace

std::uint64_t SparsityPattern::Hash(const SparseMatrix& matrix) {
  // Over the column starts, then the row indices, in storage order, so that
  // moving an entry to another row or column changes it. An uncompressed
  // matrix hashes as its compressed form.
  LaneHash starts;
  LaneHash rows;
  if (matrix.isCompressed()) {
    starts.Add(matrix.outerIndexPtr(), matrix.outerSize() + 1);
    rows.Add(matrix.innerIndexPtr(), matrix.nonZeros());
  } else {
    SparseMatrix::StorageIndex start = 0;
    for (Eigen::Index j = 0; j < matrix.outerSize(); ++j) {
      starts.AddOne(start);
      for (SparseMatrix::InnerIterator it(matrix, j); it; ++it) {
        rows.AddOne(static_cast<SparseMatrix::StorageIndex>(it.row()));
        ++start;
      }
    }
    starts.AddOne(start);
  }
  return starts.Value() ^ (rows.Value() * 0x9e3779b97f4a7c15ull);
}

bool SparsityPattern::Matches(const SparseMatrix& matrix) const {
  return matrix.rows() == rows_ && matrix.cols() == cols_ &&
         matrix.nonZeros() == num_entries_ && Hash(matrix) == hash_;
}

KktSolverBase::KktSolverBase(const KktSolverOptions& options,
                             const SparseMatrix& hessian,
                             const SparseMatrix& jacobian)
    : options_(options),
      n_(static_cast<int>(hessian.cols())),
      m_(static_cast<int>(jacobian.rows())),
      hessian_pattern_(hessian),
      jacobian_pattern_(jacobian),
      mask_(m_) {
  // The solve's vectors at their sizes now, so that no solve allocates.
  for (Vector* v : {&rhs_, &solution_, &refinement_.residual,
                    &refinement_.candidate, &refinement_.candidate_residual}) {
    v->resize(n_ + m_);
  }
}

bool KktSolverBase::Solve(const SparseMatrix& hessian,
                          const SparseMatrix& jacobian,
                          const std::vector<bool>& active, double mu,
                          const Vector& r_x, const Vector& r_lambda, Vector* dx,
                          Vector* dlambda, KktSolveStats* stats,
                          std::string* error) {
  return TrySolve(hessian, jacobian, active, mu, r_x, r_lambda, dx, dlambda,
                  stats, error) == SolveOutcome::kSolved;
}

KktSolverBase::SolveOutcome KktSolverBase::TrySolve(
    const SparseMatrix& hessian, const SparseMatrix& jacobian,
    const std::vector<bool>& active, double mu, const Vector& r_x,
    const Vector& r_lambda, Vector* dx, Vector* dlambda, KktSolveStats* stats,
    std::string* error) {
  KktSolveStats local_stats;
  if (stats == nullptr) stats = &local_stats;
  *stats = KktSolveStats();
  if (!ValidateSolveInput(hessian, jacobian, active, mu, r_x, r_lambda, dx,
                          dlambda, error)) {
    return SolveOutcome::kInvalidInput;
  }
  const int size = n_ + m_;
  if (size == 0) {
    dx->resize(0);
    dlambda->resize(0);
    return SolveOutcome::kSolved;
  }

  has_factorization_ = false;
  for (int i = 0; i < m_; ++i) mask_[i] = active[i] ? 1.0 : 0.0;
  mu_ = mu;
  AssembleValues(hessian, jacobian, active, mu);

  Vector& rhs = rhs_;
  rhs.resize(size);
  // Sized with the others, although only a rejected step uses it.
  row_sums_.resize(size);
  rhs.head(n_) = r_x;
  rhs.tail(m_) = r_lambda;

  double delta = 0.0;
  const SolveOutcome regularization = FindRegularization(stats, &delta, error);
  if (regularization != SolveOutcome::kSolved) return regularization;
  stats->regularization = delta;

  Vector& solution = solution_;
  solution = -rhs;
  if (!SolveInPlace(jacobian, &solution) || !solution.allFinite()) {
    *error = "KktSolver: the factorisation with regularization " +
             std::to_string(delta) + " produced a non-finite solution.";
    return SolveOutcome::kInaccurate;
  }
  const RefinementResult refinement = RefineSolution(
      [&](const Vector& v, Vector* out) {
        MultiplyKkt(hessian, jacobian, mask_, mu_, delta, v, out);
      },
      [&](Vector* b) { return SolveInPlace(jacobian, b); }, rhs,
      options_.refinement_relative_tolerance, options_.max_num_refinement_steps,
      &solution, &refinement_);
  stats->num_refinement_steps = refinement.num_steps;
  stats->residual_norm = refinement.residual_norm;
  // The scale's ‖K(δ)‖∞ term only when the residual needs it: it costs a
  // pass over H and J, and the answer is the same.
  const double rhs_scale = 1.0 + rhs.lpNorm<Eigen::Infinity>();
  if (!AcceptsRefinedStep(refinement.residual_norm, rhs_scale) &&
      !AcceptsRefinedStep(
          refinement.residual_norm,
          rhs_scale +
              KktInfNorm(hessian, jacobian, mask_, mu_, delta, &row_sums_) *
                  solution.lpNorm<Eigen::Infinity>())) {
    *error = "KktSolver: the refined step's residual " +
             std::to_string(refinement.residual_norm) +
             " is above the acceptance tolerance.";
    return SolveOutcome::kInaccurate;
  }

  previous_regularization_ = delta;
  has_factorization_ = true;
  *dx = solution.head(n_);
  *dlambda = solution.tail(m_);
  return SolveOutcome::kSolved;
}

bool KktSolverBase::ApplyLastFactorization(const SparseMatrix& jacobian,
                                           Vector* z) {
  if (!has_factorization_ || z->size() != n_ + m_) return false;
  return SolveInPlace(jacobian, z) && z->allFinite();
}

bool KktSolverBase::ValidateSolveInput(const SparseMatrix& hessian,
                                       const SparseMatrix& jacobian,
                                       const std::vector<bool>& active,
                                       double mu, const Vector& r_x,
                                       const Vector& r_lambda, const Vector* dx,
                                       const Vector* dlambda,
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

KktSolverBase::SolveOutcome KktSolverBase::FindRegularization(
    KktSolveStats* stats, double* delta, std::string* error) {
  std::string& rejection = rejection_;
  for (RegularizationTrials trials(options_, previous_regularization_);
       !trials.exhausted(); trials.Next()) {
    const double trial = trials.value();
    ++stats->num_factorizations;
    switch (Factorize(trial, &rejection)) {
      case Inertia::kWanted:
        *delta = trial;
        return SolveOutcome::kSolved;
      case Inertia::kWrong:
        break;
      case Inertia::kUndecided:
        *error = "KktSolver: at regularization " + std::to_string(trial) +
                 ", " + rejection + ".";
        return SolveOutcome::kInaccurate;
    }
  }
  *error = "KktSolver: no regularization up to max_regularization = " +
           std::to_string(options_.max_regularization) +
           " gives a factorisation with the right inertia; at the largest "
           "regularization tried, " +
           rejection + ".";
  return SolveOutcome::kNoRegularization;
}

}  // namespace proxnlp::internal
