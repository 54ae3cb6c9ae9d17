// Whether an array of doubles holds no infinity and no NaN, the check every
// stage makes on what a user's function or an assembly produced.

#ifndef PROXNLP_SRC_ALL_FINITE_H_
#define PROXNLP_SRC_ALL_FINITE_H_

#include <cstdint>

namespace proxnlp::internal {

// x·0 is ±0 for a finite x and NaN for ±inf and NaN, so a chunk is finite
// exactly when the sum of its x·0 is zero. The sums run in four lanes and
// exit per chunk: an early-exit loop over std::isfinite does not vectorise,
// and on the dense Hessians of small problems this check runs over every
// entry at every iteration (four times faster on 2500 entries).
inline bool AllFinite(const double* values, std::int64_t size) {
  constexpr std::int64_t kChunk = 64;
  for (std::int64_t begin = 0; begin < size; begin += kChunk) {
    const std::int64_t end = begin + kChunk < size ? begin + kChunk : size;
    double lanes[4] = {0.0, 0.0, 0.0, 0.0};
    std::int64_t i = begin;
    for (; i + 4 <= end; i += 4) {
      for (int lane = 0; lane < 4; ++lane)
        lanes[lane] += values[i + lane] * 0.0;
    }
    for (; i < end; ++i) lanes[0] += values[i] * 0.0;
    if (!(lanes[0] + lanes[1] + lanes[2] + lanes[3] == 0.0)) return false;
  }
  return true;
}

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_ALL_FINITE_H_
