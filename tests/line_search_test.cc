#include "line_search.h"

#include <cmath>
#include <limits>
#include <vector>

#include "gtest/gtest.h"

namespace proxnlp::internal {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

TEST(ArmijoBacktracking, TakesTheFullStepOnAWellScaledQuadratic) {
  // φ(α) = (α − 1)², minimum at the full step.
  int calls = 0;
  const LineSearchResult result = ArmijoBacktracking(
      LineSearchOptions(), 1.0, -2.0, -kInfinity, [&](double alpha) {
        ++calls;
        return (alpha - 1.0) * (alpha - 1.0);
      });
  EXPECT_EQ(result.step_size, 1.0);
  EXPECT_EQ(result.num_evaluations, 1);
  EXPECT_EQ(calls, 1);
}

TEST(ArmijoBacktracking, BacktracksToAStepThatSatisfiesArmijo) {
  // φ(α) = (10α − 1)², minimum at α = 0.1; the full step increases φ.
  LineSearchOptions options;
  std::vector<double> trials;
  auto phi = [&](double alpha) {
    trials.push_back(alpha);
    return (10.0 * alpha - 1.0) * (10.0 * alpha - 1.0);
  };
  const LineSearchResult result =
      ArmijoBacktracking(options, 1.0, -20.0, -kInfinity, phi);
  ASSERT_GT(result.step_size, 0.0);
  EXPECT_EQ(result.step_size, trials.back());
  EXPECT_LE(phi(result.step_size),
            1.0 + options.armijo_c1 * result.step_size * -20.0);
  // The quadratic fit through φ(0), φ'(0), φ(1) is φ itself: one backtrack
  // lands on the minimiser, clamped to at least 0.1 of the previous step.
  EXPECT_EQ(result.num_evaluations, 2);
  EXPECT_NEAR(result.step_size, 0.1, 1e-15);
}

TEST(ArmijoBacktracking, NeverAcceptsATrialThatCannotBeEvaluated) {
  std::vector<double> trials;
  const LineSearchResult result = ArmijoBacktracking(
      LineSearchOptions(), 0.0, -1.0, -kInfinity, [&](double alpha) {
        trials.push_back(alpha);
        return alpha > 0.3 ? kInfinity : -alpha;
      });
  EXPECT_LE(result.step_size, 0.3);
  EXPECT_GT(result.step_size, 0.0);
  for (size_t i = 0; i + 1 < trials.size(); ++i) EXPECT_GT(trials[i], 0.3);
}

TEST(ArmijoBacktracking, FailsWhenNoTrialCanBeEvaluated) {
  const LineSearchResult result =
      ArmijoBacktracking(LineSearchOptions(), 0.0, -1.0, -kInfinity,
                         [](double) { return kInfinity; });
  EXPECT_EQ(result.step_size, 0.0);
  EXPECT_GT(result.num_evaluations, 10);
}

TEST(ArmijoBacktracking, AcceptsADecreaseBelowTheRoundingOfTheMerit) {
  // Near a solution φ(0) = 1e3 and the predicted decrease (1e-16) is far
  // below the rounding of φ; a value a few ulps higher is accepted.
  const double phi0 = 1e3;
  const double above =
      phi0 + 4.0 * std::numeric_limits<double>::epsilon() * phi0;
  const LineSearchResult result =
      ArmijoBacktracking(LineSearchOptions(), phi0, -1e-16, -kInfinity,
                         [&](double) { return above; });
  EXPECT_EQ(result.step_size, 1.0);
  // Beyond the slack the step is rejected.
  const double far_above = phi0 * (1.0 + 1e-12);
  const LineSearchResult rejected = ArmijoBacktracking(
      LineSearchOptions(), phi0, -1e-16, -kInfinity,
      [&](double alpha) { return alpha == 1.0 ? far_above : phi0; });
  EXPECT_LT(rejected.step_size, 1.0);
}

TEST(ArmijoBacktracking, HalvesWhenTheModelPointsBelowTheSafeguard) {
  // φ decreases until a kink at α = 0.7, then jumps (a constraint that
  // becomes active inside the step). The quadratic fit through φ(1) puts the
  // minimiser near 0: the step is halved rather than clamped to 0.1.
  auto phi = [](double alpha) { return alpha <= 0.7 ? -alpha : 1e3; };
  const LineSearchResult result =
      ArmijoBacktracking(LineSearchOptions(), 0.0, -1.0, -kInfinity, phi);
  EXPECT_EQ(result.step_size, 0.5);
  EXPECT_EQ(result.num_evaluations, 2);
}

TEST(ArmijoBacktracking, NonmonotoneReferenceLetsAFullStepIncreaseTheMerit) {
  // The full step raises φ from 1 to 1.5: rejected by the monotone test,
  // accepted against a reference of 2 (a merit of a recent iteration).
  auto phi = [](double alpha) { return 1.0 + 0.5 * alpha; };
  EXPECT_LT(ArmijoBacktracking(LineSearchOptions(), 1.0, -1.0, -kInfinity, phi)
                .step_size,
            1.0);
  EXPECT_EQ(
      ArmijoBacktracking(LineSearchOptions(), 1.0, -1.0, 2.0, phi).step_size,
      1.0);
  // A reference below φ(0) changes nothing.
  EXPECT_LT(
      ArmijoBacktracking(LineSearchOptions(), 1.0, -1.0, 0.5, phi).step_size,
      1.0);
}

TEST(ArmijoBacktracking, RetriesTheFullStepOnTheBentPath) {
  // The straight path φ(α) = (10α − 1)² fails at α = 1; the bent one,
  // (α − 1)², has the same φ(0) and φ'(0) and passes there.
  bool bent = false;
  int bends = 0;
  std::vector<double> trials;
  const LineSearchResult result = ArmijoBacktracking(
      LineSearchOptions(), 1.0, -20.0, -kInfinity,
      [&](double alpha) {
        trials.push_back(alpha);
        return bent ? 1.0 - 20.0 * alpha + 19.0 * alpha * alpha
                    : (10.0 * alpha - 1.0) * (10.0 * alpha - 1.0);
      },
      [&] {
        ++bends;
        bent = true;
        return true;
      });
  EXPECT_EQ(result.step_size, 1.0);
  EXPECT_EQ(result.num_evaluations, 2);
  EXPECT_EQ(bends, 1);
  EXPECT_EQ(trials, (std::vector<double>{1.0, 1.0}));
}

// φ(α) on a path bent `bends` times: φ(0) = 1 and φ'(0) = −20 on every
// path; φ(1) = 81, 9, 1 for 0, 1, 2 bends and −1 from three on.
double BentPath(int bends, double alpha) {
  const double full = bends == 0 ? 81.0 : bends == 1 ? 9.0 : bends == 2 ? 1.0
                                                                        : -1.0;
  // The quadratic through φ(0), φ'(0) and φ(1).
  return 1.0 - 20.0 * alpha + (full + 19.0) * alpha * alpha;
}

TEST(ArmijoBacktracking, BendsAgainWhileEachBendLowersTheFullStep) {
  // φ(1) falls with each bend and passes after three; max_bends = 2 stops
  // at the second and backtracks along it, max_bends = 3 takes α = 1.
  for (int max_bends : {1, 2, 3}) {
    LineSearchOptions options;
    options.max_bends = max_bends;
    int bends = 0;
    std::vector<double> trials;
    const LineSearchResult result = ArmijoBacktracking(
        options, 1.0, -20.0, -kInfinity,
        [&](double alpha) {
          trials.push_back(alpha);
          return BentPath(bends, alpha);
        },
        [&] {
          ++bends;
          return true;
        });
    EXPECT_EQ(bends, max_bends);
    ASSERT_GE(trials.size(), static_cast<size_t>(max_bends + 1));
    for (int i = 0; i <= max_bends; ++i) EXPECT_EQ(trials[i], 1.0);
    if (max_bends == 3) {
      EXPECT_EQ(result.step_size, 1.0);
      EXPECT_EQ(result.num_evaluations, 4);
    } else {
      EXPECT_LT(result.step_size, 1.0);
      EXPECT_GT(result.step_size, 0.0);
    }
  }
}

TEST(ArmijoBacktracking, StopsBendingWhenABendDoesNotLowerTheFullStep) {
  // The second path is worse at α = 1 than the first: no third bend.
  LineSearchOptions options;
  options.max_bends = 4;
  int bends = 0;
  const LineSearchResult result = ArmijoBacktracking(
      options, 1.0, -20.0, -kInfinity,
      [&](double alpha) { return BentPath(bends == 2 ? 0 : bends, alpha); },
      [&] {
        ++bends;
        return true;
      });
  EXPECT_EQ(bends, 2);
  EXPECT_LT(result.step_size, 1.0);
}

TEST(ArmijoBacktracking, BacktracksAsBeforeWhenTheBendIsDeclined) {
  // A bend that declines leaves the straight search as it was: the same
  // trials as without one, and it is asked once.
  auto phi = [](double alpha) {
    return (10.0 * alpha - 1.0) * (10.0 * alpha - 1.0);
  };
  std::vector<double> plain, declined;
  const LineSearchResult without =
      ArmijoBacktracking(LineSearchOptions(), 1.0, -20.0, -kInfinity,
                         [&](double alpha) {
                           plain.push_back(alpha);
                           return phi(alpha);
                         });
  int bends = 0;
  const LineSearchResult with = ArmijoBacktracking(
      LineSearchOptions(), 1.0, -20.0, -kInfinity,
      [&](double alpha) {
        declined.push_back(alpha);
        return phi(alpha);
      },
      [&] {
        ++bends;
        return false;
      });
  EXPECT_EQ(bends, 1);
  EXPECT_EQ(plain, declined);
  EXPECT_EQ(with.step_size, without.step_size);
  EXPECT_LT(with.step_size, 1.0);
}

}  // namespace
}  // namespace proxnlp::internal
