#include <cmath>

#include <gtest/gtest.h>

#include "framework/actuator.hpp"

namespace ctrlbench {
namespace {

TEST(Actuator, ClampsToTheVoltageLimits) {
  Actuator a({-10.0, 100.0, std::numeric_limits<double>::infinity()});
  a.reset(1e-6);
  EXPECT_DOUBLE_EQ(a.apply(50.0), 50.0);
  EXPECT_FALSE(a.saturated());
  EXPECT_DOUBLE_EQ(a.apply(150.0), 100.0);
  EXPECT_TRUE(a.saturated());
  EXPECT_DOUBLE_EQ(a.apply(-20.0), -10.0);
}

TEST(Actuator, LimitsTheSlewRate) {
  Actuator a({-100.0, 100.0, 1e6});  // 1 V/µs
  a.reset(1e-6);
  EXPECT_DOUBLE_EQ(a.apply(5.0), 1.0);
  EXPECT_DOUBLE_EQ(a.apply(5.0), 2.0);
  EXPECT_DOUBLE_EQ(a.apply(-5.0), 1.0);
  EXPECT_TRUE(a.saturated());
}

TEST(Actuator, NanPassesThroughSoTheRunIsMarkedDiverged) {
  Actuator a({-1.0, 1.0, std::numeric_limits<double>::infinity()});
  a.reset(1e-6);
  EXPECT_TRUE(std::isnan(a.apply(std::nan(""))));
}

TEST(Actuator, RejectsInvertedLimits) {
  EXPECT_THROW(Actuator({5.0, -5.0, 1.0}), ConfigError);
}

}  // namespace
}  // namespace ctrlbench
