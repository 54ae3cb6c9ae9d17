// Tests of the subproblem stall test: a stationarity measure that stops
// falling just above ω for the given number of iterations is a stall; one
// that keeps falling, or hovers far above ω, is not.

#include "subproblem_stall.h"

#include "gtest/gtest.h"

namespace proxnlp::internal {
namespace {

constexpr double kOmega = 1e-3;

TEST(SubproblemStallTest, DisabledByZero) {
  SubproblemStall stall(0);
  for (int k = 0; k < 100; ++k) EXPECT_FALSE(stall.Update(1.5 * kOmega, kOmega));
}

TEST(SubproblemStallTest, HoveringJustAboveOmegaIsAStall) {
  SubproblemStall stall(10);
  // The first value sets the best; ten more that do not halve it stall.
  EXPECT_FALSE(stall.Update(1.4 * kOmega, kOmega));
  for (int k = 1; k < 10; ++k) {
    EXPECT_FALSE(stall.Update(1.39 * kOmega, kOmega)) << k;
  }
  EXPECT_TRUE(stall.Update(1.38 * kOmega, kOmega));
}

TEST(SubproblemStallTest, AHalvingMeasureIsNot) {
  SubproblemStall stall(3);
  double g = 1.9 * kOmega;
  for (int k = 0; k < 30; ++k, g *= 0.4) {
    EXPECT_FALSE(stall.Update(g, kOmega)) << k;
  }
}

TEST(SubproblemStallTest, SlowProgressCountsAsNone) {
  // Falling by a fifth each time is not halving: after three such
  // iterations past the best, a stall.
  SubproblemStall stall(3);
  double g = 1.9 * kOmega;
  EXPECT_FALSE(stall.Update(g, kOmega));
  for (int k = 1; k < 3; ++k) {
    g *= 0.8;
    EXPECT_FALSE(stall.Update(g, kOmega)) << k;
  }
  EXPECT_TRUE(stall.Update(0.8 * g, kOmega));
}

TEST(SubproblemStallTest, HoveringFarAboveOmegaIsNot) {
  SubproblemStall stall(3);
  for (int k = 0; k < 30; ++k) EXPECT_FALSE(stall.Update(10.0 * kOmega, kOmega));
}

TEST(SubproblemStallTest, ResetForgetsTheBest) {
  SubproblemStall stall(2);
  EXPECT_FALSE(stall.Update(1.0 * kOmega, kOmega));
  EXPECT_FALSE(stall.Update(1.0 * kOmega, kOmega));
  stall.Reset();
  EXPECT_FALSE(stall.Update(1.0 * kOmega, kOmega));
  EXPECT_FALSE(stall.Update(1.0 * kOmega, kOmega));
  EXPECT_TRUE(stall.Update(1.0 * kOmega, kOmega));
}

}  // namespace
}  // namespace proxnlp::internal
