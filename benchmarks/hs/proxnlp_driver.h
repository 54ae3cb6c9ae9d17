// Solves a Hock–Schittkowski problem (the shape of hs_problem.h) with
// proxnlp: the objective as one objective term, the equalities as one
// equality block, the inequalities g(x) ≥ 0 as one block c = −g ≤ 0, and the
// variable bounds as Ceres parameter bounds, all differentiated by
// proxnlp::AutoDiffFunction (exact Hessians).
#ifndef PROXNLP_BENCHMARKS_HS_PROXNLP_DRIVER_H_
#define PROXNLP_BENCHMARKS_HS_PROXNLP_DRIVER_H_

#include <array>
#include <cmath>
#include <vector>

#include "hs/hs_evaluation.h"
#include "proxnlp/proxnlp.h"

namespace proxnlp_hs {

// The options of the comparison: exact Hessian, both tolerances 1e-8,
// IPOPT's iteration limit, and IPOPT's stopping test, the KKT test alone:
// Ceres's function, parameter and gradient tests are off. (With Ceres's
// defaults, TP 25 stops at its start, where the cost is flat to 1e-13 and
// the gradient is 2e-8, as ceres::Solve would.)
inline proxnlp::Solver::Options BenchmarkProxnlpOptions() {
  proxnlp::Solver::Options options;
  options.hessian_approximation = proxnlp::HessianApproximation::EXACT;
  options.primal_tolerance = 1e-8;
  options.dual_tolerance = 1e-8;
  options.function_tolerance = 0.0;
  options.parameter_tolerance = 0.0;
  options.gradient_tolerance = 0.0;
  options.max_num_iterations = 3000;
  return options;
}

namespace internal {

template <class P>
struct ObjectiveAdapter {
  template <typename T>
  bool operator()(const T* x, T* f) const {
    f[0] = P::Objective(x);
    return true;
  }
};

template <class P>
struct EqualityAdapter {
  template <typename T>
  bool operator()(const T* x, T* h) const {
    P::Equalities(x, h);
    return true;
  }
};

// proxnlp's convention is c(x) ≤ 0, the book's g(x) ≥ 0.
template <class P>
struct InequalityAdapter {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    P::Inequalities(x, c);
    for (int i = 0; i < P::kNumInequalities; ++i) c[i] = -c[i];
    return true;
  }
};

// One cold solve from the book's x0 with zero multipliers; the problem is
// built anew so that nothing carries over, and only Solve is timed.
template <class P>
double SolveOnce(const proxnlp::Solver::Options& options,
                 std::array<double, P::kNumVariables>* x,
                 proxnlp::Solver::Summary* summary) {
  constexpr int n = P::kNumVariables;
  *x = P::StartingPoint();
  double* xp = x->data();
  proxnlp::Problem problem;
  problem.objective()->AddParameterBlock(xp, n);
  const auto lower = P::LowerBounds();
  const auto upper = P::UpperBounds();
  for (int i = 0; i < n; ++i) {
    if (std::isfinite(lower[i])) {
      problem.objective()->SetParameterLowerBound(xp, i, lower[i]);
    }
    if (std::isfinite(upper[i])) {
      problem.objective()->SetParameterUpperBound(xp, i, upper[i]);
    }
  }
  problem.AddObjectiveTerm(
      new proxnlp::AutoDiffFunction<ObjectiveAdapter<P>, 1, n>(
          new ObjectiveAdapter<P>),
      xp);
  if constexpr (P::kNumEqualities > 0) {
    problem.AddEqualityConstraintBlock(
        new proxnlp::AutoDiffFunction<EqualityAdapter<P>, P::kNumEqualities, n>(
            new EqualityAdapter<P>),
        xp);
  }
  if constexpr (P::kNumInequalities > 0) {
    problem.AddInequalityConstraintBlock(
        new proxnlp::AutoDiffFunction<InequalityAdapter<P>, P::kNumInequalities,
                                      n>(new InequalityAdapter<P>),
        xp);
  }
  const double start = CpuSeconds();
  proxnlp::Solve(options, &problem, summary);
  return CpuSeconds() - start;
}

}  // namespace internal

// Solves P with `options`, repeated as `timing` says; the record holds the
// last solve and the median time.
template <class P>
SolveRecord SolveWithProxnlp(const proxnlp::Solver::Options& options,
                             const TimingOptions& timing) {
  std::array<double, P::kNumVariables> x;
  proxnlp::Solver::Summary summary;
  SolveRecord record;
  record.time_us = MedianTimeMicroseconds(
      timing, [&] { return internal::SolveOnce<P>(options, &x, &summary); },
      &record.num_timed_solves);
  record.status = proxnlp::ToString(summary.termination_type);
  record.converged =
      summary.termination_type == proxnlp::TerminationType::CONVERGENCE;
  record.message = summary.message;
  record.iterations = summary.num_iterations;
  record.x.assign(x.begin(), x.end());
  record.f = P::Objective(x.data());
  record.violation = MaxViolation<P>(x.data());
  return record;
}

// The solver hook of hs_runs.h: the benchmark options.
struct ProxnlpSolver {
  template <class P>
  static SolveRecord Run(const TimingOptions& timing) {
    return SolveWithProxnlp<P>(BenchmarkProxnlpOptions(), timing);
  }
};

}  // namespace proxnlp_hs

#endif  // PROXNLP_BENCHMARKS_HS_PROXNLP_DRIVER_H_
