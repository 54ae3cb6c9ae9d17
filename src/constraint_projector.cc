#include "constraint_projector.h"

#include <algorithm>
#include <utility>

#include "Eigen/Eigenvalues"

namespace proxnlp::internal {

ConstraintProjector::ConstraintProjector(const Program& program)
    : program_(program),
      active_buffer_(new bool[std::max(1, program.num_constraints)]) {
  for (const FunctionBlock& block : program_.constraint_blocks) {
    if (!block.set->IsIndicator()) has_penalties_ = true;
    if (!block.set->HasDiagonalJacobian()) {
      DenseBlock dense;
      dense.set = block.set;
      dense.row_offset = block.row_offset;
      dense.size = block.num_rows;
      dense.jacobian.setZero(block.num_rows, block.num_rows);
      dense.square_root.setZero(block.num_rows, block.num_rows);
      dense_blocks_.push_back(std::move(dense));
    }
  }
}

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
  ProjectOnNormalCone(c, &violation_normal_);
  return violation_normal_.lpNorm<Eigen::Infinity>();
}

void ConstraintProjector::Prox(const Eigen::VectorXd& z, double mu,
                               Eigen::VectorXd* prox) const {
  prox->resize(program_.num_constraints);
  for (const FunctionBlock& block : program_.constraint_blocks) {
    const double* in = z.data() + block.row_offset;
    double* out = prox->data() + block.row_offset;
    if (block.set->IsIndicator()) {
      block.set->Project(in, block.num_rows, out);
    } else {
      block.set->Prox(in, block.num_rows, mu, out);
    }
  }
}

void ConstraintProjector::ProxResidual(const Eigen::VectorXd& z, double mu,
                                       Eigen::VectorXd* residual) const {
  residual->resize(program_.num_constraints);
  for (const FunctionBlock& block : program_.constraint_blocks) {
    const double* in = z.data() + block.row_offset;
    double* out = residual->data() + block.row_offset;
    if (block.set->IsIndicator()) {
      block.set->ProjectOnNormalCone(in, block.num_rows, out);
      continue;
    }
    block.set->Prox(in, block.num_rows, mu, out);
    for (int i = 0; i < block.num_rows; ++i) out[i] = in[i] - out[i];
  }
}

double ConstraintProjector::Penalty(const Eigen::VectorXd& y) const {
  double sum = 0.0;
  if (!has_penalties_) return sum;
  for (const FunctionBlock& block : program_.constraint_blocks) {
    if (block.set->IsIndicator()) continue;
    sum += block.set->Penalty(y.data() + block.row_offset, block.num_rows);
  }
  return sum;
}

double ConstraintProjector::PenaltyAtProx(const Eigen::VectorXd& z,
                                          double mu) const {
  double sum = 0.0;
  if (!has_penalties_) return sum;
  Eigen::VectorXd prox;
  for (const FunctionBlock& block : program_.constraint_blocks) {
    if (block.set->IsIndicator()) continue;
    prox.resize(block.num_rows);
    block.set->Prox(z.data() + block.row_offset, block.num_rows, mu,
                    prox.data());
    sum += block.set->Penalty(prox.data(), block.num_rows);
  }
  return sum;
}

void ConstraintProjector::ComputeProxActiveSet(const Eigen::VectorXd& z,
                                               double mu,
                                               std::vector<bool>* active) {
  for (const FunctionBlock& block : program_.constraint_blocks) {
    const double* in = z.data() + block.row_offset;
    bool* out = active_buffer_.get() + block.row_offset;
    if (!block.set->HasDiagonalJacobian()) {
      std::fill(out, out + block.num_rows, true);
    } else if (block.set->IsIndicator()) {
      block.set->ComputeActiveSet(in, block.num_rows, out);
    } else {
      block.set->ComputeProxActiveSet(in, block.num_rows, mu, out);
    }
  }
  active->assign(active_buffer_.get(),
                 active_buffer_.get() + program_.num_constraints);
}

void ConstraintProjector::ComputeDenseJacobians(const Eigen::VectorXd& z,
                                                double mu) {
  using RowMajorMatrix =
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMajorMatrix p;
  for (DenseBlock& block : dense_blocks_) {
    p.resize(block.size, block.size);
    block.set->ComputeNormalConeJacobian(z.data() + block.row_offset,
                                         block.size, mu, p.data());
    // Symmetrised against rounding in the set's formula.
    block.jacobian = 0.5 * (p + p.transpose());
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(block.jacobian);
    const Eigen::VectorXd roots =
        eigen.eigenvalues().cwiseMax(0.0).cwiseMin(1.0).cwiseSqrt();
    block.square_root = eigen.eigenvectors() * roots.asDiagonal() *
                        eigen.eigenvectors().transpose();
  }
}

bool ConstraintProjector::ScaleDenseRows(
    Eigen::SparseMatrix<double>* jacobian) const {
  if (dense_blocks_.empty()) return true;
  Eigen::VectorXd column_part;
  std::vector<double*> values;
  for (int j = 0; j < jacobian->outerSize(); ++j) {
    // Row indices increase within a column, so each block's entries are
    // consecutive.
    Eigen::SparseMatrix<double>::InnerIterator it(*jacobian, j);
    for (const DenseBlock& block : dense_blocks_) {
      while (it && it.row() < block.row_offset) ++it;
      values.clear();
      while (it && it.row() < block.row_offset + block.size) {
        values.push_back(&it.valueRef());
        ++it;
      }
      if (values.empty()) continue;
      if (static_cast<int>(values.size()) != block.size) return false;
      column_part.resize(block.size);
      for (int i = 0; i < block.size; ++i) column_part[i] = *values[i];
      column_part = block.square_root * column_part;
      for (int i = 0; i < block.size; ++i) *values[i] = column_part[i];
    }
  }
  return true;
}

}  // namespace proxnlp::internal
