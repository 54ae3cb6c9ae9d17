// Seconds on the steady clock, for the Summary's timings.

#ifndef PROXNLP_SRC_WALL_TIME_H_
#define PROXNLP_SRC_WALL_TIME_H_

#include <chrono>

namespace proxnlp::internal {

inline double WallTimeInSeconds() {
  return std::chrono::duration<double>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_WALL_TIME_H_
