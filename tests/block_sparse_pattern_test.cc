// Tests of BlockSparsePattern: the compressed-column pattern built from dense
// blocks, ValueIndex and AddDenseBlock must reproduce a dense reference matrix
// exactly, for lower-triangular and rectangular patterns.

#include "block_sparse_pattern.h"

#include <cmath>
#include <utility>
#include <vector>

#include "Eigen/Core"
#include "Eigen/SparseCore"
#include "gtest/gtest.h"

namespace proxnlp::internal {
namespace {

using RowMajorMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Deterministic, distinct, nonzero entries.
RowMajorMatrix BlockValues(int rows, int cols, int seed) {
  RowMajorMatrix values(rows, cols);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      values(r, c) = 1.0 + seed * 100.0 + r * 10.0 + c + 0.25 * seed;
    }
  }
  return values;
}

std::vector<int> Offsets(const std::vector<int>& sizes) {
  std::vector<int> offsets(1, 0);
  for (int size : sizes) offsets.push_back(offsets.back() + size);
  return offsets;
}

// Checks that the stored pattern is sorted and exactly the structural
// nonzeros of `expected_structure`.
void ExpectPattern(const Eigen::SparseMatrix<double>& matrix,
                   const Eigen::MatrixXi& expected_structure) {
  ASSERT_EQ(matrix.rows(), expected_structure.rows());
  ASSERT_EQ(matrix.cols(), expected_structure.cols());
  ASSERT_TRUE(matrix.isCompressed());
  EXPECT_EQ(matrix.nonZeros(), expected_structure.sum());
  Eigen::MatrixXi structure =
      Eigen::MatrixXi::Zero(matrix.rows(), matrix.cols());
  for (int c = 0; c < matrix.cols(); ++c) {
    int previous_row = -1;
    for (int k = matrix.outerIndexPtr()[c]; k < matrix.outerIndexPtr()[c + 1];
         ++k) {
      const int r = matrix.innerIndexPtr()[k];
      EXPECT_GT(r, previous_row) << "column " << c << " is not sorted";
      previous_row = r;
      structure(r, c) += 1;
    }
  }
  EXPECT_EQ(structure, expected_structure);
}

TEST(BlockSparsePattern, LowerTriangularMatchesDenseReference) {
  const std::vector<int> sizes = {2, 1, 3, 2};
  const std::vector<int> offsets = Offsets(sizes);
  BlockSparsePattern pattern(sizes, sizes, /*lower_triangular=*/true);
  // Out of order, with a duplicate; block (3, 1) and (2, 1) are absent.
  const std::vector<std::pair<int, int>> blocks = {
      {2, 2}, {0, 0}, {2, 0}, {3, 3}, {1, 1}, {3, 0}, {1, 0}, {3, 2}, {2, 0}};
  for (const auto& [r, c] : blocks) pattern.AddBlock(r, c);
  Eigen::SparseMatrix<double> matrix;
  pattern.Finalize(&matrix);

  const int n = offsets.back();
  Eigen::MatrixXi structure = Eigen::MatrixXi::Zero(n, n);
  Eigen::MatrixXd reference = Eigen::MatrixXd::Zero(n, n);
  int seed = 0;
  for (int rb = 0; rb < 4; ++rb) {
    for (int cb = 0; cb <= rb; ++cb) {
      const int id = pattern.BlockId(rb, cb);
      const bool added = (rb == cb) || (rb == 2 && cb == 0) ||
                         (rb == 3 && cb == 0) || (rb == 1 && cb == 0) ||
                         (rb == 3 && cb == 2);
      if (!added) {
        EXPECT_EQ(id, -1) << "block (" << rb << ", " << cb << ")";
        continue;
      }
      ASSERT_GE(id, 0) << "block (" << rb << ", " << cb << ")";
      const RowMajorMatrix values = BlockValues(sizes[rb], sizes[cb], ++seed);
      // Twice: AddDenseBlock accumulates.
      pattern.AddDenseBlock(id, values.data(), matrix.valuePtr());
      pattern.AddDenseBlock(id, values.data(), matrix.valuePtr());
      for (int r = 0; r < sizes[rb]; ++r) {
        for (int c = 0; c < sizes[cb]; ++c) {
          // Diagonal blocks keep their lower triangle only.
          if (rb == cb && r < c) continue;
          structure(offsets[rb] + r, offsets[cb] + c) = 1;
          reference(offsets[rb] + r, offsets[cb] + c) = 2.0 * values(r, c);
          // ValueIndex points at the entry of that row and column.
          const int index = pattern.ValueIndex(id, r, c);
          ASSERT_GE(index, 0);
          ASSERT_LT(index, matrix.nonZeros());
          EXPECT_EQ(matrix.innerIndexPtr()[index], offsets[rb] + r);
          EXPECT_GE(index, matrix.outerIndexPtr()[offsets[cb] + c]);
          EXPECT_LT(index, matrix.outerIndexPtr()[offsets[cb] + c + 1]);
        }
      }
    }
  }
  ExpectPattern(matrix, structure);
  // Exact: each entry is a copy of one double, added to itself once.
  EXPECT_EQ(Eigen::MatrixXd(matrix), reference);
  EXPECT_EQ(pattern.row_block_offset(2), 3);
  EXPECT_EQ(pattern.col_block_offset(3), 6);
}

TEST(BlockSparsePattern, RectangularMatchesDenseReference) {
  const std::vector<int> row_sizes = {3, 1, 2};
  const std::vector<int> col_sizes = {2, 1, 4};
  const std::vector<int> row_offsets = Offsets(row_sizes);
  const std::vector<int> col_offsets = Offsets(col_sizes);
  BlockSparsePattern pattern(row_sizes, col_sizes, /*lower_triangular=*/false);
  // Upper and lower blocks alike; (0, 1) and (2, 2) are absent.
  const std::vector<std::pair<int, int>> blocks = {
      {2, 0}, {0, 2}, {1, 1}, {0, 0}, {1, 2}, {2, 1}, {1, 0}};
  for (const auto& [r, c] : blocks) pattern.AddBlock(r, c);
  Eigen::SparseMatrix<double> matrix;
  pattern.Finalize(&matrix);

  Eigen::MatrixXi structure =
      Eigen::MatrixXi::Zero(row_offsets.back(), col_offsets.back());
  Eigen::MatrixXd reference =
      Eigen::MatrixXd::Zero(row_offsets.back(), col_offsets.back());
  int seed = 0;
  for (const auto& [rb, cb] : blocks) {
    const int id = pattern.BlockId(rb, cb);
    ASSERT_GE(id, 0);
    const RowMajorMatrix values =
        BlockValues(row_sizes[rb], col_sizes[cb], ++seed);
    pattern.AddDenseBlock(id, values.data(), matrix.valuePtr());
    structure
        .block(row_offsets[rb], col_offsets[cb], row_sizes[rb], col_sizes[cb])
        .setOnes();
    reference.block(row_offsets[rb], col_offsets[cb], row_sizes[rb],
                    col_sizes[cb]) = values;
    for (int r = 0; r < row_sizes[rb]; ++r) {
      for (int c = 0; c < col_sizes[cb]; ++c) {
        EXPECT_EQ(matrix.valuePtr()[pattern.ValueIndex(id, r, c)],
                  values(r, c));
      }
    }
  }
  EXPECT_EQ(pattern.BlockId(0, 1), -1);
  EXPECT_EQ(pattern.BlockId(2, 2), -1);
  ExpectPattern(matrix, structure);
  EXPECT_EQ(Eigen::MatrixXd(matrix), reference);
}

TEST(BlockSparsePattern, AddBlockReturnsOneStableIdPerBlock) {
  BlockSparsePattern pattern({2, 1}, {1, 2}, /*lower_triangular=*/false);
  const int a = pattern.AddBlock(1, 0);
  const int b = pattern.AddBlock(0, 1);
  EXPECT_NE(a, b);
  EXPECT_EQ(pattern.AddBlock(1, 0), a);  // adding again keeps the id
  Eigen::SparseMatrix<double> matrix;
  pattern.Finalize(&matrix);
  EXPECT_EQ(pattern.BlockId(1, 0), a);
  EXPECT_EQ(pattern.BlockId(0, 1), b);
  EXPECT_EQ(pattern.BlockId(0, 0), -1);
}

TEST(BlockSparsePattern, DiagonalBlockIgnoresItsUpperTriangle) {
  BlockSparsePattern pattern({3}, {3}, /*lower_triangular=*/true);
  pattern.AddBlock(0, 0);
  Eigen::SparseMatrix<double> matrix;
  pattern.Finalize(&matrix);
  ASSERT_EQ(matrix.nonZeros(), 6);
  const RowMajorMatrix values = (RowMajorMatrix(3, 3) << 1, 2, 3,  //
                                 4, 5, 6,                          //
                                 7, 8, 9)
                                    .finished();
  const int id = pattern.BlockId(0, 0);
  pattern.AddDenseBlock(id, values.data(), matrix.valuePtr());
  Eigen::MatrixXd expected(3, 3);
  expected << 1, 0, 0,  //
      4, 5, 0,          //
      7, 8, 9;
  EXPECT_EQ(Eigen::MatrixXd(matrix), expected);
  // Column-major storage of the lower triangle: 1 4 7 | 5 8 | 9.
  EXPECT_EQ(pattern.ValueIndex(id, 0, 0), 0);
  EXPECT_EQ(pattern.ValueIndex(id, 2, 0), 2);
  EXPECT_EQ(pattern.ValueIndex(id, 1, 1), 3);
  EXPECT_EQ(pattern.ValueIndex(id, 2, 1), 4);
  EXPECT_EQ(pattern.ValueIndex(id, 2, 2), 5);
}

TEST(BlockSparsePattern, ReusedPatternIsAssembledAgainFromZero) {
  // The evaluator zeroes the values and assembles again each iteration; the
  // pattern (and so every ValueIndex) must not change between Finalize calls.
  const std::vector<int> sizes = {1, 2};
  BlockSparsePattern pattern(sizes, sizes, /*lower_triangular=*/true);
  pattern.AddBlock(0, 0);
  pattern.AddBlock(1, 1);
  pattern.AddBlock(1, 0);
  Eigen::SparseMatrix<double> first, second;
  pattern.Finalize(&first);
  pattern.Finalize(&second);
  ASSERT_EQ(first.nonZeros(), second.nonZeros());
  EXPECT_EQ(first.nonZeros(), 1 + 3 + 2);
  for (int k = 0; k < first.nonZeros(); ++k) {
    EXPECT_EQ(first.innerIndexPtr()[k], second.innerIndexPtr()[k]);
    EXPECT_EQ(second.valuePtr()[k], 0.0);
  }
  const RowMajorMatrix off_diagonal = BlockValues(2, 1, 3);
  pattern.AddDenseBlock(pattern.BlockId(1, 0), off_diagonal.data(),
                        second.valuePtr());
  Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(3, 3);
  expected.block(1, 0, 2, 1) = off_diagonal;
  EXPECT_EQ(Eigen::MatrixXd(second), expected);
}

// AddTransposeProduct must give bit for bit what the evaluator used to
// compute: Eigen's aᵀb of small dynamic row-major maps, added through
// AddDenseBlock. Fixed-size (3×3, depth 3 and 6) and generic blocks,
// diagonal and off-diagonal, with inexact (non-integer) entries.
TEST(BlockSparsePattern, AddTransposeProductEqualsEigenProductBitwise) {
  using MatrixRef = Eigen::Map<RowMajorMatrix>;
  using ConstMatrixRef = Eigen::Map<const RowMajorMatrix>;
  for (const std::vector<int>& sizes :
       {std::vector<int>{3, 3}, std::vector<int>{2, 4}}) {
    for (int depth : {3, 6, 5}) {
      BlockSparsePattern pattern(sizes, sizes, /*lower_triangular=*/true);
      const int diagonal = pattern.AddBlock(1, 1);
      const int off_diagonal = pattern.AddBlock(1, 0);
      pattern.AddBlock(0, 0);
      Eigen::SparseMatrix<double> by_eigen, by_pattern;
      pattern.Finalize(&by_eigen);
      pattern.Finalize(&by_pattern);
      const int rows = sizes[1];
      RowMajorMatrix a(depth, rows), b(depth, sizes[0]);
      for (int k = 0; k < depth; ++k) {
        for (int r = 0; r < rows; ++r) a(k, r) = std::sin(1.0 + 7 * k + r);
        for (int c = 0; c < sizes[0]; ++c) b(k, c) = std::cos(2.0 + 5 * k + c);
      }
      for (int i = 0; i < 2; ++i) {  // twice: adds onto nonzero values
        for (const auto& [id, right] :
             {std::make_pair(diagonal, &a), std::make_pair(off_diagonal, &b)}) {
          const int cols = static_cast<int>(right->cols());
          std::vector<double> buffer(rows * cols, 0.0);
          MatrixRef out(buffer.data(), rows, cols);
          out.noalias() += ConstMatrixRef(a.data(), depth, rows).transpose() *
                           ConstMatrixRef(right->data(), depth, cols);
          pattern.AddDenseBlock(id, buffer.data(), by_eigen.valuePtr());
          pattern.AddTransposeProduct(id, a.data(), right->data(), depth,
                                      by_pattern.valuePtr());
        }
      }
      for (int k = 0; k < by_eigen.nonZeros(); ++k) {
        EXPECT_EQ(by_eigen.valuePtr()[k], by_pattern.valuePtr()[k])
            << "entry " << k << ", depth " << depth;
      }
    }
  }
}

}  // namespace
}  // namespace proxnlp::internal
