/// \file
/// proxnlp: the planar rigid motions SE(2) as a Ceres manifold.

#ifndef PROXNLP_SE2_MANIFOLD_H_
#define PROXNLP_SE2_MANIFOLD_H_

#include "ceres/manifold.h"

namespace proxnlp {

/// A planar pose stored as 3 numbers (x, y, θ): the position of the body in
/// the world frame and its heading in radians, i.e. the transform
/// X = (R(θ), t) with t = (x, y). The tangent space is the Lie algebra se(2)
/// with coordinates (ρ_x, ρ_y, φ), translation first, in the body frame:
/// perturbations are right-multiplicative, as in Ceres's quaternion
/// manifolds,
///
///   Plus(X, δ)  = X ∘ Exp(δ),   Exp(ρ, φ) = (R(φ), V(φ) ρ),
///   Minus(Y, X) = Log(X⁻¹ ∘ Y),
///   V(φ) = [[sin φ/φ, −(1 − cos φ)/φ], [(1 − cos φ)/φ, sin φ/φ]],
///
/// the exact group exponential: a tangent step is a constant-velocity motion
/// (a circular arc), not a straight translation plus a turn.
///
/// Plus returns the principal heading θ + φ wrapped into [−π, π], and Minus
/// the principal relative heading (Log is the principal one), so Ceres's
/// manifold invariants hold for headings in [−π, π]: Plus(X, 0) = X and
/// Plus(X, Minus(Y, X)) = Y exactly (a heading outside [−π, π] is wrapped by
/// the first Plus, as Ceres's own 2D pose-graph example does). The stored
/// heading jumps by 2π where it crosses ±π, and Minus is not continuous where
/// the relative heading does; functions of the pose should use cos θ and
/// sin θ (or the relative pose), which do not see the jump.
class SE2Manifold final : public ceres::Manifold {
 public:
  /// 3 numbers per point (see the storage above).
  int AmbientSize() const override { return 3; }
  /// 3 tangent coordinates.
  int TangentSize() const override { return 3; }

  /// x_plus_delta = X ∘ Exp(delta). x and x_plus_delta may alias.
  bool Plus(const double* x, const double* delta,
            double* x_plus_delta) const override;
  /// 3×3, row-major: ∂Plus(X, δ)/∂δ at δ = 0 = diag(R(θ), 1).
  bool PlusJacobian(const double* x, double* jacobian) const override;
  /// y_minus_x = Log(X⁻¹ ∘ Y).
  bool Minus(const double* y, const double* x,
             double* y_minus_x) const override;
  /// 3×3, row-major: ∂Minus(Y, X)/∂Y at Y = X = diag(R(θ)ᵀ, 1).
  bool MinusJacobian(const double* x, double* jacobian) const override;
};

}  // namespace proxnlp

#endif  // PROXNLP_SE2_MANIFOLD_H_
