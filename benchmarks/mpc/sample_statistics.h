// The clock of the MPC benchmark and the order statistics it reports.
#ifndef PROXNLP_BENCHMARKS_MPC_SAMPLE_STATISTICS_H_
#define PROXNLP_BENCHMARKS_MPC_SAMPLE_STATISTICS_H_

#include <algorithm>
#include <cmath>
#include <ctime>
#include <vector>

namespace proxnlp::benchmarks {

// Seconds since an arbitrary origin. CPU time of the process by default: the
// machines the benchmark runs on are shared, and a descheduled solve accrues
// wall time but not CPU time (nothing here runs on more than one thread;
// the BLAS is single-threaded ATLAS). Wall time is what a control loop
// feels, so it can be asked for.
inline double ClockSeconds(bool wall_clock) {
  timespec t;
  clock_gettime(wall_clock ? CLOCK_MONOTONIC : CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// NaN for an empty sample, so that a missing measurement shows as such in a
// table instead of as 0.
template <typename T>
double Median(std::vector<T> values) {
  if (values.empty()) return NAN;
  std::sort(values.begin(), values.end());
  const size_t k = values.size();
  return k % 2 == 1 ? static_cast<double>(values[k / 2])
                    : 0.5 * (static_cast<double>(values[k / 2 - 1]) +
                             static_cast<double>(values[k / 2]));
}

template <typename T>
double Max(const std::vector<T>& values) {
  if (values.empty()) return NAN;
  return static_cast<double>(*std::max_element(values.begin(), values.end()));
}

}  // namespace proxnlp::benchmarks

#endif  // PROXNLP_BENCHMARKS_MPC_SAMPLE_STATISTICS_H_
