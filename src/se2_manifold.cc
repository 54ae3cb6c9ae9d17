#include "proxnlp/se2_manifold.h"

#include <cmath>

namespace proxnlp {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

// sin φ/φ and (1 − cos φ)/φ, the entries of V(φ). Below 1e-4 the series
// avoid 0/0; neither closed form (with 1 − cos φ = 2 sin²(φ/2)) cancels.
void ArcCoefficients(double phi, double* a, double* b) {
  if (std::abs(phi) < 1e-4) {
    const double p2 = phi * phi;
    *a = 1.0 - p2 / 6.0 + p2 * p2 / 120.0;
    *b = phi * (0.5 - p2 / 24.0 + p2 * p2 / 720.0);
    return;
  }
  const double s = std::sin(0.5 * phi);
  *a = std::sin(phi) / phi;
  *b = 2.0 * s * s / phi;
}

}  // namespace

bool SE2Manifold::Plus(const double* x, const double* delta,
                       double* x_plus_delta) const {
  double a, b;
  ArcCoefficients(delta[2], &a, &b);
  // Translation of Exp(δ) in the body frame, then rotated into the world.
  const double u = a * delta[0] - b * delta[1];
  const double v = b * delta[0] + a * delta[1];
  const double c = std::cos(x[2]);
  const double s = std::sin(x[2]);
  x_plus_delta[0] = x[0] + c * u - s * v;
  x_plus_delta[1] = x[1] + s * u + c * v;
  // The principal heading, so that Plus(X, Minus(Y, X)) = Y for headings in
  // [−π, π]. remainder is exact and returns θ itself for θ in [−π, π], so
  // Plus(X, 0) = X there.
  x_plus_delta[2] = std::remainder(x[2] + delta[2], kTwoPi);
  return true;
}

bool SE2Manifold::PlusJacobian(const double* x, double* jacobian) const {
  const double c = std::cos(x[2]);
  const double s = std::sin(x[2]);
  jacobian[0] = c, jacobian[1] = -s, jacobian[2] = 0.0;
  jacobian[3] = s, jacobian[4] = c, jacobian[5] = 0.0;
  jacobian[6] = 0.0, jacobian[7] = 0.0, jacobian[8] = 1.0;
  return true;
}

bool SE2Manifold::Minus(const double* y, const double* x,
                        double* y_minus_x) const {
  const double c = std::cos(x[2]);
  const double s = std::sin(x[2]);
  const double dx = y[0] - x[0];
  const double dy = y[1] - x[1];
  // Relative translation in X's frame, and the principal relative heading.
  const double u = c * dx + s * dy;
  const double v = -s * dx + c * dy;
  const double phi = std::remainder(y[2] - x[2], kTwoPi);
  double a, b;
  ArcCoefficients(phi, &a, &b);
  // V(φ)⁻¹ = [[a, b], [−b, a]] / (a² + b²); a² + b² = (sin(φ/2)/(φ/2))² ≥
  // (2/π)² on [−π, π], so the division is safe.
  const double det = a * a + b * b;
  y_minus_x[0] = (a * u + b * v) / det;
  y_minus_x[1] = (-b * u + a * v) / det;
  y_minus_x[2] = phi;
  return true;
}

bool SE2Manifold::MinusJacobian(const double* x, double* jacobian) const {
  const double c = std::cos(x[2]);
  const double s = std::sin(x[2]);
  jacobian[0] = c, jacobian[1] = s, jacobian[2] = 0.0;
  jacobian[3] = -s, jacobian[4] = c, jacobian[5] = 0.0;
  jacobian[6] = 0.0, jacobian[7] = 0.0, jacobian[8] = 1.0;
  return true;
}

}  // namespace proxnlp
