#include "merit_watchdog.h"

namespace proxnlp::internal {

void MeritWatchdog::Watch(const Vector& x, const Vector& lambda,
                          double merit) {
  if (!enabled() || watching()) return;
  saved_x_ = x;
  saved_lambda_ = lambda;
  saved_merit_ = merit;
  // The raised iterate is checked first, then one per watched step.
  remaining_ = max_watched_steps_ + 1;
}

MeritWatchdog::Verdict MeritWatchdog::Check(double merit) {
  if (!watching()) return Verdict::kIdle;
  if (merit < saved_merit_) {
    remaining_ = 0;
    return Verdict::kKept;
  }
  --remaining_;
  return remaining_ > 0 ? Verdict::kWatching : Verdict::kReturn;
}

}  // namespace proxnlp::internal
