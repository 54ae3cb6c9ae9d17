// The sparsity pattern of a matrix made of dense blocks, and where each
// block's entries live in the compressed-column value array, so that
// assembling a matrix per iteration is a linear-time copy into a pattern
// computed once.

#ifndef PROXNLP_SRC_BLOCK_SPARSE_PATTERN_H_
#define PROXNLP_SRC_BLOCK_SPARSE_PATTERN_H_

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "Eigen/SparseCore"

namespace proxnlp::internal {

class BlockSparsePattern {
 public:
  // Row blocks and column blocks given by their sizes. With
  // `lower_triangular`, the matrix is square with the same blocks for rows
  // and columns and only entries on or below the diagonal are stored.
  BlockSparsePattern(std::vector<int> row_block_sizes,
                     std::vector<int> col_block_sizes, bool lower_triangular);

  // Declares block (row_block, col_block) nonzero and returns its id (the
  // same id when the block was already added). With lower_triangular,
  // row_block >= col_block is required.
  int AddBlock(int row_block, int col_block);

  // Builds the pattern (values zero) once all blocks are added.
  void Finalize(Eigen::SparseMatrix<double>* matrix);

  // Id of an added block; -1 if the block was not added.
  int BlockId(int row_block, int col_block) const;

  // Index into the value array of the block's entry (row, col), local
  // coordinates. For a diagonal block of a lower-triangular pattern, row
  // must be >= col.
  int ValueIndex(int block_id, int row, int col) const {
    return column_starts_[first_column_[block_id] + col] + row -
           skip_[block_id] * col;
  }

  // Adds the dense row-major block `values` (rows × cols of the block) into
  // `matrix_values`; diagonal blocks of a lower-triangular pattern take only
  // their lower triangle.
  void AddDenseBlock(int block_id, const double* values,
                     double* matrix_values) const;

  // Adds aᵀb into `matrix_values`, a and b row-major with `depth` rows and
  // the block's rows and columns as columns: a Gauss–Newton block JₚᵀJ_q
  // without a temporary. Each entry is 0 + Σₖ a_kr b_kc summed in order of
  // k, which is what Eigen's coefficient-wise product computes for small
  // dynamic matrices (depth + rows + cols < 20, all pose-graph blocks), so
  // that the Hessian is bit for bit the one `out.noalias() += aᵀ * b` gave.
  void AddTransposeProduct(int block_id, const double* a, const double* b,
                           int depth, double* matrix_values) const;

  int row_block_offset(int row_block) const { return row_offsets_[row_block]; }
  int col_block_offset(int col_block) const { return col_offsets_[col_block]; }

 private:
  struct Block {
    int row_block;
    int col_block;
  };
  static int64_t Key(int row_block, int col_block) {
    return (static_cast<int64_t>(row_block) << 32) | col_block;
  }

  std::vector<int> row_sizes_, col_sizes_, row_offsets_, col_offsets_;
  bool lower_triangular_;
  std::vector<Block> blocks_;
  std::unordered_map<int64_t, int> id_of_;
  // Per block: index into column_starts_ of its first column, and whether it
  // is a diagonal block of a lower-triangular pattern (its column c starts at
  // local row c, so entry (r, c) is at start + r − c).
  std::vector<int> first_column_;
  std::vector<int> skip_;
  // Per block and column: value index of the block's first stored entry in
  // that column.
  std::vector<int> column_starts_;
};

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_BLOCK_SPARSE_PATTERN_H_
