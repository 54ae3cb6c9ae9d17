#include "evaluator.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "all_finite.h"
#include "block_arrays.h"
#include "block_hessian.h"
#include "parallel_for.h"
#include "robust_loss_hessian.h"

namespace proxnlp::internal {
namespace {

// Block sizes of the Hessian's rows and columns and of the Jacobian's
// columns: one block per variable.
std::vector<int> TangentSizes(const Program& program) {
  std::vector<int> sizes;
  for (const VariableBlock& v : program.variables) {
    sizes.push_back(v.tangent_size);
  }
  return sizes;
}

// Block sizes of the Jacobian's rows: one block per constraint block.
std::vector<int> ConstraintRowSizes(const Program& program) {
  std::vector<int> sizes;
  for (const FunctionBlock& b : program.constraint_blocks) {
    sizes.push_back(b.num_rows);
  }
  return sizes;
}

double Seconds() {
  return std::chrono::duration<double>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

// What the assembly needs of a block's last evaluation, and where its
// entries live in the evaluator's flat arrays.
struct Evaluator::BlockState {
  int values_offset = 0;     // into values_, num_rows entries
  int parameters_begin = 0;  // into parameter_jacobian_offsets_
  int pairs_begin = 0;       // into pairs_
  int pairs_end = 0;
  int pair_values_offset = -1;  // into pair_values_ (second-order only)
  // Into loss_gradients_ (residual blocks with a loss, EXACT only).
  int loss_gradient_offset = -1;
  bool use_second_order = false;
  // The weight w of the rank-one loss curvature term w·ggᵀ the last
  // evaluation left to add (0: none).
  double loss_curvature = 0.0;
  double cost = 0.0;
};

// Space a block needs only while it is evaluated, shared by
// the blocks of one chunk (see EvaluateBlocks) and grown as they need.
struct Evaluator::Scratch {
  std::vector<const double*> parameter_pointers;
  std::vector<double*> jacobian_pointers;
  // Ambient Jacobians of the parameters on manifolds (Euclidean ones are
  // written straight into the tangent Jacobian they equal).
  std::vector<double> ambient_jacobian;
  std::vector<double> uncorrected_values;
  std::vector<double> weights;
  BlockHessianScratch hessian;
};

Evaluator::Evaluator(const Program& program, const EvaluatorOptions& options)
    : program_(program),
      options_(options),
      hessian_pattern_(TangentSizes(program), TangentSizes(program),
                       /*lower_triangular=*/true),
      jacobian_pattern_(ConstraintRowSizes(program), TangentSizes(program),
                        /*lower_triangular=*/false) {
  for (const FunctionBlock& b : program.residual_blocks) blocks_.push_back(&b);
  for (const FunctionBlock& b : program.constraint_blocks)
    blocks_.push_back(&b);
  for (const FunctionBlock& b : program.objective_terms) blocks_.push_back(&b);
  states_.resize(blocks_.size());
  block_ok_.resize(blocks_.size());
  plus_jacobian_offsets_.resize(program.variables.size());
  int plus_size = 0;
  for (size_t v = 0; v < program.variables.size(); ++v) {
    plus_jacobian_offsets_[v] = plus_size;
    plus_size +=
        program.variables[v].ambient_size * program.variables[v].tangent_size;
  }
  plus_jacobians_.resize(plus_size);
  // A Euclidean variable's Plus Jacobian is the identity at every point: set
  // once here, not at every derivative evaluation.
  for (size_t v = 0; v < program.variables.size(); ++v) {
    const VariableBlock& variable = program.variables[v];
    if (variable.manifold != nullptr) continue;
    MatrixRef(plus_jacobians_.data() + plus_jacobian_offsets_[v],
              variable.ambient_size, variable.tangent_size)
        .setIdentity();
  }

  const int num_variables = static_cast<int>(program.variables.size());
  const bool exact =
      options.hessian_approximation == HessianApproximation::EXACT;
  const bool quasi_newton =
      options.hessian_approximation == HessianApproximation::BFGS;
  for (int v = 0; v < num_variables; ++v) hessian_pattern_.AddBlock(v, v);
  if (options.dense_hessian) {
    for (int a = 0; a < num_variables; ++a) {
      for (int b = 0; b < a; ++b) hessian_pattern_.AddBlock(a, b);
    }
  }

  int num_values = 0, num_jacobian_values = 0, num_pair_values = 0;
  int num_loss_gradient_values = 0;
  for (size_t i = 0; i < blocks_.size(); ++i) {
    const FunctionBlock& block = *blocks_[i];
    BlockState& state = states_[i];
    const int num_parameters = static_cast<int>(block.parameters.size());
    state.values_offset = num_values;
    num_values += block.num_rows;
    state.parameters_begin =
        static_cast<int>(parameter_jacobian_offsets_.size());
    const bool is_constraint = block.kind == FunctionKind::kConstraint ||
                               block.kind == FunctionKind::kBound;
    const int row_block =
        is_constraint
            ? static_cast<int>(&block - program.constraint_blocks.data())
            : -1;
    for (int p = 0; p < num_parameters; ++p) {
      const int v = block.parameters[p].variable;
      parameter_jacobian_offsets_.push_back(v < 0 ? -1 : num_jacobian_values);
      jacobian_block_ids_.push_back(
          is_constraint && v >= 0 ? jacobian_pattern_.AddBlock(row_block, v)
                                  : -1);
      if (v >= 0) {
        num_jacobian_values +=
            block.num_rows * program.variables[v].tangent_size;
      }
    }
    state.use_second_order = exact && block.second_order != nullptr;
    state.pairs_begin = static_cast<int>(pairs_.size());
    const bool gauss_newton_part = block.kind == FunctionKind::kResidual;
    if (!quasi_newton && (gauss_newton_part || state.use_second_order)) {
      int offset = 0;
      for (int p = 0; p < num_parameters; ++p) {
        const int vp = block.parameters[p].variable;
        if (vp < 0) continue;
        for (int q = 0; q < num_parameters; ++q) {
          const int vq = block.parameters[q].variable;
          if (vq < 0 || vq > vp) continue;
          pairs_.push_back({hessian_pattern_.AddBlock(vp, vq), p, q, offset});
          offset += program.variables[vp].tangent_size *
                    program.variables[vq].tangent_size;
        }
      }
      if (state.use_second_order) {
        state.pair_values_offset = num_pair_values;
        num_pair_values += offset;
      }
    }
    state.pairs_end = static_cast<int>(pairs_.size());
    if (exact && block.kind == FunctionKind::kResidual &&
        block.loss != nullptr) {
      state.loss_gradient_offset = num_loss_gradient_values;
      for (const FunctionParameter& parameter : block.parameters) {
        if (parameter.variable < 0) continue;
        num_loss_gradient_values +=
            program.variables[parameter.variable].tangent_size;
      }
    }
  }
  values_.resize(num_values);
  loss_gradients_.resize(num_loss_gradient_values);
  if (num_loss_gradient_values > 0) {
    int max_tangent_size = 0;
    for (const VariableBlock& variable : program.variables) {
      max_tangent_size = std::max(max_tangent_size, variable.tangent_size);
    }
    weighted_loss_gradient_.resize(max_tangent_size);
  }
  jacobians_.resize(num_jacobian_values);
  pair_values_.resize(num_pair_values);
  if (exact) {
    std::vector<bool> second_order(blocks_.size());
    for (size_t i = 0; i < blocks_.size(); ++i) {
      second_order[i] = states_[i].use_second_order;
    }
    curvature_ = ManifoldCurvature::Create(program, blocks_, second_order);
  }
  hessian_pattern_.Finalize(&hessian_);
  jacobian_pattern_.Finalize(&jacobian_);
  for (int v = 0; v < num_variables; ++v) {
    const int id = hessian_pattern_.BlockId(v, v);
    for (int k = 0; k < program.variables[v].tangent_size; ++k) {
      diagonal_.push_back(hessian_pattern_.ValueIndex(id, k, k));
    }
  }
  gradient_.setZero(program.num_tangent);
  constraints_.setZero(program.num_constraints);
}

Evaluator::~Evaluator() = default;

void Evaluator::ScaleRows(const double* scales, const FunctionBlock& block,
                          bool derivatives, const BlockState& state) {
  const int rows = block.num_rows;
  double* values = values_.data() + state.values_offset;
  for (int k = 0; k < rows; ++k) values[k] *= scales[k];
  if (!derivatives) return;
  const int* jacobian_offsets =
      parameter_jacobian_offsets_.data() + state.parameters_begin;
  for (size_t p = 0; p < block.parameters.size(); ++p) {
    const int v = block.parameters[p].variable;
    if (v < 0) continue;
    MatrixRef tangent(jacobians_.data() + jacobian_offsets[p], rows,
                      program_.variables[v].tangent_size);
    for (int k = 0; k < rows; ++k) tangent.row(k) *= scales[k];
  }
}

bool Evaluator::EvaluateBlock(int index, const double* x, bool derivatives,
                              const Vector* multipliers, Scratch* scratch) {
  const FunctionBlock& block = *blocks_[index];
  BlockState& state = states_[index];
  const int rows = block.num_rows;
  const int num_parameters = static_cast<int>(block.parameters.size());
  const int* jacobian_offsets =
      parameter_jacobian_offsets_.data() + state.parameters_begin;
  double* values = values_.data() + state.values_offset;
  double* jacobians = jacobians_.data();
  GrowTo(&scratch->parameter_pointers, num_parameters);
  GrowTo(&scratch->jacobian_pointers, num_parameters);
  int ambient_on_manifolds = 0;
  for (int p = 0; p < num_parameters; ++p) {
    const FunctionParameter& parameter = block.parameters[p];
    if (parameter.variable >= 0) {
      scratch->parameter_pointers[p] =
          x + program_.variables[parameter.variable].ambient_offset;
      if (program_.variables[parameter.variable].manifold != nullptr) {
        ambient_on_manifolds += rows * parameter.size;
      }
    } else {
      scratch->parameter_pointers[p] = parameter.constant_values;
    }
  }

  if (block.kind == FunctionKind::kBound) {
    const VariableBlock& variable =
        program_.variables[block.parameters[0].variable];
    const double* parameter_values = scratch->parameter_pointers[0];
    for (int r = 0; r < rows; ++r) {
      values[r] = parameter_values[block.bounded_coordinates[r]];
    }
    if (derivatives) {
      const int t = variable.tangent_size;
      const double* plus = plus_jacobian(block.parameters[0].variable);
      double* tangent = jacobians + jacobian_offsets[0];
      for (int r = 0; r < rows; ++r) {
        std::copy(plus + block.bounded_coordinates[r] * t,
                  plus + (block.bounded_coordinates[r] + 1) * t,
                  tangent + r * t);
      }
    }
    return true;
  }

  if (derivatives) {
    // A Euclidean parameter's ambient Jacobian is its tangent Jacobian.
    GrowTo(&scratch->ambient_jacobian, ambient_on_manifolds);
    int ambient = 0;
    for (int p = 0; p < num_parameters; ++p) {
      const int v = block.parameters[p].variable;
      if (v < 0) {
        scratch->jacobian_pointers[p] = nullptr;
      } else if (program_.variables[v].manifold == nullptr) {
        scratch->jacobian_pointers[p] = jacobians + jacobian_offsets[p];
      } else {
        scratch->jacobian_pointers[p] =
            scratch->ambient_jacobian.data() + ambient;
        ambient += rows * block.parameters[p].size;
      }
    }
  }
  if (!block.function->Evaluate(
          scratch->parameter_pointers.data(), values,
          derivatives ? scratch->jacobian_pointers.data() : nullptr)) {
    return false;
  }
  if (!AllFinite(values, rows)) return false;
  if (derivatives) {
    for (int p = 0; p < num_parameters; ++p) {
      if (block.parameters[p].variable < 0) continue;
      if (!AllFinite(scratch->jacobian_pointers[p],
                     rows * block.parameters[p].size)) {
        return false;
      }
    }
    for (int p = 0; p < num_parameters; ++p) {
      const int v = block.parameters[p].variable;
      if (v < 0) continue;
      const VariableBlock& variable = program_.variables[v];
      if (variable.manifold == nullptr) continue;
      ConstMatrixRef ambient(scratch->jacobian_pointers[p], rows,
                             variable.ambient_size);
      MatrixRef tangent(jacobians + jacobian_offsets[p], rows,
                        variable.tangent_size);
      tangent.noalias() =
          ambient * ConstMatrixRef(plus_jacobian(v), variable.ambient_size,
                                   variable.tangent_size);
    }
    if (curvature_ != nullptr) {
      curvature_->RecordBlock(index, values, scratch->jacobian_pointers.data(),
                              *multipliers, constraint_scales_);
    }
  }

  double* weights = nullptr;
  if (state.use_second_order) {
    GrowTo(&scratch->weights, rows);
    weights = scratch->weights.data();
  }
  if (block.kind == FunctionKind::kResidual) {
    ConstMatrixRef r(values, rows, 1);
    const double squared_norm = r.squaredNorm();
    double rho[3] = {squared_norm, 1.0, 0.0};
    if (block.loss != nullptr) block.loss->Evaluate(squared_norm, rho);
    state.cost = 0.5 * rho[0];
    if (!std::isfinite(state.cost)) return false;
    if (derivatives) {
      GrowTo(&scratch->uncorrected_values, rows);
      double* uncorrected = scratch->uncorrected_values.data();
      std::copy(values, values + rows, uncorrected);
      // Ceres's loss correction, and under EXACT the curvature it drops
      // (robust_loss_hessian.h).
      state.loss_curvature = 0.0;
      if (block.loss != nullptr) {
        const LossCorrection correction = MakeLossCorrection(
            rho, squared_norm,
            state.loss_gradient_offset >= 0 ? loss_curvature_weight_ : 0.0);
        state.loss_curvature = correction.curvature;
        double* loss_gradient =
            state.loss_curvature != 0.0
                ? loss_gradients_.data() + state.loss_gradient_offset
                : nullptr;
        for (int p = 0; p < num_parameters; ++p) {
          const int v = block.parameters[p].variable;
          if (v < 0) continue;
          const int t = program_.variables[v].tangent_size;
          CorrectJacobian(correction, uncorrected, rows, t,
                          jacobians + jacobian_offsets[p], loss_gradient);
          if (loss_gradient != nullptr) loss_gradient += t;
        }
        for (int k = 0; k < rows; ++k) {
          values[k] *= correction.residual_scaling;
        }
      }
      if (state.use_second_order) {
        for (int k = 0; k < rows; ++k) weights[k] = rho[1] * uncorrected[k];
      }
    }
  } else if (block.kind == FunctionKind::kObjectiveTerm) {
    state.cost = values[0];
    if (state.use_second_order) weights[0] = 1.0;
  } else {
    const double* scales = constraint_scales_.size() == 0
                               ? nullptr
                               : constraint_scales_.data() + block.row_offset;
    if (scales != nullptr) ScaleRows(scales, block, derivatives, state);
    if (state.use_second_order && derivatives) {
      for (int k = 0; k < rows; ++k) {
        weights[k] = (*multipliers)[block.row_offset + k];
        if (scales != nullptr) weights[k] *= scales[k];
      }
    }
  }

  // Gauss–Newton blocks are formed during the assembly; blocks with
  // second-order terms here, where their parameters are at hand
  // (block_hessian.h).
  if (!derivatives || !state.use_second_order ||
      state.pairs_begin == state.pairs_end) {
    return true;
  }
  BlockHessianInput input;
  input.block = &block;
  input.variables = &program_.variables;
  input.pairs_begin = pairs_.data() + state.pairs_begin;
  input.pairs_end = pairs_.data() + state.pairs_end;
  input.parameters = scratch->parameter_pointers.data();
  input.jacobians = jacobians;
  input.jacobian_offsets = jacobian_offsets;
  input.plus_jacobians = plus_jacobians_.data();
  input.plus_jacobian_offsets = plus_jacobian_offsets_.data();
  input.weights = weights;
  return WriteBlockHessian(input,
                           pair_values_.data() + state.pair_values_offset,
                           &scratch->hessian);
}

bool Evaluator::EvaluateBlocks(const double* x, bool derivatives,
                               const Vector* multipliers, std::string* error) {
  const double start = Seconds();
  if (derivatives) {
    ParallelFor(
        options_.num_threads, static_cast<int>(program_.variables.size()),
        [&](int v) {
          const VariableBlock& variable = program_.variables[v];
          if (variable.manifold == nullptr) return;
          variable.manifold->PlusJacobian(
              x + variable.ambient_offset,
              plus_jacobians_.data() + plus_jacobian_offsets_[v]);
        });
  }
  // Blocks go to the threads in chunks that share one scratch space.
  constexpr int kBlocksPerChunk = 32;
  const int num_blocks = static_cast<int>(blocks_.size());
  const int num_chunks = (num_blocks + kBlocksPerChunk - 1) / kBlocksPerChunk;
  if (static_cast<int>(chunk_scratch_.size()) != num_chunks) {
    chunk_scratch_.resize(num_chunks);
    for (auto& scratch : chunk_scratch_) {
      if (scratch == nullptr) scratch = std::make_unique<Scratch>();
    }
  }
  ParallelFor(options_.num_threads, num_chunks, [&](int chunk) {
    Scratch* scratch = chunk_scratch_[chunk].get();
    const int end = std::min(num_blocks, (chunk + 1) * kBlocksPerChunk);
    for (int i = chunk * kBlocksPerChunk; i < end; ++i) {
      block_ok_[i] =
          EvaluateBlock(i, x, derivatives, multipliers, scratch) ? 1 : 0;
    }
  });
  bool all_ok = true;
  for (size_t i = 0; i < blocks_.size(); ++i) {
    if (!block_ok_[i]) {
      if (error != nullptr) {
        *error = blocks_[i]->name +
                 " failed to evaluate or returned a non-finite value";
      }
      all_ok = false;
      break;
    }
  }
  if (all_ok) Assemble(derivatives);
  if (all_ok && derivatives && curvature_ != nullptr) {
    curvature_->AddToHessian(x, *multipliers, hessian_pattern_,
                             options_.num_threads, hessian_.valuePtr());
  }
  time_in_seconds_ += Seconds() - start;
  return all_ok;
}

void Evaluator::Assemble(bool derivatives) {
  cost_ = 0.0;
  if (derivatives) {
    gradient_.setZero();
    std::fill(jacobian_.valuePtr(), jacobian_.valuePtr() + jacobian_.nonZeros(),
              0.0);
    std::fill(hessian_.valuePtr(), hessian_.valuePtr() + hessian_.nonZeros(),
              0.0);
  }
  for (size_t i = 0; i < blocks_.size(); ++i) {
    const FunctionBlock& block = *blocks_[i];
    const BlockState& state = states_[i];
    const double* values = values_.data() + state.values_offset;
    const int* jacobian_offsets =
        parameter_jacobian_offsets_.data() + state.parameters_begin;
    const bool is_constraint = block.kind == FunctionKind::kConstraint ||
                               block.kind == FunctionKind::kBound;
    if (is_constraint) {
      std::copy(values, values + block.num_rows,
                constraints_.data() + block.row_offset);
    } else {
      cost_ += state.cost;
    }
    if (!derivatives) continue;
    for (size_t p = 0; p < block.parameters.size(); ++p) {
      const int v = block.parameters[p].variable;
      if (v < 0) continue;
      const VariableBlock& variable = program_.variables[v];
      ConstMatrixRef jacobian(jacobians_.data() + jacobian_offsets[p],
                              block.num_rows, variable.tangent_size);
      if (is_constraint) {
        jacobian_pattern_.AddDenseBlock(
            jacobian_block_ids_[state.parameters_begin + p], jacobian.data(),
            jacobian_.valuePtr());
      } else {
        // Residuals: ∇(½‖r̃‖²) = J̃ᵀr̃; objective terms: the Jacobian row.
        auto gradient =
            gradient_.segment(variable.tangent_offset, variable.tangent_size);
        if (block.kind == FunctionKind::kResidual) {
          gradient.noalias() +=
              jacobian.transpose() *
              Eigen::Map<const Eigen::VectorXd>(values, block.num_rows);
        } else {
          gradient += jacobian.row(0).transpose();
        }
      }
    }
    for (int k = state.pairs_begin; k < state.pairs_end; ++k) {
      const HessianPair& pair = pairs_[k];
      if (state.use_second_order) {
        hessian_pattern_.AddDenseBlock(
            pair.block_id,
            pair_values_.data() + state.pair_values_offset + pair.offset,
            hessian_.valuePtr());
        continue;
      }
      // J̃_pᵀ J̃_q, formed here rather than stored per block.
      hessian_pattern_.AddTransposeProduct(
          pair.block_id, jacobians_.data() + jacobian_offsets[pair.p],
          jacobians_.data() + jacobian_offsets[pair.q], block.num_rows,
          hessian_.valuePtr());
    }
    if (state.loss_curvature != 0.0) AddLossCurvature(block, state);
  }
}

void Evaluator::AddLossCurvature(const FunctionBlock& block,
                                 const BlockState& state) {
  // Parameter p's g_p, after those of the variables before p.
  const auto loss_gradient = [&](int p) {
    int offset = state.loss_gradient_offset;
    for (int k = 0; k < p; ++k) {
      const int v = block.parameters[k].variable;
      if (v >= 0) offset += program_.variables[v].tangent_size;
    }
    return loss_gradients_.data() + offset;
  };
  for (int k = state.pairs_begin; k < state.pairs_end; ++k) {
    const HessianPair& pair = pairs_[k];
    const int tp =
        program_.variables[block.parameters[pair.p].variable].tangent_size;
    // w·g_p g_qᵀ, as the product of two one-row matrices; w·g_p is formed
    // here, so that loss_gradients_ holds g alone (half the size of the
    // Jacobians it comes from).
    const double* g_p = loss_gradient(pair.p);
    double* weighted = weighted_loss_gradient_.data();
    for (int i = 0; i < tp; ++i) weighted[i] = state.loss_curvature * g_p[i];
    hessian_pattern_.AddTransposeProduct(pair.block_id, weighted,
                                         loss_gradient(pair.q), 1,
                                         hessian_.valuePtr());
  }
}

bool Evaluator::EvaluateValues(const double* x, double* cost,
                               Vector* constraints, std::string* error) {
  if (!EvaluateBlocks(x, /*derivatives=*/false, nullptr, error)) return false;
  if (objective_scale_ != 1.0) cost_ *= objective_scale_;
  *cost = cost_;
  *constraints = constraints_;
  return true;
}

bool Evaluator::EvaluateDerivatives(const double* x, const Vector& multipliers,
                                    std::string* error) {
  if (objective_scale_ == 1.0) {
    return EvaluateBlocks(x, /*derivatives=*/true, &multipliers, error);
  }
  // The scaled problem's Lagrangian sF + c·λ is s times the original one
  // at λ/s, so its Hessian is s·H(λ/s): evaluate at λ/s and scale.
  const Vector unscaled = multipliers / objective_scale_;
  if (!EvaluateBlocks(x, /*derivatives=*/true, &unscaled, error)) {
    return false;
  }
  cost_ *= objective_scale_;
  gradient_ *= objective_scale_;
  double* values = hessian_.valuePtr();
  for (Eigen::Index k = 0; k < hessian_.nonZeros(); ++k) {
    values[k] *= objective_scale_;
  }
  return true;
}

bool Evaluator::Plus(const double* x, const double* dx, double* x_plus) const {
  for (const VariableBlock& variable : program_.variables) {
    const double* xv = x + variable.ambient_offset;
    const double* dv = dx + variable.tangent_offset;
    double* out = x_plus + variable.ambient_offset;
    if (variable.manifold == nullptr) {
      for (int k = 0; k < variable.ambient_size; ++k) out[k] = xv[k] + dv[k];
    } else if (!variable.manifold->Plus(xv, dv, out)) {
      return false;
    }
  }
  return AllFinite(x_plus, program_.num_ambient);
}

bool Evaluator::Minus(const double* y, const double* x, double* delta) const {
  for (const VariableBlock& variable : program_.variables) {
    const double* yv = y + variable.ambient_offset;
    const double* xv = x + variable.ambient_offset;
    double* out = delta + variable.tangent_offset;
    if (variable.manifold == nullptr) {
      for (int k = 0; k < variable.ambient_size; ++k) out[k] = yv[k] - xv[k];
    } else if (!variable.manifold->Minus(yv, xv, out)) {
      return false;
    }
  }
  return AllFinite(delta, program_.num_tangent);
}

}  // namespace proxnlp::internal
