// The rules that make a run that ended ok a failure, at and beside their bounds, and the
// reference's excursion over the window they are judged against.
#include <cmath>

#include <gtest/gtest.h>

#include "metrics/loop_health.hpp"

namespace ctrlbench {
namespace {

TEST(LoopHealth, ACommandAtALimitMoreThanHalfTheWindowIsSaturated) {
  EXPECT_FALSE(loop_failure({{"saturation_fraction", 0.5}, {"rmse_m", 0}}, 1e-6));
  const auto f = loop_failure({{"saturation_fraction", 0.5001}, {"rmse_m", 0}}, 1e-6);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->status, "saturated");
  EXPECT_NE(f->cause.find("50 %"), std::string::npos) << f->cause;
  // It holds whether the reference moves or not.
  ASSERT_TRUE(loop_failure({{"saturation_fraction", 0.9}}, 0.0));
  EXPECT_EQ(loop_failure({{"saturation_fraction", 0.9}}, 0.0)->status, "saturated");
}

TEST(LoopHealth, AnRmsErrorBeyondTenTimesTheReferencesExcursionIsOffTrack) {
  EXPECT_FALSE(loop_failure({{"saturation_fraction", 0.0}, {"rmse_m", 5.0}}, 0.5));  // exactly 10 times
  const auto f = loop_failure({{"saturation_fraction", 0.0}, {"rmse_m", 5.001}}, 0.5);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->status, "off_track");
  // A reference that does not move is judged by saturation alone, and a run without the
  // metrics (nothing in its window) by nothing.
  EXPECT_FALSE(loop_failure({{"saturation_fraction", 0.0}, {"rmse_m", 1.0}}, 0.0));
  EXPECT_FALSE(loop_failure({}, 1e-6));
}

TEST(LoopHealth, TheExcursionIsThePeakToPeakOfTheReferenceOverTheWindowOnly) {
  // r = 5 for 0.5 s (before the window), then 1 + 0.25·sin: excursion 0.5, not 4.75.
  MetricsConfig c;
  c.dt_s = 1e-4;
  c.rows = 20000;
  c.window_start_s = 0.5;
  MetricsAccumulator acc(c);
  EXPECT_EQ(acc.reference_excursion(), 0.0);
  for (long long i = 0; i < c.rows; ++i) {
    const double t = static_cast<double>(i) * c.dt_s;
    acc.add(t, t < 0.5 ? 5.0 : 1 + 0.25 * std::sin(2 * 3.14159265358979 * 10 * t), 0, 0, false);
  }
  EXPECT_NEAR(acc.reference_excursion(), 0.5, 1e-9);
}

}  // namespace
}  // namespace ctrlbench
