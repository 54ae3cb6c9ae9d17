// Regression guard: a fixed subset of the Hock–Schittkowski problems of
// benchmarks/hs/, of every kind (unconstrained apart from inactive bounds,
// bounds only, equalities, inequalities, mixed, transcendental functions),
// solved by proxnlp with the benchmark's settings (EXACT Hessian, tolerances
// 1e-8). Each must converge, violate no constraint or bound by more than
// 1e-6, and reach f within 1e-6·max(1, |f_ref|) of f_ref = f(x*) at the
// book's published solution. The full comparison with IPOPT is the benchmark
// program benchmarks/hs/hs_runner (docs/benchmarks.md), not a test.
//
// Only the problems listed here are instantiated with proxnlp's second-order
// jets, so the file stays cheap to compile.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include "gtest/gtest.h"
#include "hs/hs_all.h"
#include "hs/proxnlp_driver.h"
#include "solve_expectations.h"

namespace proxnlp_hs {
namespace {

// The problem of AllProblems with TP number kNumber, or void.
template <int kNumber, class Tuple>
struct FindProblem;
template <int kNumber>
struct FindProblem<kNumber, std::tuple<>> {
  using type = void;
};
template <int kNumber, class P, class... Ps>
struct FindProblem<kNumber, std::tuple<P, Ps...>> {
  using type = std::conditional_t<
      P::kNumber == kNumber, P,
      typename FindProblem<kNumber, std::tuple<Ps...>>::type>;
};

// One proxnlp solve of P, with the benchmark's settings by default.
template <class P>
SolveRecord SolveOnce(
    const proxnlp::Solver::Options& options = BenchmarkProxnlpOptions()) {
  TimingOptions once;
  once.min_solves = once.max_solves = 1;
  return SolveWithProxnlp<P>(options, once);
}

constexpr double kMaxViolation = 1e-6;
constexpr double kObjectiveTolerance = 1e-6;

template <int kNumber>
void ExpectSolvedToReference() {
  using P = typename FindProblem<kNumber, AllProblems>::type;
  if constexpr (std::is_void_v<P>) {
    FAIL() << "TP " << kNumber << " is not in AllProblems (benchmarks/hs/)";
  } else {
    const std::vector<double> x_star = P::Solution();
    ASSERT_EQ(static_cast<int>(x_star.size()), P::kNumVariables)
        << "the subset holds problems with a published x* only";
    const double f_ref = P::Objective(x_star.data());
    const SolveRecord r = SolveOnce<P>();
    EXPECT_TRUE(r.converged)
        << r.status << " after " << r.iterations << " iterations";
    EXPECT_LE(r.violation, kMaxViolation);
    EXPECT_NEAR(r.f, f_ref,
                kObjectiveTolerance * std::max(1.0, std::abs(f_ref)))
        << "after " << r.iterations << " iterations";
  }
}

#define HS_SUBSET_TEST(number, kind) \
  TEST(HsSubset, Tp##number##_##kind) { ExpectSolvedToReference<number>(); }

// Only bounds, inactive at x*: Rosenbrock (TP 1), Wood (TP 38).
HS_SUBSET_TEST(1, BoundInactive)
HS_SUBSET_TEST(38, BoundsInactive)
// Active bounds only; TP 5 trigonometric, TP 110 logarithms in 10 variables.
HS_SUBSET_TEST(4, BoundsActive)
HS_SUBSET_TEST(5, BoundsTrigonometric)
HS_SUBSET_TEST(45, BoundsActive)
HS_SUBSET_TEST(110, BoundsLogarithmic)
// Equalities (TP 111 and 119 also with bounds); TP 7 logarithmic, TP 9
// trigonometric, TP 46/56/77 with sines, TP 81 and 111 exponential.
HS_SUBSET_TEST(6, Equality)
HS_SUBSET_TEST(7, EqualityLogarithmic)
HS_SUBSET_TEST(9, EqualityTrigonometric)
HS_SUBSET_TEST(46, EqualitiesTrigonometric)
HS_SUBSET_TEST(56, EqualitiesTrigonometric)
HS_SUBSET_TEST(77, EqualitiesTrigonometric)
HS_SUBSET_TEST(81, EqualitiesExponential)
HS_SUBSET_TEST(111, EqualitiesExponentialAndBounds)
HS_SUBSET_TEST(119, EqualitiesAndBounds)
// Inequalities (with or without bounds); TP 104 with fractional powers.
HS_SUBSET_TEST(12, Inequality)
HS_SUBSET_TEST(21, InequalityAndBounds)
HS_SUBSET_TEST(35, InequalityAndBounds)
HS_SUBSET_TEST(43, Inequalities)
HS_SUBSET_TEST(76, LinearInequalities)
HS_SUBSET_TEST(100, Inequalities)
HS_SUBSET_TEST(104, InequalitiesPowers)
HS_SUBSET_TEST(113, Inequalities)
// Equalities and inequalities (and bounds); TP 73 with a square root, TP 74
// and 109 with sines and cosines.
HS_SUBSET_TEST(14, Mixed)
HS_SUBSET_TEST(71, Mixed)
HS_SUBSET_TEST(73, Mixed)
HS_SUBSET_TEST(74, MixedTrigonometric)
// Rows with gradients up to 10⁴ at x₀ next to rows of 1: before the
// constraint scaling (Solver::Options::constraint_scaling_max_gradient) the
// inertia correction broke down on it.
HS_SUBSET_TEST(109, MixedBadlyScaled)

#undef HS_SUBSET_TEST

// A goal of the project (issue 3), not a measurement: HS71 with the
// benchmark's settings in at most 10 iterations, within two of IPOPT's 8.
TEST(HsSubset, Tp71InAtMostTenIterations) {
  using P = FindProblem<71, AllProblems>::type;
  const SolveRecord r = SolveOnce<P>();
  EXPECT_TRUE(r.converged) << r.status;
  EXPECT_LE(r.iterations, 10);
}

// A goal of issue 22 (no problem over 5× IPOPT's iterations): TP 106, a
// linear objective under linear rows of gradient 0.0025 and bilinear rows
// of 10⁴, in at most 75 iterations (IPOPT: 15). At μ = 10⁻⁶ its active-set
// rounds need a new factorisation where GMRES with the step's fails;
// without it the steps crossed the inequalities they had dropped and the
// solve took 276 iterations (docs/algorithm.md, "Active-set rounds").
TEST(HsSubset, Tp106WithinFiveTimesIpoptsIterations) {
  ExpectSolvedToReference<106>();
  using P = FindProblem<106, AllProblems>::type;
  const SolveRecord r = SolveOnce<P>();
  EXPECT_TRUE(r.converged) << r.status;
  EXPECT_LE(r.iterations, 5 * 15);
}

// TP 116 (a linear objective, 15 inequalities, bounds): at μ = 3·10⁻⁶ its
// full steps decrease the merit by twice what the Newton model predicts
// (the merit is linear along them) while the regularization floor alone
// sets their length; dropping the floor after such a step
// (Solver::Options::Expert::regularization_floor_drop_ratio) saves the
// iterations that only decaying it ÷10 per step spent (measured: 489 → 194
// with the default options, 537 → 241 with
// max_num_stalled_inner_iterations = 0).
// It ends at f = 97.5910 against f(x*) = 97.5884, a KKT point within the
// benchmark's 1e-4 of f* (IPOPT's 97.5875 too), not within this file's
// 1e-6.
TEST(HsSubset, Tp116DroppingTheFloorAfterANearlyLinearStepSavesIterations) {
  using P = FindProblem<116, AllProblems>::type;
  const SolveRecord with_drop = SolveOnce<P>();
  const std::vector<double> x_star = P::Solution();
  const double f_ref = P::Objective(x_star.data());
  EXPECT_LE(with_drop.violation, kMaxViolation);
  EXPECT_NEAR(with_drop.f, f_ref, 1e-4 * std::abs(f_ref));
  proxnlp::Solver::Options options = BenchmarkProxnlpOptions();
  options.expert.regularization_floor_drop_ratio =
      std::numeric_limits<double>::infinity();
  const SolveRecord without_drop = SolveOnce<P>(options);
  EXPECT_TRUE(with_drop.converged) << with_drop.status;
  EXPECT_LT(with_drop.iterations, without_drop.iterations);
}

// TP 2 (Rosenbrock with the bound x₂ ≥ 1.5, active at the solution the
// book's x*, f* = 0.050426): its full steps cross the bound, and the
// nonmonotone test let the projected iterates rise and fall for many
// iterations. With only hard bounds the search turns monotone after the
// first rise of the merit (docs/algorithm.md, "The line search"), so the
// merit rises at most once.
TEST(HsSubset, Tp2OnItsBoundWithTheMeritRisingAtMostOnce) {
  using P = FindProblem<2, AllProblems>::type;
  proxnlp::testing::Recorder recorder;
  proxnlp::Solver::Options options = BenchmarkProxnlpOptions();
  options.callbacks = {&recorder};
  const SolveRecord r = SolveOnce<P>(options);
  EXPECT_TRUE(r.converged) << r.status;
  EXPECT_LE(r.violation, kMaxViolation);
  const std::vector<double> x_star = P::Solution();
  EXPECT_NEAR(r.f, P::Objective(x_star.data()), kObjectiveTolerance);
  int num_rises = 0;
  for (size_t k = 1; k < recorder.rows.size(); ++k) {
    num_rises += recorder.rows[k].merit > recorder.rows[k - 1].merit;
  }
  EXPECT_LE(num_rises, 1) << r.iterations << " iterations";
}

}  // namespace
}  // namespace proxnlp_hs
