// Tests of the safeguarded polynomial interpolation used by the backtracking
// line search: each interpolant must be exact on the polynomial it models, with
// each trial value paired with its own step length, and the safeguard must keep
// the next step inside its contraction interval.

#include "line_search_interpolation.h"

#include <cmath>
#include <limits>

#include "gtest/gtest.h"

namespace proxnlp::internal {
namespace {

constexpr double kTolerance = 1e-12;

// φ(α) = phi0 + dphi0 α + b α² + k α³.
struct Cubic {
  double phi0, dphi0, b, k;
  double operator()(double alpha) const {
    return phi0 + alpha * (dphi0 + alpha * (b + alpha * k));
  }
  double Derivative(double alpha) const {
    return dphi0 + alpha * (2.0 * b + 3.0 * k * alpha);
  }
  double SecondDerivative(double alpha) const {
    return 2.0 * b + 6.0 * k * alpha;
  }
};

TEST(QuadraticInterpolation, RecoversTheMinimiserOfAQuadratic) {
  // φ(α) = 3 − 2α + 5α², minimised at α = 0.2.
  const Cubic phi{3.0, -2.0, 5.0, 0.0};
  for (double alpha : {1.0, 0.7, 0.05, 3.0}) {
    EXPECT_NEAR(QuadraticInterpolationMinimizer(phi(0.0), phi.dphi0, alpha,
                                                phi(alpha)),
                0.2, kTolerance)
        << "alpha = " << alpha;
  }
  // φ(α) = 1 − 0.5α + 0.125α², minimised at α = 2 (beyond the trial step).
  const Cubic wide{1.0, -0.5, 0.125, 0.0};
  EXPECT_NEAR(QuadraticInterpolationMinimizer(wide(0.0), wide.dphi0, 0.5,
                                              wide(0.5)),
              2.0, kTolerance);
}

TEST(QuadraticInterpolation, NoMinimiserWhenNotConvex) {
  // Linear and concave φ: the quadratic through the data has no minimiser.
  const Cubic linear{1.0, -1.0, 0.0, 0.0};
  EXPECT_LT(QuadraticInterpolationMinimizer(linear(0.0), linear.dphi0, 1.0,
                                            linear(1.0)),
            0.0);
  const Cubic concave{1.0, -1.0, -2.0, 0.0};
  EXPECT_LT(QuadraticInterpolationMinimizer(concave(0.0), concave.dphi0, 0.5,
                                            concave(0.5)),
            0.0);
}

// The local minimiser of a cubic, from c'(α) = 0 with c''(α) > 0.
double ExpectedCubicMinimizer(const Cubic& phi) {
  return (-phi.b + std::sqrt(phi.b * phi.b - 3.0 * phi.k * phi.dphi0)) /
         (3.0 * phi.k);
}

TEST(CubicInterpolation, RecoversTheMinimiserOfACubicInEitherOrder) {
  const Cubic cubics[] = {
      {1.0, -1.0, -2.0, 3.0},   // b < 0, k > 0: α* = (2 + √13) / 9
      {2.0, -3.0, 1.0, 0.5},    // b > 0, k > 0: α* = 3 / (1 + √5.5)
      {1.0, -1.0, 2.0, -1.0},   // b > 0, k < 0: α* = 1/3
      {0.5, -4.0, 0.3, 20.0},   // steep: α* well inside (0, 1)
  };
  const double expected[] = {(2.0 + std::sqrt(13.0)) / 9.0,
                             3.0 / (1.0 + std::sqrt(5.5)), 1.0 / 3.0,
                             ExpectedCubicMinimizer(cubics[3])};
  for (int i = 0; i < 4; ++i) {
    const Cubic& phi = cubics[i];
    // The closed forms above are what the test is about; check them too.
    ASSERT_NEAR(phi.Derivative(expected[i]), 0.0, 1e-12) << "cubic " << i;
    ASSERT_GT(phi.SecondDerivative(expected[i]), 0.0) << "cubic " << i;
    for (const auto& [a, b] : {std::pair{1.0, 0.4}, std::pair{0.4, 1.0},
                               std::pair{0.9, 0.25}, std::pair{0.1, 2.0}}) {
      EXPECT_NEAR(CubicInterpolationMinimizer(phi(0.0), phi.dphi0, a, phi(a),
                                              b, phi(b)),
                  expected[i], kTolerance)
          << "cubic " << i << ", older α = " << a << ", newer α = " << b;
    }
  }
}

TEST(CubicInterpolation, PairsEachValueWithItsOwnStep) {
  // Swapping the two values (but not the steps) describes a different cubic;
  // an implementation that pairs the wrong rows returns the same answer for
  // both calls.
  const Cubic phi{1.0, -1.0, -2.0, 3.0};
  const double right =
      CubicInterpolationMinimizer(phi(0.0), phi.dphi0, 1.0, phi(1.0), 0.4,
                                  phi(0.4));
  const double swapped =
      CubicInterpolationMinimizer(phi(0.0), phi.dphi0, 1.0, phi(0.4), 0.4,
                                  phi(1.0));
  EXPECT_NEAR(right, (2.0 + std::sqrt(13.0)) / 9.0, kTolerance);
  EXPECT_GT(std::abs(right - swapped), 1e-3);
}

TEST(CubicInterpolation, QuadraticDataGivesTheQuadraticMinimiser) {
  const Cubic phi{3.0, -2.0, 5.0, 0.0};
  EXPECT_NEAR(CubicInterpolationMinimizer(phi(0.0), phi.dphi0, 1.0, phi(1.0),
                                          0.5, phi(0.5)),
              0.2, 1e-10);
}

TEST(CubicInterpolation, NoMinimiser) {
  // φ(α) = 1 − α − α³ decreases everywhere.
  const Cubic decreasing{1.0, -1.0, 0.0, -1.0};
  EXPECT_LT(CubicInterpolationMinimizer(decreasing(0.0), decreasing.dphi0, 1.0,
                                        decreasing(1.0), 0.5,
                                        decreasing(0.5)),
            0.0);
  // Two equal steps do not determine a cubic.
  EXPECT_LT(CubicInterpolationMinimizer(1.0, -1.0, 0.5, 0.9, 0.5, 0.9), 0.0);
}

TEST(SafeguardedStep, ClampsToTheContractionInterval) {
  // alpha = 0.8: the interval is [0.08, 0.4].
  EXPECT_DOUBLE_EQ(SafeguardedStep(0.25, 0.8, 0.1, 0.5), 0.25);
  EXPECT_DOUBLE_EQ(SafeguardedStep(0.01, 0.8, 0.1, 0.5), 0.1 * 0.8);
  EXPECT_DOUBLE_EQ(SafeguardedStep(0.7, 0.8, 0.1, 0.5), 0.5 * 0.8);
  EXPECT_DOUBLE_EQ(SafeguardedStep(5.0, 0.8, 0.1, 0.5), 0.5 * 0.8);
  // No minimiser (negative), or a non-finite one: the smallest step.
  EXPECT_DOUBLE_EQ(SafeguardedStep(-1.0, 0.8, 0.1, 0.5), 0.1 * 0.8);
  EXPECT_DOUBLE_EQ(
      SafeguardedStep(std::numeric_limits<double>::quiet_NaN(), 0.8, 0.1, 0.5),
      0.1 * 0.8);
  EXPECT_DOUBLE_EQ(
      SafeguardedStep(std::numeric_limits<double>::infinity(), 0.8, 0.1, 0.5),
      0.1 * 0.8);
  // The bounds themselves are allowed.
  EXPECT_DOUBLE_EQ(SafeguardedStep(0.4, 0.8, 0.1, 0.5), 0.4);
}

TEST(SafeguardedStep, InterpolatedStepOfAQuadraticIsKeptWhenInside) {
  // A full step α = 1 on φ(α) = 3 − 2α + 5α² fails (φ(1) = 6 > φ(0)); the
  // interpolated 0.2 is inside [0.1, 0.5] and is taken as is.
  const Cubic phi{3.0, -2.0, 5.0, 0.0};
  const double next = SafeguardedStep(
      QuadraticInterpolationMinimizer(phi(0.0), phi.dphi0, 1.0, phi(1.0)), 1.0,
      0.1, 0.5);
  EXPECT_NEAR(next, 0.2, kTolerance);
}

}  // namespace
}  // namespace proxnlp::internal
