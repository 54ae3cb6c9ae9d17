// Runs fn(i) for i in [0, n) on up to num_threads threads. Each index is
// handled by exactly one thread; callers write per-index outputs so results
// do not depend on the thread count.

#ifndef PROXNLP_SRC_PARALLEL_FOR_H_
#define PROXNLP_SRC_PARALLEL_FOR_H_

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace proxnlp::internal {

template <typename Fn>
void ParallelFor(int num_threads, int n, const Fn& fn) {
  // Threads cost tens of microseconds to start: not worth it for tiny loops.
  constexpr int kMinWorkPerThread = 16;
  const int threads = std::max(1, std::min(num_threads, n / kMinWorkPerThread));
  if (threads <= 1) {
    for (int i = 0; i < n; ++i) fn(i);
    return;
  }
  std::atomic<int> next{0};
  constexpr int kChunk = 8;
  auto worker = [&]() {
    for (;;) {
      const int begin = next.fetch_add(kChunk);
      if (begin >= n) return;
      const int end = std::min(n, begin + kChunk);
      for (int i = begin; i < end; ++i) fn(i);
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& thread : pool) thread.join();
}

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_PARALLEL_FOR_H_
