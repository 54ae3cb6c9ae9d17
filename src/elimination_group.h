// The elimination group of a Schur-complement solve: a set of variable
// blocks no two of which appear together in any function block (residual
// block, constraint block, bound or objective term), so that the rows and
// columns of the condensed matrix S = H + J_Aᵀ J_A / μ that belong to them
// form a block-diagonal submatrix, inverted block by block. These are
// Ceres's "e-blocks" (the points of bundle adjustment); a constraint on a
// single block, e.g. a point on a plane, couples it with nothing and keeps
// it eliminable.
//
// The group is an independent set of the blocks' adjacency graph, found
// greedily as Ceres does: blocks of the most common size first (in bundle
// adjustment, the points), and within a size those with the fewest
// neighbours first, each taken unless a neighbour was taken before.

#ifndef PROXNLP_SRC_ELIMINATION_GROUP_H_
#define PROXNLP_SRC_ELIMINATION_GROUP_H_

#include <vector>

namespace proxnlp::internal {

struct Program;

// Blocks of variables (tangent sizes) and which of them share a function.
struct BlockGraph {
  std::vector<int> block_sizes;
  // Sorted, without the block itself; symmetric.
  std::vector<std::vector<int>> neighbors;
};

// The blocks in the group: true for an eliminated block.
std::vector<bool> FindEliminationGroup(const BlockGraph& graph);

// The variable blocks of `program` and the function blocks they share.
BlockGraph BlockGraphOfProgram(const Program& program);

// The graph of an n×n symmetric matrix given by the CSC pattern of its
// lower triangle (sorted rows, diagonal included): each block is a maximal
// run of consecutive columns with the same neighbours (themselves
// included), which is what a parameter block's columns of S look like.
// `block_starts` receives the first column of each block, then n. With
// `split`, a block also ends where split[j − 1] != split[j] (a user's
// elimination group, which a run of equal neighbourhoods may straddle).
BlockGraph BlockGraphOfPattern(int n, const std::vector<int>& column_starts,
                               const std::vector<int>& rows,
                               std::vector<int>* block_starts,
                               const std::vector<bool>* split = nullptr);

// The tangent size of the group FindEliminationGroup finds on `program`.
int EliminableTangentSize(const Program& program);

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_ELIMINATION_GROUP_H_
