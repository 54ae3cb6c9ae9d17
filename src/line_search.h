// Backtracking Armijo line search on a one-dimensional merit φ(α).

#ifndef PROXNLP_SRC_LINE_SEARCH_H_
#define PROXNLP_SRC_LINE_SEARCH_H_

#include "function_ref.h"

namespace proxnlp::internal {

struct LineSearchOptions {
  double armijo_c1 = 1e-4;
  double min_contraction = 0.1;
  double max_contraction = 0.5;
  double min_step_size = 1e-12;
  // How often the search may bend its path (see ArmijoBacktracking).
  int max_bends = 1;
};

struct LineSearchResult {
  // The accepted step, or 0 when no trial down to min_step_size could be
  // evaluated. The accepted step is always the last one `phi` was called
  // with, so a caller may keep the state of that call.
  double step_size = 0.0;
  int num_evaluations = 0;
};

// The rounding error of a merit value φ: 10 ε |φ|. A change smaller than
// this is no change.
double RoundingSlack(double phi);

// Finds α with φ(α) ≤ φ_ref + c1 α φ'(0) + slack, φ_ref = max(φ(0),
// reference_value), trying α = 1 first and
// backtracking by safeguarded quadratic (first) and cubic (later)
// interpolation; when the interpolated minimiser falls below the lower
// safeguard the model is not trusted and the step is multiplied by
// max_contraction instead. `phi` returns +∞ (or any non-finite value) where the
// trial point cannot be evaluated; such a trial is never accepted. The slack,
// RoundingSlack(φ(0)), accepts steps whose decrease is below the rounding error of φ
// itself. A direction that is not a descent direction (φ'(0) ≥ 0) takes the
// first finite trial. Below min_step_size the first finite trial is taken:
// the merit is then flat to rounding along the direction. A reference value
// above φ(0) makes the test nonmonotone (pass -∞ for the classic test).
//
// When the full step α = 1 is finite but fails the test and `bend` is
// given, bend() may change the path φ follows, keeping φ(0) and φ'(0) (a
// second-order correction); if it returns true, α = 1 is tried again on the
// new path and the backtracking continues along it. A full step that fails
// on a bent path may be bent again, up to max_bends bends in all, while
// each bend lowered φ(1): one that did not is the path's last.
LineSearchResult ArmijoBacktracking(
    const LineSearchOptions& options, double phi0, double dphi0,
    double reference_value, FunctionRef<double(double)> phi,
    FunctionRef<bool()> bend);

// The search on a straight path that never bends.
LineSearchResult ArmijoBacktracking(const LineSearchOptions& options,
                                    double phi0, double dphi0,
                                    double reference_value,
                                    FunctionRef<double(double)> phi);

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_LINE_SEARCH_H_
