// Tests of the watchdog of unconstrained nonmonotone steps: a rise is kept
// when the merit falls below its value before the rise within the watched
// steps, and otherwise the watchdog asks for a return to the saved point.

#include "merit_watchdog.h"

#include "gtest/gtest.h"

namespace proxnlp::internal {
namespace {

using Vector = Eigen::VectorXd;
using Verdict = MeritWatchdog::Verdict;

TEST(MeritWatchdogTest, DisabledByZero) {
  MeritWatchdog watchdog(0, 2, 0);
  EXPECT_FALSE(watchdog.enabled());
  watchdog.Watch(Vector::Ones(2), Vector(), 1.0);
  EXPECT_FALSE(watchdog.watching());
  EXPECT_EQ(watchdog.Check(5.0), Verdict::kIdle);
}

TEST(MeritWatchdogTest, ARiseUndoneWithinTheWatchedStepsIsKept) {
  MeritWatchdog watchdog(2, 2, 0);
  watchdog.Watch(Vector::Constant(2, 3.0), Vector(), 10.0);
  EXPECT_EQ(watchdog.Check(15.0), Verdict::kWatching);  // the raised iterate
  EXPECT_EQ(watchdog.Check(12.0), Verdict::kWatching);  // one step later
  EXPECT_EQ(watchdog.Check(9.0), Verdict::kKept);       // the second step
  EXPECT_FALSE(watchdog.watching());
  EXPECT_EQ(watchdog.Check(20.0), Verdict::kIdle);
}

TEST(MeritWatchdogTest, ARiseNotUndoneReturnsToTheSavedPoint) {
  MeritWatchdog watchdog(2, 2, 1);
  const Vector x = (Vector(2) << 1.0, -2.0).finished();
  const Vector lambda = (Vector(1) << 0.5).finished();
  watchdog.Watch(x, lambda, 10.0);
  EXPECT_EQ(watchdog.Check(15.0), Verdict::kWatching);
  EXPECT_EQ(watchdog.Check(10.0), Verdict::kWatching);  // equal is not below
  EXPECT_EQ(watchdog.Check(11.0), Verdict::kReturn);
  EXPECT_FALSE(watchdog.watching());
  EXPECT_EQ(watchdog.saved_x(), x);
  EXPECT_EQ(watchdog.saved_lambda(), lambda);
}

TEST(MeritWatchdogTest, ARiseWhileWatchingKeepsTheFirstSavedPoint) {
  MeritWatchdog watchdog(1, 1, 0);
  watchdog.Watch(Vector::Constant(1, 1.0), Vector(), 10.0);
  EXPECT_EQ(watchdog.Check(15.0), Verdict::kWatching);
  // The watched step rose again: the point before the first rise stays.
  watchdog.Watch(Vector::Constant(1, 2.0), Vector(), 15.0);
  EXPECT_EQ(watchdog.Check(12.0), Verdict::kReturn);
  EXPECT_EQ(watchdog.saved_x()[0], 1.0);
}

TEST(MeritWatchdogTest, ANewRiseAfterAVerdictIsWatchedAgain) {
  MeritWatchdog watchdog(1, 1, 0);
  watchdog.Watch(Vector::Constant(1, 1.0), Vector(), 10.0);
  EXPECT_EQ(watchdog.Check(11.0), Verdict::kWatching);
  EXPECT_EQ(watchdog.Check(8.0), Verdict::kKept);
  watchdog.Watch(Vector::Constant(1, 4.0), Vector(), 8.0);
  EXPECT_TRUE(watchdog.watching());
  EXPECT_EQ(watchdog.Check(9.0), Verdict::kWatching);
  EXPECT_EQ(watchdog.Check(9.0), Verdict::kReturn);
  EXPECT_EQ(watchdog.saved_x()[0], 4.0);
}

// A new subproblem changes the merit: the watch ends with no verdict, and
// the next rise is watched from its own point.
TEST(MeritWatchdogTest, ACancelledWatchGivesNoVerdict) {
  MeritWatchdog watchdog(1, 1, 0);
  watchdog.Watch(Vector::Constant(1, 1.0), Vector(), 10.0);
  watchdog.Cancel();
  EXPECT_FALSE(watchdog.watching());
  EXPECT_EQ(watchdog.Check(20.0), Verdict::kIdle);
  watchdog.Watch(Vector::Constant(1, 3.0), Vector(), 20.0);
  EXPECT_EQ(watchdog.Check(25.0), Verdict::kWatching);
  EXPECT_EQ(watchdog.Check(25.0), Verdict::kReturn);
  EXPECT_EQ(watchdog.saved_x()[0], 3.0);
}

}  // namespace
}  // namespace proxnlp::internal
