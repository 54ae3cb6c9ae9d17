#include "nlp_scaling.h"

#include <algorithm>
#include <cmath>

#include "inf_norm.h"

namespace proxnlp::internal {

bool NlpScaling::MayApply(const NlpScalingOptions& options,
                          const Program& program) {
  return program.num_constraints > 0 && (options.objective_max_gradient > 0.0 ||
                                         options.constraint_max_gradient > 0.0);
}

NlpScaling NlpScaling::Compute(const NlpScalingOptions& options,
                               const Program& program, bool has_penalties,
                               const Vector& gradient,
                               const Eigen::SparseMatrix<double>& jacobian) {
  NlpScaling scaling;
  const int m = program.num_constraints;
  if (m == 0) return scaling;

  const double objective_max = options.objective_max_gradient;
  if (objective_max > 0.0 && !has_penalties) {
    const double norm = InfNorm(gradient);
    if (norm > objective_max && std::isfinite(norm)) {
      scaling.objective_scale_ = objective_max / norm;
    }
  }

  const double constraint_max = options.constraint_max_gradient;
  if (constraint_max <= 0.0) return scaling;
  Vector row_gradient = Vector::Zero(m);
  for (int col = 0; col < jacobian.outerSize(); ++col) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(jacobian, col); it;
         ++it) {
      row_gradient[it.row()] =
          std::max(row_gradient[it.row()], std::abs(it.value()));
    }
  }
  Vector scales = Vector::Ones(m);
  int num_scaled = 0;
  for (const FunctionBlock& block : program.constraint_blocks) {
    if (block.kind != FunctionKind::kConstraint ||
        !block.set->IsInvariantUnderRowScaling()) {
      continue;
    }
    for (int k = 0; k < block.num_rows; ++k) {
      const double row = row_gradient[block.row_offset + k];
      if (row > constraint_max && std::isfinite(row)) {
        scales[block.row_offset + k] = constraint_max / row;
        ++num_scaled;
      }
    }
  }
  if (num_scaled == 0) return scaling;
  scaling.constraint_scales_ = scales;
  scaling.num_scaled_constraints_ = num_scaled;
  scaling.min_constraint_scale_ = scales.minCoeff();
  return scaling;
}

NlpScaling::Vector NlpScaling::ToScaledMultipliers(
    const Vector& user_lambda) const {
  Vector lambda = user_lambda;
  if (objective_scale_ != 1.0) lambda *= objective_scale_;
  if (constraint_scales_.size() > 0) {
    lambda = lambda.cwiseQuotient(constraint_scales_);
  }
  return lambda;
}

NlpScaling::Vector NlpScaling::ToUserMultipliers(const Vector& lambda) const {
  Vector user_lambda;
  ToUserMultipliers(lambda, &user_lambda);
  return user_lambda;
}

void NlpScaling::ToUserMultipliers(const Vector& lambda,
                                   Vector* user_lambda) const {
  if (constraint_scales_.size() == 0) {
    *user_lambda = lambda / objective_scale_;
  } else {
    *user_lambda = (lambda / objective_scale_).cwiseProduct(constraint_scales_);
  }
}

NlpScaling::Vector NlpScaling::ToUserConstraints(const Vector& c) const {
  Vector user_c;
  ToUserConstraints(c, &user_c);
  return user_c;
}

void NlpScaling::ToUserConstraints(const Vector& c, Vector* user_c) const {
  if (constraint_scales_.size() == 0) {
    *user_c = c;
  } else {
    *user_c = c.cwiseQuotient(constraint_scales_);
  }
}

}  // namespace proxnlp::internal
