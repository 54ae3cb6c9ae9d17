#include "finite_difference_hessian.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>

namespace proxnlp::internal {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace

// The moved point and the function's outputs and Jacobians there.
struct FiniteDifferenceHessian::Scratch {
  std::vector<double> point;  // all coordinates, stacked
  std::vector<const double*> parameter_pointers;
  std::vector<double> residuals;
  std::vector<std::vector<double>> jacobians;
  std::vector<double*> jacobian_pointers;  // null for constants
};

FiniteDifferenceHessian::FiniteDifferenceHessian(
    const ceres::CostFunction* function,
    std::vector<FiniteDifferenceParameter> parameters)
    : function_(function), parameters_(std::move(parameters)) {
  const std::vector<int>& sizes = function_->parameter_block_sizes();
  for (size_t p = 0; p < parameters_.size(); ++p) {
    if (parameters_[p].variable) num_variable_coordinates_ += sizes[p];
  }
}

bool FiniteDifferenceHessian::WeightedGradient(const double* weights,
                                               Scratch* scratch,
                                               double* gradient) const {
  const int rows = function_->num_residuals();
  if (!function_->Evaluate(scratch->parameter_pointers.data(),
                           scratch->residuals.data(),
                           scratch->jacobian_pointers.data())) {
    return false;
  }
  const std::vector<int>& sizes = function_->parameter_block_sizes();
  for (size_t p = 0, offset = 0; p < parameters_.size();
       offset += sizes[p], ++p) {
    const int size = sizes[p];
    const double* jacobian = scratch->jacobian_pointers[p];
    for (int j = 0; j < size; ++j) {
      double sum = 0.0;
      if (jacobian != nullptr) {
        for (int k = 0; k < rows; ++k)
          sum += weights[k] * jacobian[k * size + j];
      }
      if (!std::isfinite(sum)) return false;
      gradient[offset + j] = sum;
    }
  }
  return true;
}

bool FiniteDifferenceHessian::EvaluateWeightedHessian(
    double const* const* parameters, const double* weights,
    double* hessian) const {
  const std::vector<int>& sizes = function_->parameter_block_sizes();
  const int num_blocks = static_cast<int>(parameters_.size());
  const int rows = function_->num_residuals();
  int n = 0;
  for (int p = 0; p < num_blocks; ++p) n += sizes[p];
  std::fill(hessian, hessian + n * n, 0.0);
  if (std::all_of(weights, weights + rows, [](double w) { return w == 0.0; })) {
    return true;
  }

  Scratch scratch;
  scratch.point.resize(n);
  scratch.residuals.resize(rows);
  scratch.jacobians.resize(num_blocks);
  // Where each coordinate's parameter block and bounds are.
  std::vector<int> block_of(n);
  std::vector<int> index_in_block(n);
  for (int p = 0, offset = 0; p < num_blocks; offset += sizes[p], ++p) {
    std::copy(parameters[p], parameters[p] + sizes[p],
              scratch.point.data() + offset);
    scratch.parameter_pointers.push_back(scratch.point.data() + offset);
    if (parameters_[p].variable) scratch.jacobians[p].resize(rows * sizes[p]);
    scratch.jacobian_pointers.push_back(
        parameters_[p].variable ? scratch.jacobians[p].data() : nullptr);
    for (int j = 0; j < sizes[p]; ++j) {
      block_of[offset + j] = p;
      index_in_block[offset + j] = j;
    }
  }

  // g(x), computed when a one-sided formula first needs it.
  std::vector<double> base;
  bool base_failed = false;
  std::vector<double> plus(n), minus(n), column(n);
  // g at x + step eᵢ into `out`; x is restored after.
  auto gradient_at = [&](int i, double step, double* out) {
    const double x = scratch.point[i];
    scratch.point[i] = x + step;
    const bool ok = WeightedGradient(weights, &scratch, out);
    scratch.point[i] = x;
    return ok;
  };
  // Column i by the one-sided formula towards `sign` with step h.
  auto one_sided = [&](int i, double sign, double h) {
    if (base_failed) return false;
    if (base.empty()) {
      base.resize(n);
      if (!WeightedGradient(weights, &scratch, base.data())) {
        base_failed = true;
        return false;
      }
    }
    if (!gradient_at(i, sign * h, plus.data()) ||
        !gradient_at(i, 2.0 * sign * h, minus.data())) {
      return false;
    }
    for (int r = 0; r < n; ++r) {
      column[r] =
          sign * (-3.0 * base[r] + 4.0 * plus[r] - minus[r]) / (2.0 * h);
    }
    return true;
  };

  std::vector<char> dropped(n, 0);
  for (int i = 0; i < n; ++i) {
    const FiniteDifferenceParameter& parameter = parameters_[block_of[i]];
    if (!parameter.variable) continue;
    const double x = scratch.point[i];
    const int j = index_in_block[i];
    const double lower =
        parameter.lower.empty() ? -kInfinity : parameter.lower[j];
    const double upper =
        parameter.upper.empty() ? kInfinity : parameter.upper[j];
    const double room_down = std::max(0.0, x - lower);
    const double room_up = std::max(0.0, upper - x);
    // The step actually taken, so that x ± h is exact.
    double h = std::max(kStep, kRelativeStep * std::abs(x));
    h = (x + h) - x;
    bool done = false;
    if (room_down >= h && room_up >= h && gradient_at(i, h, plus.data()) &&
        gradient_at(i, -h, minus.data())) {
      for (int r = 0; r < n; ++r) column[r] = (plus[r] - minus[r]) / (2.0 * h);
      done = true;
    }
    // One-sided, towards the side with room for 2h first.
    for (const double sign : {room_up >= room_down ? 1.0 : -1.0,
                              room_up >= room_down ? -1.0 : 1.0}) {
      if (done) break;
      const double room = sign > 0.0 ? room_up : room_down;
      const double step = std::min(h, 0.5 * room);
      if (step <= 0.0) continue;
      done = one_sided(i, sign, step);
    }
    if (!done) {
      dropped[i] = 1;
      continue;
    }
    for (int r = 0; r < n; ++r) hessian[r * n + i] = column[r];
  }

  for (int i = 0; i < n; ++i) {
    for (int j = i; j < n; ++j) {
      const double h = (dropped[i] || dropped[j])
                           ? 0.0
                           : 0.5 * (hessian[i * n + j] + hessian[j * n + i]);
      hessian[i * n + j] = h;
      hessian[j * n + i] = h;
    }
  }
  return true;
}

void AddFiniteDifferenceHessians(bool residual_blocks, Program* program) {
  // Ambient bounds per variable, from the bound blocks.
  std::vector<std::vector<double>> lower(program->variables.size());
  std::vector<std::vector<double>> upper(program->variables.size());
  for (const FunctionBlock& block : program->constraint_blocks) {
    if (block.kind != FunctionKind::kBound) continue;
    const auto* box = dynamic_cast<const BoxSet*>(block.set);
    if (box == nullptr) continue;
    const int v = block.parameters[0].variable;
    lower[v].assign(program->variables[v].ambient_size, -kInfinity);
    upper[v].assign(program->variables[v].ambient_size, kInfinity);
    for (size_t r = 0; r < block.bounded_coordinates.size(); ++r) {
      lower[v][block.bounded_coordinates[r]] = box->lower()[r];
      upper[v][block.bounded_coordinates[r]] = box->upper()[r];
    }
  }
  auto add = [&](FunctionBlock* block) {
    if (block->second_order != nullptr || block->function == nullptr) return;
    std::vector<FiniteDifferenceParameter> parameters;
    for (const FunctionParameter& parameter : block->parameters) {
      FiniteDifferenceParameter p;
      p.variable = parameter.variable >= 0;
      if (p.variable) {
        p.lower = lower[parameter.variable];
        p.upper = upper[parameter.variable];
      }
      parameters.push_back(std::move(p));
    }
    program->owned_second_order.push_back(
        std::make_unique<FiniteDifferenceHessian>(block->function,
                                                  std::move(parameters)));
    block->second_order = program->owned_second_order.back().get();
    block->second_order_source = SecondOrderSource::kFiniteDifferences;
  };
  if (residual_blocks) {
    for (FunctionBlock& block : program->residual_blocks) add(&block);
  }
  for (FunctionBlock& block : program->constraint_blocks) {
    if (block.kind == FunctionKind::kConstraint) add(&block);
  }
  for (FunctionBlock& block : program->objective_terms) add(&block);
}

}  // namespace proxnlp::internal
