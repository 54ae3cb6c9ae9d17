#include "block_sparse_pattern.h"

#include <algorithm>
#include <numeric>
#include <type_traits>

#include "glog/logging.h"

namespace proxnlp::internal {
namespace {

std::vector<int> Offsets(const std::vector<int>& sizes) {
  std::vector<int> offsets(sizes.size() + 1, 0);
  std::partial_sum(sizes.begin(), sizes.end(), offsets.begin() + 1);
  return offsets;
}

}  // namespace

BlockSparsePattern::BlockSparsePattern(std::vector<int> row_block_sizes,
                                       std::vector<int> col_block_sizes,
                                       bool lower_triangular)
    : row_sizes_(std::move(row_block_sizes)),
      col_sizes_(std::move(col_block_sizes)),
      lower_triangular_(lower_triangular) {
  row_offsets_ = Offsets(row_sizes_);
  col_offsets_ = Offsets(col_sizes_);
}

int BlockSparsePattern::AddBlock(int row_block, int col_block) {
  DCHECK(!lower_triangular_ || row_block >= col_block);
  const auto [entry, inserted] = id_of_.emplace(
      Key(row_block, col_block), static_cast<int>(blocks_.size()));
  if (inserted) blocks_.push_back({row_block, col_block});
  return entry->second;
}

int BlockSparsePattern::BlockId(int row_block, int col_block) const {
  auto found = id_of_.find(Key(row_block, col_block));
  return found == id_of_.end() ? -1 : found->second;
}

void BlockSparsePattern::Finalize(Eigen::SparseMatrix<double>* matrix) {
  const int num_rows = row_offsets_.back();
  const int num_cols = col_offsets_.back();
  const int num_blocks = static_cast<int>(blocks_.size());
  const int num_col_blocks = static_cast<int>(col_sizes_.size());
  first_column_.assign(num_blocks, 0);
  skip_.assign(num_blocks, 0);
  int total = 0;
  Eigen::Index num_entries = 0;
  for (int id = 0; id < num_blocks; ++id) {
    const Block& block = blocks_[id];
    const int rows = row_sizes_[block.row_block];
    const int cols = col_sizes_[block.col_block];
    first_column_[id] = total;
    total += cols;
    skip_[id] =
        (lower_triangular_ && block.row_block == block.col_block) ? 1 : 0;
    // A diagonal block of a lower triangle stores rows c .. rows−1 of its
    // column c.
    num_entries +=
        skip_[id] ? static_cast<Eigen::Index>(cols) * (2 * rows - cols + 1) / 2
                  : static_cast<Eigen::Index>(rows) * cols;
  }
  column_starts_.resize(total);

  // Blocks grouped by column block (a counting sort), each group sorted by
  // row block: in compressed-column storage each column then lists the
  // blocks' row ranges in order.
  std::vector<int> group_starts(num_col_blocks + 1, 0);
  for (const Block& block : blocks_) ++group_starts[block.col_block + 1];
  std::partial_sum(group_starts.begin(), group_starts.end(),
                   group_starts.begin());
  std::vector<int> by_column(num_blocks);
  {
    std::vector<int> next(group_starts.begin(), group_starts.end() - 1);
    for (int id = 0; id < num_blocks; ++id) {
      by_column[next[blocks_[id].col_block]++] = id;
    }
  }

  matrix->resize(num_rows, num_cols);
  matrix->resizeNonZeros(num_entries);
  int* outer = matrix->outerIndexPtr();
  int* inner = matrix->innerIndexPtr();
  int next_entry = 0;
  for (int cb = 0; cb < num_col_blocks; ++cb) {
    int* ids_begin = by_column.data() + group_starts[cb];
    int* ids_end = by_column.data() + group_starts[cb + 1];
    std::sort(ids_begin, ids_end, [&](int a, int b) {
      return blocks_[a].row_block < blocks_[b].row_block;
    });
    for (int c = 0; c < col_sizes_[cb]; ++c) {
      outer[col_offsets_[cb] + c] = next_entry;
      for (const int* id = ids_begin; id != ids_end; ++id) {
        const int rb = blocks_[*id].row_block;
        const int first_row = skip_[*id] ? c : 0;
        // The block's first stored entry in this column: local row 0, or
        // local row c for a diagonal block (ValueIndex subtracts c then).
        column_starts_[first_column_[*id] + c] = next_entry;
        for (int r = first_row; r < row_sizes_[rb]; ++r) {
          inner[next_entry++] = row_offsets_[rb] + r;
        }
      }
    }
  }
  outer[num_cols] = next_entry;
  DCHECK_EQ(next_entry, num_entries);
  std::fill(matrix->valuePtr(), matrix->valuePtr() + num_entries, 0.0);
}

void BlockSparsePattern::AddDenseBlock(int block_id, const double* values,
                                       double* matrix_values) const {
  const Block& block = blocks_[block_id];
  const int rows = row_sizes_[block.row_block];
  const int cols = col_sizes_[block.col_block];
  for (int c = 0; c < cols; ++c) {
    const int first_row = skip_[block_id] ? c : 0;
    double* column = matrix_values + ValueIndex(block_id, 0, c);
    for (int r = first_row; r < rows; ++r) {
      column[r] += values[r * cols + c];
    }
  }
}

namespace {

// The loops of AddTransposeProduct; fixed sizes (the common pose-graph
// blocks) let the compiler unroll them. Same operations in the same order.
template <int kRows, int kCols, int kDepth>
void AddTransposeProductLoops(int rows, int cols, int depth, bool diagonal,
                              const double* a, const double* b,
                              const int* column_value_index,
                              double* matrix_values) {
  if (kRows > 0) rows = kRows;
  if (kCols > 0) cols = kCols;
  if (kDepth > 0) depth = kDepth;
  // The sums of one column, k outermost so that the rows vectorise; each
  // sum still runs over k in order.
  constexpr int kMaxRows = 16;
  double sums[kMaxRows];
  for (int c = 0; c < cols; ++c) {
    double* column = matrix_values + column_value_index[c];
    for (int r0 = 0; r0 < rows; r0 += kMaxRows) {
      const int r1 = std::min(rows, r0 + kMaxRows);
      for (int r = r0; r < r1; ++r) sums[r - r0] = 0.0;
      for (int k = 0; k < depth; ++k) {
        const double b_kc = b[k * cols + c];
        const double* a_k = a + k * rows;
        for (int r = r0; r < r1; ++r) sums[r - r0] += a_k[r] * b_kc;
      }
      for (int r = std::max(r0, diagonal ? c : 0); r < r1; ++r) {
        column[r] += 0.0 + sums[r - r0];
      }
    }
  }
}

}  // namespace

void BlockSparsePattern::AddTransposeProduct(int block_id, const double* a,
                                             const double* b, int depth,
                                             double* matrix_values) const {
  const Block& block = blocks_[block_id];
  const int rows = row_sizes_[block.row_block];
  const int cols = col_sizes_[block.col_block];
  const bool diagonal = skip_[block_id] != 0;
  // On the stack for the usual block sizes: this runs for every block of
  // every evaluation. Where row 0 of each column of the block would be
  // (ValueIndex(id, 0, c)).
  constexpr int kMaxStackColumns = 32;
  int stack_indices[kMaxStackColumns];
  std::vector<int> heap_indices;
  int* indices = stack_indices;
  if (cols > kMaxStackColumns) {
    heap_indices.resize(cols);
    indices = heap_indices.data();
  }
  for (int c = 0; c < cols; ++c) indices[c] = ValueIndex(block_id, 0, c);
  // The fixed sizes of pose graphs (3 × 3 blocks of 3 or 6 residuals) and
  // of bundle adjustment (9-parameter cameras, 3-parameter points, 2
  // residuals).
  auto fixed = [&](auto rows_tag, auto cols_tag, auto depth_tag) {
    AddTransposeProductLoops<decltype(rows_tag)::value,
                             decltype(cols_tag)::value,
                             decltype(depth_tag)::value>(
        rows, cols, depth, diagonal, a, b, indices, matrix_values);
  };
  using Three = std::integral_constant<int, 3>;
  using Nine = std::integral_constant<int, 9>;
  using Two = std::integral_constant<int, 2>;
  using Six = std::integral_constant<int, 6>;
  if (rows == 3 && cols == 3 && depth == 3) {
    return fixed(Three(), Three(), Three());
  }
  if (rows == 3 && cols == 3 && depth == 6) {
    return fixed(Three(), Three(), Six());
  }
  if (depth == 2 && (rows == 3 || rows == 9) && (cols == 3 || cols == 9)) {
    if (rows == 3 && cols == 3) return fixed(Three(), Three(), Two());
    if (rows == 9 && cols == 9) return fixed(Nine(), Nine(), Two());
    if (rows == 3) return fixed(Three(), Nine(), Two());
    return fixed(Nine(), Three(), Two());
  }
  AddTransposeProductLoops<0, 0, 0>(rows, cols, depth, diagonal, a, b,
                                    indices, matrix_values);
}

}  // namespace proxnlp::internal
