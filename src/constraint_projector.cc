#include "constraint_projector.h"

#include <algorithm>

namespace proxnlp::internal {

ConstraintProjector::ConstraintProjector(const Program& program)
    : program_(program),
      active_buffer_(new bool[std::max(1, program.num_constraints)]) {}

void ConstraintProjector::Project(const Eigen::VectorXd& z,
                                  Eigen::VectorXd* projection) const {
  projection->resize(program_.num_constraints);
  for (const FunctionBlock& block : program_.constraint_blocks) {
    block.set->Project(z.data() + block.row_offset, block.num_rows,
                       projection->data() + block.row_offset);
  }
}

void ConstraintProjector::ProjectOnNormalCone(const Eigen::VectorXd& z,
                                              Eigen::VectorXd* normal) const {
  normal->resize(program_.num_constraints);
  for (const FunctionBlock& block : program_.constraint_blocks) {
    block.set->ProjectOnNormalCone(z.data() + block.row_offset, block.num_rows,
                                   normal->data() + block.row_offset);
  }
}

void ConstraintProjector::ComputeActiveSet(const Eigen::VectorXd& z,
                                           std::vector<bool>* active) {
  for (const FunctionBlock& block : program_.constraint_blocks) {
    block.set->ComputeActiveSet(z.data() + block.row_offset, block.num_rows,
                                active_buffer_.get() + block.row_offset);
  }
  active->assign(active_buffer_.get(),
                 active_buffer_.get() + program_.num_constraints);
}

double ConstraintProjector::Violation(const Eigen::VectorXd& c) const {
  if (c.size() == 0) return 0.0;
  Eigen::VectorXd normal;
  ProjectOnNormalCone(c, &normal);
  return normal.lpNorm<Eigen::Infinity>();
}

}  // namespace proxnlp::internal
