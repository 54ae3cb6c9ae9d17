#include "block_sparse_pattern.h"

#include <algorithm>
#include <numeric>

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
  // Blocks of each column block, sorted by row block: in compressed-column
  // storage each column then lists the blocks' row ranges in order.
  std::vector<std::vector<int>> blocks_of_column(col_sizes_.size());
  for (int id = 0; id < static_cast<int>(blocks_.size()); ++id) {
    blocks_of_column[blocks_[id].col_block].push_back(id);
  }
  first_column_.assign(blocks_.size(), 0);
  skip_.assign(blocks_.size(), 0);
  int total = 0;
  for (const Block& block : blocks_) total += col_sizes_[block.col_block];
  column_starts_.resize(total);
  int next = 0;
  for (int id = 0; id < static_cast<int>(blocks_.size()); ++id) {
    first_column_[id] = next;
    next += col_sizes_[blocks_[id].col_block];
    skip_[id] =
        (lower_triangular_ && blocks_[id].row_block == blocks_[id].col_block)
            ? 1
            : 0;
  }

  std::vector<int> outer(num_cols + 1, 0);
  std::vector<int> inner;
  for (size_t cb = 0; cb < col_sizes_.size(); ++cb) {
    std::vector<int>& ids = blocks_of_column[cb];
    std::sort(ids.begin(), ids.end(), [&](int a, int b) {
      return blocks_[a].row_block < blocks_[b].row_block;
    });
    for (int c = 0; c < col_sizes_[cb]; ++c) {
      const int column = col_offsets_[cb] + c;
      outer[column] = static_cast<int>(inner.size());
      for (int id : ids) {
        const int rb = blocks_[id].row_block;
        const int first_row = skip_[id] ? c : 0;
        // The block's first stored entry in this column: local row 0, or
        // local row c for a diagonal block (ValueIndex subtracts c then).
        column_starts_[first_column_[id] + c] = static_cast<int>(inner.size());
        for (int r = first_row; r < row_sizes_[rb]; ++r) {
          inner.push_back(row_offsets_[rb] + r);
        }
      }
    }
  }
  outer[num_cols] = static_cast<int>(inner.size());
  matrix->resize(num_rows, num_cols);
  matrix->resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
  std::copy(outer.begin(), outer.end(), matrix->outerIndexPtr());
  std::copy(inner.begin(), inner.end(), matrix->innerIndexPtr());
  std::fill(matrix->valuePtr(), matrix->valuePtr() + inner.size(), 0.0);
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

}  // namespace proxnlp::internal
