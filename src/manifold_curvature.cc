#include "manifold_curvature.h"

#include <algorithm>
#include <unordered_map>

#include "parallel_for.h"

namespace proxnlp::internal {

std::unique_ptr<ManifoldCurvature> ManifoldCurvature::Create(
    const Program& program, const std::vector<const FunctionBlock*>& blocks,
    const std::vector<bool>& second_order) {
  std::unique_ptr<ManifoldCurvature> result(new ManifoldCurvature);
  result->program_ = &program;
  result->blocks_ = blocks;
  // Curved variables, one PlusCurvature per distinct manifold (pose graphs
  // share one manifold object among thousands of blocks).
  std::vector<int> curved_index(program.variables.size(), -1);
  std::unordered_map<const ceres::Manifold*, const PlusCurvature*> known;
  for (size_t v = 0; v < program.variables.size(); ++v) {
    const ceres::Manifold* manifold = program.variables[v].manifold;
    if (manifold == nullptr) continue;
    const PlusCurvature*& curvature = known[manifold];
    if (curvature == nullptr) {
      result->curvatures_.push_back(std::make_unique<PlusCurvature>(manifold));
      curvature = result->curvatures_.back().get();
    }
    if (curvature->is_zero()) continue;
    curved_index[v] = static_cast<int>(result->curved_.size());
    result->curved_.push_back({static_cast<int>(v), curvature, {}, {}});
  }
  if (result->curved_.empty()) return nullptr;

  int size = 0;
  for (size_t i = 0; i < blocks.size(); ++i) {
    const FunctionBlock* block = blocks[i];
    result->block_shares_begin_.push_back(-1);
    if (block->kind == FunctionKind::kBound) {
      // c = the bounded coordinates: ∇c_r is a unit vector, read in
      // AddToHessian from the multipliers.
      const int c = curved_index[block->parameters[0].variable];
      for (int r = 0; c >= 0 && r < block->num_rows; ++r) {
        result->curved_[c].bound_rows.emplace_back(
            block->row_offset + r, block->bounded_coordinates[r]);
      }
      continue;
    }
    if (!second_order[i]) continue;
    bool any_curved = false;
    for (const FunctionParameter& parameter : block->parameters) {
      any_curved |=
          parameter.variable >= 0 && curved_index[parameter.variable] >= 0;
    }
    if (!any_curved) continue;
    result->block_shares_begin_.back() =
        static_cast<int>(result->share_offsets_.size());
    for (const FunctionParameter& parameter : block->parameters) {
      const int c =
          parameter.variable < 0 ? -1 : curved_index[parameter.variable];
      result->share_offsets_.push_back(c < 0 ? -1 : size);
      if (c < 0) continue;
      result->curved_[c].shares.push_back(size);
      size += parameter.size;
    }
  }
  result->gradients_.resize(size);
  // A curved variable that only Gauss–Newton blocks touch has C = 0.
  auto& curved = result->curved_;
  curved.erase(std::remove_if(curved.begin(), curved.end(),
                              [](const CurvedVariable& v) {
                                return v.shares.empty() && v.bound_rows.empty();
                              }),
               curved.end());
  if (curved.empty()) return nullptr;
  return result;
}

void ManifoldCurvature::RecordBlock(int index, const double* values,
                                    const double* const* ambient_jacobians,
                                    const Eigen::VectorXd& multipliers,
                                    const Eigen::VectorXd& constraint_scales) {
  const int begin = block_shares_begin_[index];
  if (begin < 0) return;
  const FunctionBlock& block = *blocks_[index];
  const int rows = block.num_rows;
  // ∂L/∂x_p = J_pᵀ w with the weight of each output in L.
  double residual_weight = 1.0;  // ρ′
  if (block.kind == FunctionKind::kResidual && block.loss != nullptr) {
    double squared_norm = 0.0;
    for (int k = 0; k < rows; ++k) squared_norm += values[k] * values[k];
    double rho[3];
    block.loss->Evaluate(squared_norm, rho);
    residual_weight = rho[1];
  }
  auto weight = [&](int k) {
    switch (block.kind) {
      case FunctionKind::kResidual:
        return residual_weight * values[k];
      case FunctionKind::kObjectiveTerm:
        return 1.0;
      default: {
        const int row = block.row_offset + k;
        return constraint_scales.size() == 0
                   ? multipliers[row]
                   : multipliers[row] * constraint_scales[row];
      }
    }
  };
  for (size_t p = 0; p < block.parameters.size(); ++p) {
    const int offset = share_offsets_[begin + p];
    if (offset < 0) continue;
    const int size = block.parameters[p].size;
    Eigen::Map<Eigen::VectorXd> share(gradients_.data() + offset, size);
    share.setZero();
    const double* jacobian = ambient_jacobians[p];
    for (int k = 0; k < rows; ++k) {
      share += weight(k) *
               Eigen::Map<const Eigen::VectorXd>(jacobian + k * size, size);
    }
  }
}

void ManifoldCurvature::AddToHessian(const double* x,
                                     const Eigen::VectorXd& multipliers,
                                     const BlockSparsePattern& pattern,
                                     int num_threads,
                                     double* hessian_values) const {
  ParallelFor(num_threads, static_cast<int>(curved_.size()), [&](int c) {
    const CurvedVariable& curved = curved_[c];
    const VariableBlock& variable = program_->variables[curved.variable];
    Eigen::VectorXd gradient = Eigen::VectorXd::Zero(variable.ambient_size);
    for (int offset : curved.shares) {
      gradient += Eigen::Map<const Eigen::VectorXd>(gradients_.data() + offset,
                                                    variable.ambient_size);
    }
    for (const auto& [row, coordinate] : curved.bound_rows) {
      gradient[coordinate] += multipliers[row];
    }
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>
        curvature(variable.tangent_size, variable.tangent_size);
    if (!curved.curvature->Evaluate(x + variable.ambient_offset,
                                    gradient.data(), curvature.data()) ||
        !curvature.allFinite()) {
      return;
    }
    pattern.AddDenseBlock(pattern.BlockId(curved.variable, curved.variable),
                          curvature.data(), hessian_values);
  });
}

}  // namespace proxnlp::internal
