#include "line_search.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "line_search_interpolation.h"

namespace proxnlp::internal {

double RoundingSlack(double phi) {
  return 10.0 * std::numeric_limits<double>::epsilon() * std::abs(phi);
}

LineSearchResult ArmijoBacktracking(const LineSearchOptions& options,
                                    double phi0, double dphi0,
                                    double reference_value,
                                    FunctionRef<double(double)> phi,
                                    FunctionRef<bool()> bend) {
  LineSearchResult result;
  const double reference = std::max(phi0, reference_value);
  const double rounding_slack = RoundingSlack(phi0);
  double alpha = 1.0;
  double previous_alpha = -1.0, previous_phi = 0.0;
  int bends = 0;
  // φ(1) before the last bend: the next bend is tried only below it.
  double value_before_bend = std::numeric_limits<double>::infinity();
  for (;;) {
    ++result.num_evaluations;
    const double value = phi(alpha);
    const bool finite = std::isfinite(value);
    if (finite && (dphi0 >= 0.0 || alpha <= options.min_step_size ||
                   value <= reference + options.armijo_c1 * alpha * dphi0 +
                                rounding_slack)) {
      result.step_size = alpha;
      return result;
    }
    if (alpha <= options.min_step_size) return result;
    if (finite && alpha == 1.0 && bends < options.max_bends &&
        value < value_before_bend && bend()) {
      // The same full step on the new path; the rejected value belongs to
      // the old one and carries no model information.
      ++bends;
      value_before_bend = value;
      continue;
    }
    double interpolated = -1.0;
    if (finite) {
      interpolated =
          previous_alpha < 0.0
              ? QuadraticInterpolationMinimizer(phi0, dphi0, alpha, value)
              : CubicInterpolationMinimizer(phi0, dphi0, previous_alpha,
                                            previous_phi, alpha, value);
      previous_alpha = alpha;
      previous_phi = value;
    } else {
      // A failed trial carries no model information.
      previous_alpha = -1.0;
    }
    // A minimiser below the lower safeguard means the polynomial model is
    // poor, typically because a constraint becomes active inside the step
    // and the merit has a kink there; plain halving then stays closer to
    // the kink than the clamp would (docs/algorithm.md, "The line
    // search").
    if (finite && interpolated < options.min_contraction * alpha) {
      interpolated = options.max_contraction * alpha;
    }
    alpha = SafeguardedStep(interpolated, alpha, options.min_contraction,
                            options.max_contraction);
  }
}

LineSearchResult ArmijoBacktracking(const LineSearchOptions& options,
                                    double phi0, double dphi0,
                                    double reference_value,
                                    FunctionRef<double(double)> phi) {
  return ArmijoBacktracking(options, phi0, dphi0, reference_value, phi,
                            [] { return false; });
}

}  // namespace proxnlp::internal
