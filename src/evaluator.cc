#include "evaluator.h"

#include <chrono>
#include <cmath>

#include "parallel_for.h"

namespace proxnlp::internal {
namespace {

using RowMajorMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using MatrixRef = Eigen::Map<RowMajorMatrix>;
using ConstMatrixRef = Eigen::Map<const RowMajorMatrix>;

bool AllFinite(const double* values, int n) {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(values[i])) return false;
  }
  return true;
}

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

// Per-block scratch space, written only by the thread evaluating the block.
struct Evaluator::Workspace {
  // One entry of the block's Hessian contribution: the tangent block of
  // parameters (p, q), p's variable being the larger index.
  struct Pair {
    int block_id;
    int p;
    int q;
    int offset;  // into pair_values, rows = tangent(p), cols = tangent(q)
  };

  std::vector<const double*> parameter_pointers;
  std::vector<double> values;
  std::vector<double> uncorrected_values;
  std::vector<double> ambient_jacobian;
  std::vector<double*> jacobian_pointers;  // null for constant parameters
  std::vector<int> ambient_offsets;  // per parameter, into ambient_jacobian
  std::vector<double> tangent_jacobian;
  std::vector<int> tangent_offsets;          // per parameter; -1 for constants
  std::vector<int> ambient_hessian_offsets;  // per parameter
  int ambient_total = 0;
  std::vector<double> ambient_hessian;
  std::vector<double> weights;
  std::vector<Pair> pairs;
  std::vector<double> pair_values;
  std::vector<int> jacobian_block_ids;  // constraint rows: per parameter
  bool use_second_order = false;
  double cost = 0.0;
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
  workspaces_.resize(blocks_.size());
  block_ok_.resize(blocks_.size());
  plus_jacobians_.resize(program.variables.size());
  for (size_t v = 0; v < program.variables.size(); ++v) {
    plus_jacobians_[v].resize(program.variables[v].ambient_size *
                              program.variables[v].tangent_size);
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

  for (size_t i = 0; i < blocks_.size(); ++i) {
    const FunctionBlock& block = *blocks_[i];
    Workspace& w = workspaces_[i];
    const int num_parameters = static_cast<int>(block.parameters.size());
    w.parameter_pointers.resize(num_parameters);
    w.values.resize(block.num_rows);
    w.jacobian_pointers.assign(num_parameters, nullptr);
    w.ambient_offsets.assign(num_parameters, 0);
    w.tangent_offsets.assign(num_parameters, -1);
    w.ambient_hessian_offsets.assign(num_parameters, 0);
    int ambient = 0, tangent = 0, ambient_total = 0;
    for (int p = 0; p < num_parameters; ++p) {
      const FunctionParameter& parameter = block.parameters[p];
      w.ambient_hessian_offsets[p] = ambient_total;
      ambient_total += parameter.size;
      if (parameter.variable < 0) continue;
      w.ambient_offsets[p] = ambient;
      ambient += block.num_rows * parameter.size;
      w.tangent_offsets[p] = tangent;
      tangent +=
          block.num_rows * program.variables[parameter.variable].tangent_size;
    }
    w.ambient_total = ambient_total;
    w.ambient_jacobian.resize(ambient);
    w.tangent_jacobian.resize(tangent);
    for (int p = 0; p < num_parameters; ++p) {
      if (block.parameters[p].variable >= 0) {
        w.jacobian_pointers[p] =
            w.ambient_jacobian.data() + w.ambient_offsets[p];
      }
    }
    if (block.kind == FunctionKind::kResidual) {
      w.uncorrected_values.resize(block.num_rows);
    }
    w.use_second_order = exact && block.second_order != nullptr;
    if (w.use_second_order) {
      w.ambient_hessian.resize(ambient_total * ambient_total);
      w.weights.resize(block.num_rows);
    }
    const bool gauss_newton_part = block.kind == FunctionKind::kResidual;
    if (!quasi_newton && (gauss_newton_part || w.use_second_order)) {
      int offset = 0;
      for (int p = 0; p < num_parameters; ++p) {
        const int vp = block.parameters[p].variable;
        if (vp < 0) continue;
        for (int q = 0; q < num_parameters; ++q) {
          const int vq = block.parameters[q].variable;
          if (vq < 0 || vq > vp) continue;
          w.pairs.push_back({hessian_pattern_.AddBlock(vp, vq), p, q, offset});
          offset += program.variables[vp].tangent_size *
                    program.variables[vq].tangent_size;
        }
      }
      w.pair_values.resize(offset);
    }
    if (block.kind == FunctionKind::kConstraint ||
        block.kind == FunctionKind::kBound) {
      const int row_block =
          static_cast<int>(&block - program.constraint_blocks.data());
      w.jacobian_block_ids.assign(num_parameters, -1);
      for (int p = 0; p < num_parameters; ++p) {
        if (block.parameters[p].variable >= 0) {
          w.jacobian_block_ids[p] = jacobian_pattern_.AddBlock(
              row_block, block.parameters[p].variable);
        }
      }
    }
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

bool Evaluator::EvaluateBlock(int index, const double* x, bool derivatives,
                              const Vector* multipliers) {
  const FunctionBlock& block = *blocks_[index];
  Workspace& w = workspaces_[index];
  const int rows = block.num_rows;
  const int num_parameters = static_cast<int>(block.parameters.size());
  for (int p = 0; p < num_parameters; ++p) {
    const FunctionParameter& parameter = block.parameters[p];
    w.parameter_pointers[p] =
        parameter.variable >= 0
            ? x + program_.variables[parameter.variable].ambient_offset
            : parameter.constant_values;
  }

  if (block.kind == FunctionKind::kBound) {
    const VariableBlock& variable =
        program_.variables[block.parameters[0].variable];
    const double* values = w.parameter_pointers[0];
    for (int r = 0; r < rows; ++r) {
      w.values[r] = values[block.bounded_coordinates[r]];
    }
    if (derivatives) {
      const int t = variable.tangent_size;
      const double* plus = plus_jacobians_[block.parameters[0].variable].data();
      for (int r = 0; r < rows; ++r) {
        std::copy(plus + block.bounded_coordinates[r] * t,
                  plus + (block.bounded_coordinates[r] + 1) * t,
                  w.tangent_jacobian.data() + r * t);
      }
    }
    return true;
  }

  if (!block.function->Evaluate(
          w.parameter_pointers.data(), w.values.data(),
          derivatives ? w.jacobian_pointers.data() : nullptr)) {
    return false;
  }
  if (!AllFinite(w.values.data(), rows)) return false;
  if (derivatives) {
    if (!AllFinite(w.ambient_jacobian.data(),
                   static_cast<int>(w.ambient_jacobian.size()))) {
      return false;
    }
    for (int p = 0; p < num_parameters; ++p) {
      const int v = block.parameters[p].variable;
      if (v < 0) continue;
      const VariableBlock& variable = program_.variables[v];
      ConstMatrixRef ambient(w.jacobian_pointers[p], rows,
                             variable.ambient_size);
      MatrixRef tangent(w.tangent_jacobian.data() + w.tangent_offsets[p], rows,
                        variable.tangent_size);
      if (variable.manifold == nullptr) {
        tangent = ambient;
      } else {
        tangent.noalias() = ambient * ConstMatrixRef(plus_jacobians_[v].data(),
                                                     variable.ambient_size,
                                                     variable.tangent_size);
      }
    }
  }

  if (block.kind == FunctionKind::kResidual) {
    ConstMatrixRef r(w.values.data(), rows, 1);
    const double squared_norm = r.squaredNorm();
    double rho[3] = {squared_norm, 1.0, 0.0};
    if (block.loss != nullptr) block.loss->Evaluate(squared_norm, rho);
    w.cost = 0.5 * rho[0];
    if (!std::isfinite(w.cost)) return false;
    if (derivatives) {
      std::copy(w.values.begin(), w.values.end(), w.uncorrected_values.begin());
      // The loss correction of Triggs et al. ("Bundle adjustment — a modern
      // synthesis", §4.3), as Ceres applies it: scaled residual r̃ and
      // Jacobian J̃ with J̃ᵀr̃ = ρ'Jᵀr and J̃ᵀJ̃ ≈ ∇²(½ρ).
      if (block.loss != nullptr) {
        const double sqrt_rho1 = std::sqrt(rho[1]);
        double residual_scaling = sqrt_rho1;
        double alpha_sq_norm = 0.0;
        if (squared_norm > 0.0 && rho[2] > 0.0) {
          const double d = 1.0 + 2.0 * squared_norm * rho[2] / rho[1];
          const double alpha = 1.0 - std::sqrt(d);
          residual_scaling = sqrt_rho1 / (1.0 - alpha);
          alpha_sq_norm = alpha / squared_norm;
        }
        for (int p = 0; p < num_parameters; ++p) {
          const int v = block.parameters[p].variable;
          if (v < 0) continue;
          MatrixRef jacobian(w.tangent_jacobian.data() + w.tangent_offsets[p],
                             rows, program_.variables[v].tangent_size);
          if (alpha_sq_norm != 0.0) {
            const Eigen::RowVectorXd rtj =
                ConstMatrixRef(w.uncorrected_values.data(), rows, 1)
                    .transpose() *
                jacobian;
            jacobian -= alpha_sq_norm *
                        ConstMatrixRef(w.uncorrected_values.data(), rows, 1) *
                        rtj;
          }
          jacobian *= sqrt_rho1;
        }
        for (int k = 0; k < rows; ++k) w.values[k] *= residual_scaling;
      }
      if (w.use_second_order) {
        for (int k = 0; k < rows; ++k) {
          w.weights[k] = rho[1] * w.uncorrected_values[k];
        }
      }
    }
  } else if (block.kind == FunctionKind::kObjectiveTerm) {
    w.cost = w.values[0];
    if (w.use_second_order) w.weights[0] = 1.0;
  } else if (w.use_second_order && derivatives) {
    for (int k = 0; k < rows; ++k) {
      w.weights[k] = (*multipliers)[block.row_offset + k];
    }
  }

  if (!derivatives || w.pairs.empty()) return true;
  std::fill(w.pair_values.begin(), w.pair_values.end(), 0.0);
  for (const Workspace::Pair& pair : w.pairs) {
    const int tp =
        program_.variables[block.parameters[pair.p].variable].tangent_size;
    const int tq =
        program_.variables[block.parameters[pair.q].variable].tangent_size;
    MatrixRef out(w.pair_values.data() + pair.offset, tp, tq);
    if (block.kind == FunctionKind::kResidual) {
      ConstMatrixRef jp(w.tangent_jacobian.data() + w.tangent_offsets[pair.p],
                        rows, tp);
      ConstMatrixRef jq(w.tangent_jacobian.data() + w.tangent_offsets[pair.q],
                        rows, tq);
      out.noalias() += jp.transpose() * jq;
    }
  }
  if (w.use_second_order) {
    bool any_weight = false;
    for (double weight : w.weights) any_weight |= (weight != 0.0);
    if (!any_weight) return true;
    if (!block.second_order->EvaluateWeightedHessian(
            w.parameter_pointers.data(), w.weights.data(),
            w.ambient_hessian.data())) {
      return false;
    }
    if (!AllFinite(w.ambient_hessian.data(),
                   static_cast<int>(w.ambient_hessian.size()))) {
      return false;
    }
    ConstMatrixRef hessian(w.ambient_hessian.data(), w.ambient_total,
                           w.ambient_total);
    for (const Workspace::Pair& pair : w.pairs) {
      const VariableBlock& vp =
          program_.variables[block.parameters[pair.p].variable];
      const VariableBlock& vq =
          program_.variables[block.parameters[pair.q].variable];
      MatrixRef out(w.pair_values.data() + pair.offset, vp.tangent_size,
                    vq.tangent_size);
      const auto h = hessian.block(w.ambient_hessian_offsets[pair.p],
                                   w.ambient_hessian_offsets[pair.q],
                                   vp.ambient_size, vq.ambient_size);
      // Second-order terms of the retractions are left out: they vanish at
      // a stationary point and Ceres's manifolds are second-order accurate.
      if (vp.manifold == nullptr && vq.manifold == nullptr) {
        out += h;
      } else {
        const ConstMatrixRef pp(
            plus_jacobians_[block.parameters[pair.p].variable].data(),
            vp.ambient_size, vp.tangent_size);
        const ConstMatrixRef pq(
            plus_jacobians_[block.parameters[pair.q].variable].data(),
            vq.ambient_size, vq.tangent_size);
        out.noalias() += pp.transpose() * h * pq;
      }
    }
  }
  return true;
}

bool Evaluator::EvaluateBlocks(const double* x, bool derivatives,
                               const Vector* multipliers, std::string* error) {
  const double start = Seconds();
  if (derivatives) {
    ParallelFor(
        options_.num_threads, static_cast<int>(program_.variables.size()),
        [&](int v) {
          const VariableBlock& variable = program_.variables[v];
          double* plus = plus_jacobians_[v].data();
          if (variable.manifold == nullptr) {
            MatrixRef(plus, variable.ambient_size, variable.tangent_size)
                .setIdentity();
          } else {
            variable.manifold->PlusJacobian(x + variable.ambient_offset, plus);
          }
        });
  }
  ParallelFor(
      options_.num_threads, static_cast<int>(blocks_.size()), [&](int i) {
        block_ok_[i] = EvaluateBlock(i, x, derivatives, multipliers) ? 1 : 0;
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
    const Workspace& w = workspaces_[i];
    const bool is_constraint = block.kind == FunctionKind::kConstraint ||
                               block.kind == FunctionKind::kBound;
    if (is_constraint) {
      std::copy(w.values.begin(), w.values.end(),
                constraints_.data() + block.row_offset);
    } else {
      cost_ += w.cost;
    }
    if (!derivatives) continue;
    for (size_t p = 0; p < block.parameters.size(); ++p) {
      const int v = block.parameters[p].variable;
      if (v < 0) continue;
      const VariableBlock& variable = program_.variables[v];
      ConstMatrixRef jacobian(w.tangent_jacobian.data() + w.tangent_offsets[p],
                              block.num_rows, variable.tangent_size);
      if (is_constraint) {
        jacobian_pattern_.AddDenseBlock(w.jacobian_block_ids[p],
                                        jacobian.data(), jacobian_.valuePtr());
      } else {
        // Residuals: ∇(½‖r̃‖²) = J̃ᵀr̃; objective terms: the Jacobian row.
        auto gradient =
            gradient_.segment(variable.tangent_offset, variable.tangent_size);
        if (block.kind == FunctionKind::kResidual) {
          gradient.noalias() +=
              jacobian.transpose() * Eigen::Map<const Eigen::VectorXd>(
                                         w.values.data(), block.num_rows);
        } else {
          gradient += jacobian.row(0).transpose();
        }
      }
    }
    for (const Workspace::Pair& pair : w.pairs) {
      hessian_pattern_.AddDenseBlock(pair.block_id,
                                     w.pair_values.data() + pair.offset,
                                     hessian_.valuePtr());
    }
  }
}

bool Evaluator::EvaluateValues(const double* x, double* cost,
                               Vector* constraints, std::string* error) {
  if (!EvaluateBlocks(x, /*derivatives=*/false, nullptr, error)) return false;
  *cost = cost_;
  *constraints = constraints_;
  return true;
}

bool Evaluator::EvaluateDerivatives(const double* x, const Vector& multipliers,
                                    std::string* error) {
  return EvaluateBlocks(x, /*derivatives=*/true, &multipliers, error);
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
