#include "hard_bounds.h"

namespace proxnlp::internal {

HardBounds::HardBounds(const Program& program, bool enabled)
    : box_(program),
      enabled_(enabled && !box_.empty()),
      only_bound_rows_(enabled_ &&
                       program.num_constraints ==
                           static_cast<int>(box_.coordinates().size())) {
  // The buffers at their sizes now, so that no iteration allocates them.
  const size_t num_coordinates = box_.coordinates().size();
  binding_.reserve(num_coordinates);
  binding_changes_.reserve(num_coordinates);
  is_binding_.reserve(num_coordinates);
  next_binding_.reserve(num_coordinates);
  if (enabled_) lagrangian_gradient_.resize(program.num_tangent);
}

bool HardBounds::Project(Vector* x) const {
  return enabled_ && box_.Project(x);
}

void HardBounds::ClearRows(std::vector<bool>* active, Vector* normal) const {
  if (!enabled_) return;
  for (const Coordinate& k : box_.coordinates()) {
    (*active)[k.row] = false;
    (*normal)[k.row] = 0.0;
  }
}

void HardBounds::ZeroRows(Vector* lambda) const {
  if (!enabled_) return;
  for (const Coordinate& k : box_.coordinates()) (*lambda)[k.row] = 0.0;
}

void HardBounds::FillMultipliers(const Vector& x, const Vector& gradient,
                                 const Eigen::SparseMatrix<double>& jacobian,
                                 Vector* lambda) const {
  if (!enabled_) return;
  ZeroRows(lambda);
  Vector& g = lagrangian_gradient_;
  g = gradient;
  g.noalias() += jacobian.transpose() * *lambda;
  for (const Coordinate& k : box_.coordinates()) {
    if (PointsOut(k, x, -g[k.tangent])) (*lambda)[k.row] = -g[k.tangent];
  }
}

void HardBounds::HoldAtBounds(const Vector& x, Vector* direction) const {
  if (!enabled_) return;
  for (const Coordinate& k : box_.coordinates()) {
    if (PointsOut(k, x, (*direction)[k.tangent])) (*direction)[k.tangent] = 0.0;
  }
}

void HardBounds::BlockGradient(const Vector& x, Vector* gradient) const {
  if (!enabled_) return;
  for (const Coordinate& k : box_.coordinates()) {
    if (PointsOut(k, x, -(*gradient)[k.tangent])) (*gradient)[k.tangent] = 0.0;
  }
}

bool HardBounds::PushesOutOfBox(const Vector& x, const Vector& dx) const {
  if (!enabled_) return false;
  for (const Coordinate& k : box_.coordinates()) {
    if (PointsOut(k, x, dx[k.tangent])) return true;
  }
  return false;
}

void HardBounds::ComputeBindingSet(const Vector& x,
                                   const Vector& merit_gradient) {
  binding_.clear();
  const auto& coordinates = box_.coordinates();
  binding_changes_.assign(coordinates.size(), 0);
  for (int index = 0; index < static_cast<int>(coordinates.size()); ++index) {
    if (PointsOut(coordinates[index], x,
                  -merit_gradient[coordinates[index].tangent])) {
      binding_.push_back(index);
    }
  }
}

bool HardBounds::UpdateBindingSetFromStep(const Vector& x, const Vector& dx,
                                          const Vector* predicted) {
  const auto& coordinates = box_.coordinates();
  // Before any ComputeBindingSet (or after set_binding), no coordinate has
  // changed yet.
  binding_changes_.resize(coordinates.size(), 0);
  std::vector<bool>& is_binding = is_binding_;
  is_binding.assign(coordinates.size(), false);
  for (int index : binding_) is_binding[index] = true;
  std::vector<int>& next = next_binding_;
  next.clear();
  bool changed = false;
  for (int index = 0; index < static_cast<int>(coordinates.size()); ++index) {
    const Coordinate& k = coordinates[index];
    const int t = k.tangent;
    const bool at_lower = x[k.ambient] <= k.lower;
    const bool at_upper = x[k.ambient] >= k.upper;
    bool binding = is_binding[index];
    if (binding && binding_changes_[index] == 0) {
      // A fixed variable (lower = upper) is never released.
      binding = predicted == nullptr || k.lower == k.upper ||
                !(at_lower ? (*predicted)[t] < 0.0 : (*predicted)[t] > 0.0);
    } else if (!binding && binding_changes_[index] <= 1) {
      const double end = x[k.ambient] + dx[t];
      binding = (at_lower && end < k.lower) || (at_upper && end > k.upper);
    }
    if (binding != is_binding[index]) {
      ++binding_changes_[index];
      changed = true;
    }
    if (binding) next.push_back(index);
  }
  binding_.swap(next);
  return changed;
}

void HardBounds::FixedTangents(int num_tangent,
                               std::vector<bool>* fixed) const {
  fixed->assign(num_tangent, false);
  for (int index : binding_) (*fixed)[box_.coordinates()[index].tangent] = true;
}

void HardBounds::ZeroBindingCoordinates(Vector* v) const {
  for (int index : binding_) (*v)[box_.coordinates()[index].tangent] = 0.0;
}

}  // namespace proxnlp::internal
