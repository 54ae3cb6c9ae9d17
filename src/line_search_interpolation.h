// Safeguarded polynomial interpolation for backtracking line searches on
// φ(α) = merit(x ⊞ α dx, λ + α dλ).

#ifndef PROXNLP_SRC_LINE_SEARCH_INTERPOLATION_H_
#define PROXNLP_SRC_LINE_SEARCH_INTERPOLATION_H_

namespace proxnlp::internal {

// Minimiser of the quadratic q with q(0) = phi0, q'(0) = dphi0 < 0 and
// q(alpha) = phi_alpha. Returns a negative value when q has no minimiser
// (not convex).
double QuadraticInterpolationMinimizer(double phi0, double dphi0, double alpha,
                                       double phi_alpha);

// Minimiser of the cubic c with c(0) = phi0, c'(0) = dphi0 < 0,
// c(alpha_older) = phi_older and c(alpha_newer) = phi_newer (Nocedal &
// Wright, Numerical Optimization, eq. 3.58; each trial value is paired with
// its own step length). Returns a negative value when the cubic has no
// local minimiser.
double CubicInterpolationMinimizer(double phi0, double dphi0,
                                   double alpha_older, double phi_older,
                                   double alpha_newer, double phi_newer);

// Next trial step after `alpha` failed: the interpolated minimiser, clamped
// to [min_contraction, max_contraction] · alpha (the clamp also replaces a
// missing or non-finite minimiser).
double SafeguardedStep(double interpolated, double alpha,
                       double min_contraction, double max_contraction);

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_LINE_SEARCH_INTERPOLATION_H_
