#include "parallel_for.h"

#include <atomic>
#include <vector>

#include "gtest/gtest.h"

namespace proxnlp::internal {
namespace {

TEST(ParallelFor, VisitsEveryIndexExactlyOnce) {
  for (int threads : {1, 2, 4, 8}) {
    for (int n : {0, 1, 15, 16, 17, 100, 1000}) {
      std::vector<std::atomic<int>> visits(n);
      ParallelFor(threads, n, [&](int i) { visits[i].fetch_add(1); });
      for (int i = 0; i < n; ++i) {
        EXPECT_EQ(visits[i].load(), 1) << "threads " << threads << ", n "
                                       << n << ", index " << i;
      }
    }
  }
}

TEST(ParallelFor, PerIndexOutputsDoNotDependOnTheThreadCount) {
  const int n = 5000;
  auto run = [&](int threads) {
    std::vector<double> out(n);
    ParallelFor(threads, n, [&](int i) {
      double value = 0.0;
      for (int k = 1; k <= 50; ++k) value += 1.0 / (i + k);
      out[i] = value;
    });
    return out;
  };
  const std::vector<double> serial = run(1);
  EXPECT_EQ(run(2), serial);
  EXPECT_EQ(run(7), serial);
}

}  // namespace
}  // namespace proxnlp::internal
