// Hard parameter bounds (Solver::Options::hard_parameter_bounds): the
// Euclidean parameter bounds are kept by projection, as in Bertsekas's
// projected Newton method, not as augmented-Lagrangian rows. Their rows
// stay in c but are never active and carry λ = λ_e = 0 in the iteration;
// their multipliers are read off the Lagrangian gradient for the
// certificate. This class also holds the binding set: the coordinates at a
// bound that are fixed (dx = 0) in the current Newton step.

#ifndef PROXNLP_SRC_HARD_BOUNDS_H_
#define PROXNLP_SRC_HARD_BOUNDS_H_

#include <vector>

#include "Eigen/Core"
#include "Eigen/SparseCore"
#include "bound_projection.h"
#include "program.h"

namespace proxnlp::internal {

class HardBounds {
 public:
  using Vector = Eigen::VectorXd;
  using Coordinate = BoundProjection::Coordinate;

  // `enabled`: the option; the bounds are hard only if some exist.
  HardBounds(const Program& program, bool enabled);

  // The box of the Euclidean bounds, hard or not.
  const BoundProjection& box() const { return box_; }
  // Hard bounds are in force.
  bool enabled() const { return enabled_; }
  // Every one of the program's constraint rows is a hard bound.
  bool only_bound_rows() const { return only_bound_rows_; }

  // Clamps x into the box when the bounds are hard. True if a coordinate
  // moved.
  bool Project(Vector* x) const;

  // Marks the hard-bound rows inactive and zeroes their Π_N.
  void ClearRows(std::vector<bool>* active, Vector* normal) const;
  // Zeroes the hard-bound rows of λ.
  void ZeroRows(Vector* lambda) const;
  // Writes into λ's hard-bound rows the multipliers that cancel ∇F + Jᵀλ on
  // the coordinates at a bound, where their sign puts them in the normal
  // cone of the box (and 0 elsewhere).
  void FillMultipliers(const Vector& x, const Vector& gradient,
                       const Eigen::SparseMatrix<double>& jacobian,
                       Vector* lambda) const;

  // True if moving coordinate k along `direction` leaves the box at the
  // bound it is on. A gradient g pushes out where −g does.
  static bool PointsOut(const Coordinate& k, const Vector& x,
                        double direction) {
    return (x[k.ambient] <= k.lower && direction < 0.0) ||
           (x[k.ambient] >= k.upper && direction > 0.0);
  }
  // Zeroes the components of `direction` that leave the box: what the
  // projection onto the box holds at small steps (nothing when the bounds
  // are not hard).
  void HoldAtBounds(const Vector& x, Vector* direction) const;
  // Zeroes the components of a gradient g along which a descent step −g
  // would leave the box.
  void BlockGradient(const Vector& x, Vector* gradient) const;
  // True if dx moves a coordinate at its bound out of the box.
  bool PushesOutOfBox(const Vector& x, const Vector& dx) const;

  // --- The binding set ------------------------------------------------------

  // The coordinates at a bound that the merit's gradient pushes out of the
  // box, read at x.
  void ComputeBindingSet(const Vector& x, const Vector& merit_gradient);
  // After a solve with the binding set fixed: fixes the coordinates at a
  // bound that dx would carry out of the box and, when `predicted` is given,
  // frees the fixed ones where the step's predicted Lagrangian gradient
  // ∇L + H dx + J_Aᵀdλ points into it. A coordinate is released only if
  // untouched in this step, and fixed again at most once after a release
  // (the step then pushes it out all the same), so the re-solves cannot
  // cycle. True if the set changed.
  bool UpdateBindingSetFromStep(const Vector& x, const Vector& dx,
                                const Vector* predicted);
  // Indices into box().coordinates() of the fixed coordinates.
  const std::vector<int>& binding() const { return binding_; }
  void set_binding(const std::vector<int>& binding) { binding_ = binding; }
  // A tangent-size mask of the fixed coordinates, into `fixed`.
  void FixedTangents(int num_tangent, std::vector<bool>* fixed) const;
  // Zeroes the binding coordinates of a tangent vector.
  void ZeroBindingCoordinates(Vector* v) const;

 private:
  const BoundProjection box_;
  const bool enabled_;
  const bool only_bound_rows_;
  std::vector<int> binding_;
  // How often a re-solve of this step changed each coordinate's status.
  std::vector<int> binding_changes_;
  // UpdateBindingSetFromStep's workspace: the old set as a mask, the new
  // set.
  std::vector<bool> is_binding_;
  std::vector<int> next_binding_;
  // FillMultipliers' Lagrangian gradient (the bounds are used by one
  // thread).
  mutable Vector lagrangian_gradient_;
};

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_HARD_BOUNDS_H_
