#include <chrono>

#include <gtest/gtest.h>

#include "bench/timing.hpp"

namespace ctrlbench {
namespace {

TEST(Timing, NearestRankQuantiles) {
  std::vector<double> v;
  for (int i = 1; i <= 1000; ++i) v.push_back(i);
  EXPECT_EQ(quantile(v, 0.5), 500);
  EXPECT_EQ(quantile(v, 0.99), 990);
  EXPECT_EQ(quantile(v, 0.999), 999);
  EXPECT_EQ(quantile(v, 1.0), 1000);
  EXPECT_EQ(quantile(v, 0.0), 1);
}

TEST(Timing, BudgetIsAFractionOfThePeriod) {
  EXPECT_DOUBLE_EQ((Budget{1e5, 0.2}).ns(), 2000.0);
  EXPECT_DOUBLE_EQ((Budget{1e8, 1.0}).ns(), 10.0);  // the paper's period, all of it
}

TEST(Timing, ClockIsCalibratedAgainstSteadyClock) {
  const StepClock c = StepClock::calibrate();
  EXPECT_GT(c.resolution_ns(), 0.0);
  EXPECT_LT(c.resolution_ns(), 1000.0);
  // 1 ms of busy waiting measured by both clocks.
  const auto t0 = std::chrono::steady_clock::now();
  const auto k0 = c.start();
  while (std::chrono::steady_clock::now() - t0 < std::chrono::milliseconds(1)) {
  }
  const auto k1 = c.stop();
  const double steady = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_NEAR(c.ns(k1 - k0), steady, 0.05 * steady);
}

}  // namespace
}  // namespace ctrlbench
