// One function block's share of the Hessian model H, written while the
// block is evaluated (its parameters are at hand there): for a residual
// block with second-order terms JᵀJ plus its weighted Hessian, for an
// objective term or constraint block its weighted Hessian Σ w_k ∇²f_k, each
// brought to tangent space through the variables' Plus Jacobians. The
// retraction's own curvature is added per variable later
// (manifold_curvature.h); Gauss–Newton blocks are formed at the assembly.

#ifndef PROXNLP_SRC_BLOCK_HESSIAN_H_
#define PROXNLP_SRC_BLOCK_HESSIAN_H_

#include <vector>

#include "program.h"

namespace proxnlp::internal {

// One tangent block (p, q) of a block's Hessian contribution: parameters p
// and q of the block, p's variable being the larger index.
struct HessianPair {
  int block_id;  // in H's block pattern
  int p;
  int q;
  int offset;  // into the block's pair values, tangent(p) × tangent(q)
};

// What the block's evaluation already produced, and where its pairs go.
struct BlockHessianInput {
  const FunctionBlock* block = nullptr;
  const std::vector<VariableBlock>* variables = nullptr;
  const HessianPair* pairs_begin = nullptr;
  const HessianPair* pairs_end = nullptr;
  // The parameters' values (ambient), as the block's function reads them.
  const double* const* parameters = nullptr;
  // The tangent Jacobians (row-major, rows × tangent size) of parameter p
  // at jacobians + jacobian_offsets[p].
  const double* jacobians = nullptr;
  const int* jacobian_offsets = nullptr;
  // The Plus Jacobian (ambient × tangent, row-major) of variable v at
  // plus_jacobians + plus_jacobian_offsets[v].
  const double* plus_jacobians = nullptr;
  const int* plus_jacobian_offsets = nullptr;
  // The weights w of the block's rows.
  const double* weights = nullptr;
};

// Space the weighted Hessian needs while one block is written, grown as
// blocks need it.
struct BlockHessianScratch {
  std::vector<double> ambient_hessian;
  std::vector<int> ambient_hessian_offsets;
};

// Writes the block's pairs whole into `pair_values`. False when the
// function's weighted Hessian fails or is not finite.
bool WriteBlockHessian(const BlockHessianInput& input, double* pair_values,
                       BlockHessianScratch* scratch);

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_BLOCK_HESSIAN_H_
