// Unit tests of InfeasibilityDetector: when a stalled, first-order
// stationary violation at the penalty floor counts as local infeasibility.

#include "infeasibility_detector.h"

#include <limits>
#include <vector>

#include "Eigen/Core"
#include "Eigen/SparseCore"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace proxnlp::internal {
namespace {

using ::testing::HasSubstr;
using Sparse = Eigen::SparseMatrix<double>;

constexpr double kMuMin = 1e-9;

InfeasibilityDetectorOptions Options() {
  InfeasibilityDetectorOptions options;
  options.primal_tolerance = 1e-6;
  options.mu_min = kMuMin;
  options.num_stalled_iterations = 3;
  options.stall_ratio = 1e-3;
  options.relative_stationarity_tolerance = 1e-3;
  return options;
}

// Two rows on one variable, J = [a; a]. With Π_N(c) = (v, −v) the
// violation's gradient Jᵀ Π_N(c) is 0 (two contradictory constraints pulling
// both ways); with (v, v) it is 2 a v (relative stationarity 1).
Sparse Jacobian(double a) {
  Sparse j(2, 1);
  j.insert(0, 0) = a;
  j.insert(1, 0) = a;
  j.makeCompressed();
  return j;
}

Eigen::VectorXd Normal(double first, double second) {
  Eigen::VectorXd normal(2);
  normal << first, second;
  return normal;
}

// Feeds `n` identical updates and returns the index (from 1) of the first
// that detected infeasibility, 0 if none did.
int FirstDetection(InfeasibilityDetector* detector, int n, double mu,
                   double violation, const Sparse& jacobian,
                   const Eigen::VectorXd& normal) {
  for (int i = 1; i <= n; ++i) {
    if (detector->Update(mu, violation, jacobian, normal)) return i;
  }
  return 0;
}

TEST(InfeasibilityDetector, StalledStationaryViolationAtTheFloorIsDetected) {
  InfeasibilityDetector detector(Options());
  // The first 3 updates fill the window; the 4th compares with the oldest.
  EXPECT_EQ(FirstDetection(&detector, 10, kMuMin, 0.5, Jacobian(1.0),
                           Normal(0.5, -0.5)),
            4);
  EXPECT_THAT(detector.message(), HasSubstr("not feasible"));
  EXPECT_THAT(detector.message(), HasSubstr("5.000000e-01"));
}

TEST(InfeasibilityDetector, NothingIsDetectedAboveTheFloor) {
  InfeasibilityDetector detector(Options());
  EXPECT_EQ(FirstDetection(&detector, 20, 1e-8, 0.5, Jacobian(1.0),
                           Normal(0.5, -0.5)),
            0);
}

TEST(InfeasibilityDetector, FeasiblePointsAreNeverInfeasible) {
  InfeasibilityDetector detector(Options());
  EXPECT_EQ(FirstDetection(&detector, 20, kMuMin, 1e-7, Jacobian(1.0),
                           Normal(1e-7, -1e-7)),
            0);
}

// Stalled and stationary, but within kInfeasibleToleranceFactor of the
// tolerance: a nearly feasible point (1.5e-6 against 1e-6), not an
// infeasible problem. From the factor on it is infeasible.
TEST(InfeasibilityDetector, ViolationsNearTheToleranceAreNotInfeasible) {
  const double factor = InfeasibilityDetector::kInfeasibleToleranceFactor;
  ASSERT_GE(factor, 10.0);
  for (double violation : {1.5e-6, 0.99 * factor * 1e-6}) {
    InfeasibilityDetector detector(Options());
    EXPECT_FALSE(detector.ClearlyInfeasible(violation)) << violation;
    EXPECT_EQ(FirstDetection(&detector, 20, kMuMin, violation, Jacobian(1.0),
                             Normal(violation, -violation)),
              0)
        << violation;
  }
  InfeasibilityDetector detector(Options());
  const double clear = factor * 1e-6;
  EXPECT_TRUE(detector.ClearlyInfeasible(clear));
  EXPECT_EQ(FirstDetection(&detector, 20, kMuMin, clear, Jacobian(1.0),
                           Normal(clear, -clear)),
            4);
}

TEST(InfeasibilityDetector, DecreasingViolationIsNotStalled) {
  InfeasibilityDetector detector(Options());
  double violation = 1.0;
  for (int i = 0; i < 20; ++i, violation *= 0.99) {
    EXPECT_FALSE(detector.Update(kMuMin, violation, Jacobian(1.0),
                                 Normal(violation, -violation)))
        << i;
  }
}

TEST(InfeasibilityDetector, NonStationaryViolationIsNotInfeasible) {
  // Stalled, but the violation could still decrease along −Jᵀ Π_N(c).
  InfeasibilityDetector detector(Options());
  EXPECT_EQ(FirstDetection(&detector, 20, kMuMin, 0.5, Jacobian(1.0),
                           Normal(0.5, 0.5)),
            0);
}

TEST(InfeasibilityDetector, AGradientTheBoxBlocksIsStationary) {
  // The same stalled violation, with the components of JᵀΠ_N(c) that a box
  // blocks left out by the caller (iterates held in the box): nothing is
  // left to decrease it along, so it is infeasible.
  InfeasibilityDetector detector(Options());
  const Sparse j = Jacobian(1.0);
  const Eigen::VectorXd normal = Normal(0.5, 0.5);
  const Eigen::VectorXd blocked = Eigen::VectorXd::Zero(j.cols());
  int detected = 0;
  for (int i = 1; i <= 20 && detected == 0; ++i) {
    if (detector.Update(kMuMin, 0.5, j, normal, blocked)) detected = i;
  }
  EXPECT_EQ(detected, 4);
}

TEST(InfeasibilityDetector, LeavingTheFloorRestartsTheCount) {
  InfeasibilityDetector detector(Options());
  const Sparse j = Jacobian(1.0);
  const Eigen::VectorXd normal = Normal(0.5, -0.5);
  EXPECT_EQ(FirstDetection(&detector, 3, kMuMin, 0.5, j, normal), 0);
  EXPECT_FALSE(detector.Update(1e-3, 0.5, j, normal));
  EXPECT_EQ(FirstDetection(&detector, 3, kMuMin, 0.5, j, normal), 0);
  EXPECT_TRUE(detector.Update(kMuMin, 0.5, j, normal));
}

TEST(InfeasibilityDetector, RelativeStationarityIsScaleInvariant) {
  // Nearly stationary: Jᵀ Π_N(c) = a(v − v(1 − 2e-4)) = 2e-4 a v, relative
  // 1e-4 whatever the scales of J and c.
  for (double a : {1e-6, 1.0, 1e6}) {
    for (double v : {1e-3, 1.0, 1e3}) {
      InfeasibilityDetector detector(Options());
      EXPECT_EQ(FirstDetection(&detector, 10, kMuMin, v, Jacobian(a),
                               Normal(v, -v * (1.0 - 2e-4))),
                4)
          << a << " " << v;
    }
  }
}

TEST(InfeasibilityDetector, NonFiniteViolationIsNotJudged) {
  InfeasibilityDetector detector(Options());
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(FirstDetection(&detector, 10, kMuMin, inf, Jacobian(1.0),
                           Normal(inf, -inf)),
            0);
}

}  // namespace
}  // namespace proxnlp::internal
