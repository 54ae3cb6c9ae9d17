// The one wrapper of CHOLMOD: a sparse Cholesky factorisation S + δI = LLᵀ
// (or LDLᵀ) of a symmetric matrix whose pattern is fixed at Analyze and
// whose values are written in place between factorisations. Supernodal
// factors get their numeric phase from SupernodalCholesky, simplicial ones
// from CHOLMOD itself.

#ifndef PROXNLP_SRC_CHOLMOD_CHOLESKY_H_
#define PROXNLP_SRC_CHOLMOD_CHOLESKY_H_

#include <vector>

#include "Eigen/Core"
#include "cholmod.h"
#include "supernodal_cholesky.h"

namespace proxnlp::internal {

// Owns a cholmod_common and what was allocated with it, so that every exit
// path frees them.
class CholmodCholesky {
 public:
  CholmodCholesky();
  ~CholmodCholesky();
  CholmodCholesky(const CholmodCholesky&) = delete;
  CholmodCholesky& operator=(const CholmodCholesky&) = delete;

  // Analyses the n×n symmetric matrix S whose lower triangle has the given
  // CSC pattern (sorted, diagonal included) and creates CHOLMOD's matrix
  // for it. `entry_positions` receives, for each entry of the given
  // pattern, its index in values(). Returns false when CHOLMOD fails.
  bool Analyze(int n, const std::vector<int>& column_starts,
               const std::vector<int>& rows, std::vector<int>* entry_positions);

  // S's values, laid out as Analyze said; zero after Analyze.
  double* values() { return static_cast<double*>(matrix_->x); }

  enum class Factorization {
    kPositiveDefinite,
    kNotPositiveDefinite,
    kNearlySingular
  };

  // Factors S + δI. Not positive definite: CHOLMOD met a non-positive
  // pivot. Nearly singular: some pivot L_kk² is at most
  // `pivot_relative_tolerance` times its diagonal entry, i.e. it is what
  // cancellation leaves rather than curvature. The test is per pivot, as in
  // the LDLᵀ solvers, so that a badly scaled but regular matrix is not
  // mistaken for a singular one.
  Factorization Factorize(double delta, double pivot_relative_tolerance);

  // b ← (S + δI)⁻¹ b for the last successful Factorize; false when
  // CHOLMOD's solve fails.
  bool SolveInPlace(Eigen::VectorXd* b);

 private:
  void ComputeMatrixDiagonal();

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

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_CHOLMOD_CHOLESKY_H_
