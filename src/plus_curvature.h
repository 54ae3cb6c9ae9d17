// The second derivative of a manifold's Plus at δ = 0, contracted with an
// ambient covector g:
//
//   C(x, g)_ij = Σ_a g_a ∂²Plus_a(x, δ)/∂δ_i∂δ_j  at δ = 0,
//
// a symmetric tangent × tangent matrix. With g the ambient gradient of a
// function f, Pᵀ ∇²f P + C(x, g) is the Hessian of δ ↦ f(Plus(x, δ)) at 0
// (P = PlusJacobian): C is the retraction's share of the tangent Hessian.
//
// Closed forms (derived from each class's documented Plus) for proxnlp's
// SE2Manifold, SO3Manifold, SE3Manifold and for every manifold of Ceres 2.1:
// EuclideanManifold, SubsetManifold (C = 0, Plus is affine in δ),
// QuaternionManifold, EigenQuaternionManifold, SphereManifold, LineManifold,
// and ProductManifolds of these, nested or holding their parts through
// pointers. Any other manifold (or a product whose layout cannot be read,
// see plus_curvature.cc) gets central second differences of g·Plus(x, δ)
// along the tangent basis, accurate to ~1e-8 relative.

#ifndef PROXNLP_SRC_PLUS_CURVATURE_H_
#define PROXNLP_SRC_PLUS_CURVATURE_H_

#include <vector>

#include "ceres/manifold.h"

namespace proxnlp::internal {

class PlusCurvature {
 public:
  // `manifold` must outlive this object; null means Euclidean.
  explicit PlusCurvature(const ceres::Manifold* manifold);

  // Plus is affine in δ (Euclidean, SubsetManifold, products of those):
  // C = 0 at every point.
  bool is_zero() const { return pieces_.empty(); }
  // C comes from closed forms, not from finite differences.
  bool is_exact() const { return exact_; }

  // out (tangent × tangent, row-major) = C(x, g), g of ambient size. False
  // when a Plus the finite differences need fails or is not finite.
  bool Evaluate(const double* x, const double* g, double* out) const;

  // One contribution to C, on a range of ambient and tangent coordinates
  // of the manifold.
  struct Piece {
    enum class Kind {
      // ∂²Plus/∂δ_i∂δ_j = −speed² · x δ_ij on the range: Plus moves x along
      // great circles of its sphere at angular speed `speed` per unit of δ
      // (quaternions, spheres, SO(3), the direction of a line).
      kGreatCircle,
      // The coupling of turn and translation in Exp of SE(2) (3 + 3).
      kSE2Translation,
      // The coupling of rotation and translation in Exp of SE(3) (7 + 6).
      kSE3Translation,
      // Second differences of g·Plus(x, δ), δ on the tangent range only.
      kSecondDifferences,
    };
    Kind kind;
    int ambient_offset;
    int ambient_size;
    int tangent_offset;
    int tangent_size;
    double speed_squared = 0.0;  // kGreatCircle
  };

 private:
  const ceres::Manifold* manifold_;
  int ambient_size_ = 0;
  int tangent_size_ = 0;
  bool exact_ = true;
  std::vector<Piece> pieces_;
};

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_PLUS_CURVATURE_H_
