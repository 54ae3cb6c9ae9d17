#include "supernodal_cholesky.h"

#include <algorithm>
#include <cstddef>

// BLAS and LAPACK, the Fortran interfaces CHOLMOD itself calls.
extern "C" {
void dpotrf_(const char* uplo, const int* n, double* a, const int* lda,
             int* info);
void dsyrk_(const char* uplo, const char* trans, const int* n, const int* k,
            const double* alpha, const double* a, const int* lda,
            const double* beta, double* c, const int* ldc);
void dgemm_(const char* transa, const char* transb, const int* m, const int* n,
            const int* k, const double* alpha, const double* a, const int* lda,
            const double* b, const int* ldb, const double* beta, double* c,
            const int* ldc);
void dtrsm_(const char* side, const char* uplo, const char* transa,
            const char* diag, const int* m, const int* n, const double* alpha,
            const double* a, const int* lda, double* b, const int* ldb);
}

namespace proxnlp::internal {
namespace {

constexpr int kNone = -1;

// CHOLMOD's supernodal layout: supernode s covers columns
// super[s] .. super[s+1]−1; its row indices are rows[row_start[s] ..
// row_start[s+1]−1], the first ones being its own columns in order; its
// values are a dense column-major block at values + value_start[s] with
// one row per row index.
struct Layout {
  explicit Layout(const cholmod_factor& factor)
      : super(static_cast<const int*>(factor.super)),
        row_start(static_cast<const int*>(factor.pi)),
        value_start(static_cast<const int*>(factor.px)),
        rows(static_cast<const int*>(factor.s)),
        values(static_cast<double*>(factor.x)) {}
  int NumColumns(int s) const { return super[s + 1] - super[s]; }
  int NumRows(int s) const { return row_start[s + 1] - row_start[s]; }
  double* Block(int s) const { return values + value_start[s]; }

  const int* super;
  const int* row_start;
  const int* value_start;
  const int* rows;
  double* values;
};

}  // namespace

int SupernodalCholesky::Factorize(const cholmod_sparse& lower, double delta,
                                  cholmod_factor* factor,
                                  cholmod_common* common) {
  if (factor->xtype == CHOLMOD_PATTERN &&
      !cholmod_change_factor(CHOLMOD_REAL, /*to_ll=*/1, /*to_super=*/1,
                             /*to_packed=*/1, /*to_monotonic=*/1, factor,
                             common)) {
    return -2;
  }
  const Layout layout(*factor);
  const int n = static_cast<int>(factor->n);
  const int num_supernodes = static_cast<int>(factor->nsuper);
  local_row_.assign(n, kNone);
  column_supernode_.resize(n);
  for (int s = 0; s < num_supernodes; ++s) {
    std::fill(column_supernode_.begin() + layout.super[s],
              column_supernode_.begin() + layout.super[s + 1], s);
  }
  pending_head_.assign(num_supernodes, kNone);
  pending_next_.assign(num_supernodes, kNone);
  next_row_.assign(num_supernodes, 0);

  const int* a_starts = static_cast<const int*>(lower.p);
  const int* a_rows = static_cast<const int*>(lower.i);
  const double* a_values = static_cast<const double*>(lower.x);
  const size_t nnz = static_cast<size_t>(a_starts[n]);
  const bool reuse = last_factor_ == factor && last_lower_ == &lower &&
                     last_delta_ == delta && last_values_.size() == nnz;
  recompute_.assign(num_supernodes, reuse ? 0 : 1);
  if (reuse) {
    for (int s = 0; s < num_supernodes; ++s) {
      const int begin = a_starts[layout.super[s]];
      const int end = a_starts[layout.super[s + 1]];
      recompute_[s] = !std::equal(a_values + begin, a_values + end,
                                  last_values_.begin() + begin);
    }
  }
  // Puts supernode d in the list of the supernode that owns its next row,
  // next_row_[d], if it has one: that supernode is the next d updates.
  auto wait_for_next_row = [&](int d) {
    if (next_row_[d] >= layout.NumRows(d)) return;
    const int target =
        column_supernode_[layout.rows[layout.row_start[d] + next_row_[d]]];
    pending_next_[d] = pending_head_[target];
    pending_head_[target] = d;
  };
  // Until this factorisation succeeds, the blocks are not reusable.
  last_factor_ = nullptr;
  num_recomputed_ = 0;
  for (int s = 0; s < num_supernodes; ++s) {
    const int first_column = layout.super[s];
    const int num_columns = layout.NumColumns(s);
    const int num_rows = layout.NumRows(s);
    const int* rows = layout.rows + layout.row_start[s];
    for (int d = pending_head_[s]; d != kNone && !recompute_[s];
         d = pending_next_[d]) {
      if (recompute_[d]) recompute_[s] = 1;
    }
    double* block = layout.Block(s);
    if (recompute_[s]) {
      ++num_recomputed_;
      for (int i = 0; i < num_rows; ++i) local_row_[rows[i]] = i;
      std::fill_n(block, static_cast<size_t>(num_rows) * num_columns, 0.0);
      // Scatter A's columns (and δ) into the block.
      for (int j = 0; j < num_columns; ++j) {
        const int k = first_column + j;
        double* column = block + static_cast<size_t>(j) * num_rows;
        for (int p = a_starts[k]; p < a_starts[k + 1]; ++p) {
          if (a_rows[p] >= k) column[local_row_[a_rows[p]]] += a_values[p];
        }
        column[j] += delta;
      }
    }

    // Updates from every earlier supernode with rows in these columns;
    // each then waits for the supernode of its next row.
    int d = pending_head_[s];
    pending_head_[s] = kNone;
    while (d != kNone) {
      const int next_in_list = pending_next_[d];
      next_row_[d] = recompute_[s]
                         ? UpdateFromDescendant(*factor, d, next_row_[d], s)
                         : EndOfRowsIn(*factor, d, next_row_[d], s);
      wait_for_next_row(d);
      d = next_in_list;
    }

    // s's first row below its own columns.
    next_row_[s] = num_columns;
    if (!recompute_[s]) {
      wait_for_next_row(s);
      continue;
    }
    // L_ss = chol(block's top), L_rest = rest · L_ss⁻ᵀ.
    int info = 0;
    dpotrf_("L", &num_columns, block, &num_rows, &info);
    for (int j = 0; info == 0 && j < num_columns; ++j) {
      // dpotrf lets a NaN pivot through.
      if (!(block[static_cast<size_t>(j) * num_rows + j] > 0.0)) info = j + 1;
    }
    if (info != 0) {
      factor->minor = static_cast<size_t>(first_column + info - 1);
      return first_column + info - 1;
    }
    const int num_below = num_rows - num_columns;
    if (num_below > 0) {
      const double one = 1.0;
      dtrsm_("R", "L", "T", "N", &num_below, &num_columns, &one, block,
             &num_rows, block + num_columns, &num_rows);
    }
    wait_for_next_row(s);
  }
  factor->minor = static_cast<size_t>(n);
  last_values_.assign(a_values, a_values + nnz);
  last_delta_ = delta;
  last_lower_ = &lower;
  last_factor_ = factor;
  return -1;
}

int SupernodalCholesky::EndOfRowsIn(const cholmod_factor& factor, int d,
                                    int first, int s) const {
  const Layout layout(factor);
  const int num_rows_d = layout.NumRows(d);
  const int* rows_d = layout.rows + layout.row_start[d];
  const int end_column = layout.super[s + 1];
  int last = first;
  while (last < num_rows_d && rows_d[last] < end_column) ++last;
  return last;
}

int SupernodalCholesky::UpdateFromDescendant(const cholmod_factor& factor,
                                             int d, int first, int s) {
  const Layout layout(factor);
  const int num_rows_d = layout.NumRows(d);
  const int num_columns_d = layout.NumColumns(d);
  const int* rows_d = layout.rows + layout.row_start[d];
  const int last = EndOfRowsIn(factor, d, first, s);
  // Rows of d in s's columns (the update's columns), and all of d's rows
  // from there on (its rows).
  const int num_inside = last - first;
  const int num_all = num_rows_d - first;
  const size_t size = static_cast<size_t>(num_all) * num_inside;
  if (update_.size() < size) update_.resize(size);
  const double* l_d = layout.Block(d) + first;
  const double one = 1.0;
  const double zero = 0.0;
  dsyrk_("L", "N", &num_inside, &num_columns_d, &one, l_d, &num_rows_d, &zero,
         update_.data(), &num_all);
  const int num_below = num_all - num_inside;
  if (num_below > 0) {
    dgemm_("N", "T", &num_below, &num_inside, &num_columns_d, &one,
           l_d + num_inside, &num_rows_d, l_d, &num_rows_d, &zero,
           update_.data() + num_inside, &num_all);
  }

  double* block = layout.Block(s);
  const int num_rows_s = layout.NumRows(s);
  const int first_column = layout.super[s];
  for (int j = 0; j < num_inside; ++j) {
    double* column =
        block +
        static_cast<size_t>(rows_d[first + j] - first_column) * num_rows_s;
    const double* update = update_.data() + static_cast<size_t>(j) * num_all;
    for (int i = j; i < num_all; ++i) {
      column[local_row_[rows_d[first + i]]] -= update[i];
    }
  }
  return last;
}

}  // namespace proxnlp::internal
