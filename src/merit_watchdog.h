// The watchdog of the nonmonotone search (after Chamberlain, Powell,
// Lemaréchal and Pedersen, 1982), for rises from an iterate at which no
// constraint row is active (always, on a problem without rows). There the
// merit is the cost, and no curved constraint explains a rise: a full step
// that raised it is kept only while the iterations after it bring the merit
// below its value before that step. If they do not within a few iterations,
// the solve returns to that point, and the rest of the subproblem uses the
// monotone test, as ceres::Solve's line search does. A far start (a pose
// graph whose rotations are all wrong) gets the long steps that cross the
// bad region; a rise into a region where steps are cut (a robust-loss bundle
// adjustment) costs the watched iterations only (docs/algorithm.md, "The
// line search").

#ifndef PROXNLP_SRC_MERIT_WATCHDOG_H_
#define PROXNLP_SRC_MERIT_WATCHDOG_H_

#include "Eigen/Core"

namespace proxnlp::internal {

class MeritWatchdog {
 public:
  using Vector = Eigen::VectorXd;

  // What Check found at the new iterate.
  enum class Verdict {
    // No rise is being watched.
    kIdle,
    // A rise is watched and has iterations left.
    kWatching,
    // The merit fell below its value before the rise: the rise is kept.
    kKept,
    // The watched iterations are spent without that: return to saved_x().
    kReturn,
  };

  // max_watched_steps: the steps after the rise that may bring the merit
  // below its value before it. 0 disables the watchdog. The saved point
  // gets its sizes (ambient x, λ) here, so that a watch allocates nothing.
  MeritWatchdog(int max_watched_steps, int num_ambient, int num_constraints)
      : max_watched_steps_(max_watched_steps) {
    if (enabled()) {
      saved_x_.resize(num_ambient);
      saved_lambda_.resize(num_constraints);
    }
  }

  bool enabled() const { return max_watched_steps_ > 0; }
  bool watching() const { return remaining_ > 0; }

  // The step from (x, λ), whose merit was `merit`, raised the merit: the
  // watch starts (a rise while one is watched does not restart it).
  void Watch(const Vector& x, const Vector& lambda, double merit);

  // At each new iterate (the raised one first), with its merit. After
  // kReturn the watchdog is idle
  // and saved_x(), saved_lambda() hold the point to return to.
  Verdict Check(double merit);

  // The merit changed (a new subproblem): a watched rise cannot be judged
  // against the old one's value, so the watch ends without a verdict.
  void Cancel() { remaining_ = 0; }

  const Vector& saved_x() const { return saved_x_; }
  const Vector& saved_lambda() const { return saved_lambda_; }

 private:
  const int max_watched_steps_;
  int remaining_ = 0;
  double saved_merit_ = 0.0;
  Vector saved_x_;
  Vector saved_lambda_;
};

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_MERIT_WATCHDOG_H_
