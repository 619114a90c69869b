// TimingStats (telemetry/timing_stats.h): exact while its samples fit the reservoir; past it the
// count, mean and maximum stay exact, the median and p99 come from a uniform sample (near the
// true ones for a known distribution), and the same stream gives the same
// summary.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "telemetry/timing_stats.h"

namespace telemetry {
namespace {

TEST(TimingStats, ExactWhileTheSamplesFitTheReservoir) {
  TimingStats s;
  std::vector<double> xs;
  for (int k = 1; k <= 1001; ++k) xs.push_back(k), s.add(k);
  const auto j = s.json(true);
  EXPECT_EQ(s.count(), 1001u);
  EXPECT_EQ(j["median"].get<double>(), 501.0);
  EXPECT_EQ(j["max"].get<double>(), 1001.0);
  EXPECT_DOUBLE_EQ(j["mean"].get<double>(), 501.0);
  EXPECT_NEAR(j["p99"].get<double>(), 991.0, 1.0);
}

TEST(TimingStats, PastItsReservoirTheCountMeanAndMaxStayExactAndThePercentilesNear) {
  // 1,000,000 samples uniform on [0, 1000) in a scrambled order: the median near 500, the p99
  // near 990 (the reservoir's 8192 samples: a standard error of about 0.55% of the range)
  TimingStats s, again;
  double sum = 0, mx = 0;
  uint64_t x = 12345;
  for (int k = 0; k < 1000000; ++k) {
    x = x * 6364136223846793005ull + 1442695040888963407ull;
    const double v = static_cast<double>(x >> 11) / 9007199254740992.0 * 1000.0;
    s.add(v);
    again.add(v);
    sum += v;
    mx = std::max(mx, v);
  }
  const auto j = s.json(true);
  EXPECT_EQ(s.count(), 1000000u);
  EXPECT_EQ(s.max(), mx);
  EXPECT_NEAR(s.mean(), sum / 1e6, 1e-9);
  EXPECT_NEAR(j["median"].get<double>(), 500.0, 25.0);
  EXPECT_NEAR(j["p99"].get<double>(), 990.0, 5.0);
  EXPECT_EQ(j, again.json(true));  // a summary depends on its samples alone
}

}  // namespace
}  // namespace telemetry
