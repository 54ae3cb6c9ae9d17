#include "all_finite.h"

#include <cmath>
#include <limits>
#include <vector>

#include "gtest/gtest.h"

namespace proxnlp::internal {
namespace {

// Every length up to past two chunks, and every position of the bad value,
// so that the lanes, the tail and the chunk boundaries are all covered.
TEST(AllFinite, FindsAnInfinityOrNaNAtEveryPosition) {
  const double bad_values[] = {std::numeric_limits<double>::infinity(),
                               -std::numeric_limits<double>::infinity(),
                               std::numeric_limits<double>::quiet_NaN()};
  for (int size = 0; size <= 140; ++size) {
    std::vector<double> values(size);
    for (int i = 0; i < size; ++i) values[i] = (i % 7 - 3) * 1e300;
    ASSERT_TRUE(AllFinite(values.data(), size)) << size;
    for (int position = 0; position < size; ++position) {
      for (double bad : bad_values) {
        const double kept = values[position];
        values[position] = bad;
        EXPECT_FALSE(AllFinite(values.data(), size))
            << "size " << size << ", position " << position << ", " << bad;
        values[position] = kept;
      }
    }
  }
}

TEST(AllFinite, AcceptsExtremeFiniteValues) {
  const std::vector<double> values = {std::numeric_limits<double>::max(),
                                      -std::numeric_limits<double>::max(),
                                      std::numeric_limits<double>::denorm_min(),
                                      -0.0,
                                      0.0,
                                      std::numeric_limits<double>::min()};
  EXPECT_TRUE(AllFinite(values.data(), static_cast<int>(values.size())));
}

}  // namespace
}  // namespace proxnlp::internal
