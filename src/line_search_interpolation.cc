#include "line_search_interpolation.h"

#include <cmath>

namespace proxnlp::internal {

double QuadraticInterpolationMinimizer(double phi0, double dphi0, double alpha,
                                       double phi_alpha) {
  // q(a) = phi0 + dphi0 a + c a², with c fixed by q(alpha) = phi_alpha.
  const double c = (phi_alpha - phi0 - dphi0 * alpha) / (alpha * alpha);
  if (!(c > 0.0)) return -1.0;
  return -dphi0 / (2.0 * c);
}

double CubicInterpolationMinimizer(double phi0, double dphi0,
                                   double alpha_older, double phi_older,
                                   double alpha_newer, double phi_newer) {
  // c(a) = phi0 + dphi0 a + b a² + k a³. The two conditions give
  //   b a_i² + k a_i³ = r_i,  r_i = phi_i − phi0 − dphi0 a_i,
  // solved here by Cramer's rule with each r_i next to its own a_i.
  const double r_newer = phi_newer - phi0 - dphi0 * alpha_newer;
  const double r_older = phi_older - phi0 - dphi0 * alpha_older;
  const double a0 = alpha_older, a1 = alpha_newer;
  const double det = a0 * a0 * a1 * a1 * (a1 - a0);
  if (det == 0.0) return -1.0;
  const double k = (a0 * a0 * r_newer - a1 * a1 * r_older) / det;
  const double b = (-a0 * a0 * a0 * r_newer + a1 * a1 * a1 * r_older) / det;
  if (k == 0.0) {
    return b > 0.0 ? -dphi0 / (2.0 * b) : -1.0;
  }
  const double discriminant = b * b - 3.0 * k * dphi0;
  if (discriminant < 0.0) return -1.0;
  // Root of c'(a) = dphi0 + 2 b a + 3 k a² where c'' > 0, written to avoid
  // cancellation when b > 0.
  const double root = std::sqrt(discriminant);
  return b > 0.0 ? -dphi0 / (b + root) : (-b + root) / (3.0 * k);
}

double SafeguardedStep(double interpolated, double alpha,
                       double min_contraction, double max_contraction) {
  const double low = min_contraction * alpha;
  const double high = max_contraction * alpha;
  if (!std::isfinite(interpolated) || interpolated < low) return low;
  if (interpolated > high) return high;
  return interpolated;
}

}  // namespace proxnlp::internal
