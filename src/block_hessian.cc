#include "block_hessian.h"

#include <algorithm>

#include "Eigen/Core"
#include "all_finite.h"
#include "block_arrays.h"

namespace proxnlp::internal {

bool WriteBlockHessian(const BlockHessianInput& input, double* pair_values,
                       BlockHessianScratch* scratch) {
  const FunctionBlock& block = *input.block;
  const std::vector<VariableBlock>& variables = *input.variables;
  const HessianPair* pairs_begin = input.pairs_begin;
  const HessianPair* pairs_end = input.pairs_end;
  const int rows = block.num_rows;
  const int num_parameters = static_cast<int>(block.parameters.size());
  auto variable_of = [&](int p) -> const VariableBlock& {
    return variables[block.parameters[p].variable];
  };
  auto plus_jacobian = [&](int p) {
    return input.plus_jacobians +
           input.plus_jacobian_offsets[block.parameters[p].variable];
  };
  int ambient_total = 0;
  for (const FunctionParameter& parameter : block.parameters) {
    ambient_total += parameter.size;
  }

  bool any_weight = false;
  for (int k = 0; k < rows; ++k) any_weight |= (input.weights[k] != 0.0);
  // A residual block's pairs start from JᵀJ and a zero-weight block's are
  // zero; otherwise the weighted Hessian below writes each pair whole.
  const bool is_residual = block.kind == FunctionKind::kResidual;
  if (is_residual || !any_weight) {
    const HessianPair& last = *(pairs_end - 1);
    const int size = last.offset + variable_of(last.p).tangent_size *
                                       variable_of(last.q).tangent_size;
    std::fill(pair_values, pair_values + size, 0.0);
  }
  if (is_residual) {
    for (const HessianPair* pair = pairs_begin; pair != pairs_end; ++pair) {
      const int tp = variable_of(pair->p).tangent_size;
      const int tq = variable_of(pair->q).tangent_size;
      MatrixRef out(pair_values + pair->offset, tp, tq);
      ConstMatrixRef jp(input.jacobians + input.jacobian_offsets[pair->p], rows,
                        tp);
      ConstMatrixRef jq(input.jacobians + input.jacobian_offsets[pair->q], rows,
                        tq);
      out.noalias() += jp.transpose() * jq;
    }
  }
  if (!any_weight) return true;
  // One Euclidean parameter: its ambient Hessian is its one pair, in the
  // same row-major layout, so the function writes it in place.
  if (!is_residual && num_parameters == 1 && pairs_end - pairs_begin == 1 &&
      variable_of(0).manifold == nullptr) {
    double* pair = pair_values + pairs_begin->offset;
    return block.second_order->EvaluateWeightedHessian(input.parameters,
                                                       input.weights, pair) &&
           AllFinite(pair, ambient_total * ambient_total);
  }
  GrowTo(&scratch->ambient_hessian, ambient_total * ambient_total);
  if (!block.second_order->EvaluateWeightedHessian(
          input.parameters, input.weights, scratch->ambient_hessian.data())) {
    return false;
  }
  if (!AllFinite(scratch->ambient_hessian.data(),
                 ambient_total * ambient_total)) {
    return false;
  }
  // Offsets of the parameters in the ambient Hessian.
  GrowTo(&scratch->ambient_hessian_offsets, num_parameters);
  std::vector<int>& ambient_hessian_offsets = scratch->ambient_hessian_offsets;
  ambient_hessian_offsets[0] = 0;
  for (int p = 1; p < num_parameters; ++p) {
    ambient_hessian_offsets[p] =
        ambient_hessian_offsets[p - 1] + block.parameters[p - 1].size;
  }
  ConstMatrixRef hessian(scratch->ambient_hessian.data(), ambient_total,
                         ambient_total);
  for (const HessianPair* pair = pairs_begin; pair != pairs_end; ++pair) {
    const VariableBlock& vp = variable_of(pair->p);
    const VariableBlock& vq = variable_of(pair->q);
    MatrixRef out(pair_values + pair->offset, vp.tangent_size, vq.tangent_size);
    const auto h = hessian.block(ambient_hessian_offsets[pair->p],
                                 ambient_hessian_offsets[pair->q],
                                 vp.ambient_size, vq.ambient_size);
    // The retraction's own second-order term, Σ_a ∂L/∂x_a ∂²Plus_a, is
    // added per variable once all blocks are in (ManifoldCurvature).
    if (vp.manifold == nullptr && vq.manifold == nullptr) {
      if (is_residual) {
        out += h;
      } else {
        out = h;
      }
    } else {
      const ConstMatrixRef pp(plus_jacobian(pair->p), vp.ambient_size,
                              vp.tangent_size);
      const ConstMatrixRef pq(plus_jacobian(pair->q), vq.ambient_size,
                              vq.tangent_size);
      if (is_residual) {
        out.noalias() += pp.transpose() * h * pq;
      } else {
        out.noalias() = pp.transpose() * h * pq;
      }
    }
  }
  return true;
}

}  // namespace proxnlp::internal
