#ifndef PROXNLP_SRC_SUPERNODAL_CHOLESKY_H_
#define PROXNLP_SRC_SUPERNODAL_CHOLESKY_H_

#include <vector>

#include "cholmod.h"

namespace proxnlp::internal {

// The numeric phase of a supernodal Cholesky factorisation A + δI = LLᵀ,
// written into a supernodal factor that cholmod_analyze built: CHOLMOD's
// symbolic structure (supernodes, row patterns, value layout) and its solve
// routines stay in use; only cholmod_factorize's numeric phase is replaced.
//
// Why not cholmod_factorize: Debian's CHOLMOD opens several OpenMP
// parallel regions per supernode, and even run on one thread each region
// allocates and frees a team and makes a futex system call. On
// parking-garage (about 5800 futex calls per factorisation) that was a third
// of the constrained solve's time (docs/benchmarks_scale.md); this is the
// same left-looking algorithm (dense blocks, BLAS/LAPACK for every block
// operation) without the regions. It is serial, as the whole factorisation
// path is (num_threads parallelises the evaluation only).
class SupernodalCholesky {
 public:
  // Factors lower + δI into `factor`. `lower` is the lower triangle of A
  // in CSC form (rows ≥ column), n×n in the factor's order; `factor` is a
  // supernodal factor of A's pattern from cholmod_analyze (symbolic or
  // already numeric, int indices, real values). Returns −1 on success;
  // otherwise the first column whose pivot is not positive (or not a
  // number), with factor->minor set to it and the factor's values
  // meaningless, as after cholmod_factorize with quick_return_if_not_posdef.
  // Returns −2, leaving `factor` untouched, when CHOLMOD cannot allocate
  // the numeric storage.
  //
  // After a success, a call with the same `lower` (same pattern, new
  // values) into the same factor with the same δ recomputes only the
  // supernodes whose columns of A changed and those that descendants so
  // recomputed update; the others keep their blocks, which depend on
  // nothing that changed. The hard-bound re-solves change a few
  // coordinates (their rows and columns masked or restored); on
  // parking-garage a third to a half of the supernodes are then skipped.
  int Factorize(const cholmod_sparse& lower, double delta,
                cholmod_factor* factor, cholmod_common* common);

  // Supernodes the last Factorize computed (all of them unless it reused
  // the previous factor).
  int num_recomputed_supernodes() const { return num_recomputed_; }

 private:
  // Position just past the rows of supernode d, from position `first` of
  // its row list on, that lie in supernode s's columns.
  int EndOfRowsIn(const cholmod_factor& factor, int d, int first, int s) const;
  // Adds −L_d L_d(rows in s)ᵀ, for one descendant supernode d of s, to
  // supernode s's block. `first` is the position (in d's row list) of d's
  // first row in s's column range; returns the position just past them.
  int UpdateFromDescendant(const cholmod_factor& factor, int d, int first,
                           int s);

  // Row → position of that row in the current supernode's row list.
  std::vector<int> local_row_;
  // Column → its supernode.
  std::vector<int> column_supernode_;
  // Supernodes whose next update goes to supernode s form a singly linked
  // list: pending_head_[s], then pending_next_[d].
  std::vector<int> pending_head_;
  std::vector<int> pending_next_;
  // Per supernode d, the position in d's row list of its first row that
  // has not yet been used to update a later supernode.
  std::vector<int> next_row_;
  // The dense update block C = L_d(rows ≥ s) L_d(rows in s)ᵀ.
  std::vector<double> update_;
  // Per supernode, whether this factorisation recomputes it.
  std::vector<char> recompute_;
  int num_recomputed_ = 0;
  // What the last successful factorisation was of: A's values (in
  // `lower`'s order), δ, and the two objects, for the reuse above.
  std::vector<double> last_values_;
  double last_delta_ = 0.0;
  const cholmod_sparse* last_lower_ = nullptr;
  const cholmod_factor* last_factor_ = nullptr;
};

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_SUPERNODAL_CHOLESKY_H_
