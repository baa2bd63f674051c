// The rules that make a run that ended ok a failure, at and beside their bounds, and the
// reference's scale they are judged against.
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

TEST(LoopHealth, AnRmsErrorBeyondTenTimesTheReferencesScaleIsOffTrack) {
  EXPECT_FALSE(loop_failure({{"saturation_fraction", 0.0}, {"rmse_m", 5.0}}, 0.5));  // exactly 10 times
  const auto f = loop_failure({{"saturation_fraction", 0.0}, {"rmse_m", 5.001}}, 0.5);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->status, "off_track");
  // A reference that does not move is judged by saturation alone, and a run without the
  // metrics (nothing in its window) by nothing.
  EXPECT_FALSE(loop_failure({{"saturation_fraction", 0.0}, {"rmse_m", 1.0}}, 0.0));
  EXPECT_FALSE(loop_failure({}, 1e-6));
}

TEST(LoopHealth, ARunsStatusIsItsDivergenceFirstThenItsLoopFailureElseOk) {
  const Metrics saturated{{"saturation_fraction", 0.9}, {"rmse_m", 0}};
  const RunStatus d = run_status(true, "plant state not finite", saturated, 1e-6);
  EXPECT_EQ(d.status, "diverged");
  EXPECT_EQ(d.cause, "plant state not finite");
  EXPECT_EQ(run_status(false, "", saturated, 1e-6).status, "saturated");
  const RunStatus ok = run_status(false, "", {{"saturation_fraction", 0.1}, {"rmse_m", 1e-7}}, 1e-6);
  EXPECT_EQ(ok.status, "ok");
  EXPECT_EQ(ok.cause, "");
}

TEST(LoopHealth, TheScaleIsTheLargestOfTheWindowsPeakToPeakItsLevelAndAStepsHeight) {
  // r = 5 for 0.5 s (before the window), then 1 + 0.25·sin: the level 1.25, not 5.
  MetricsConfig c;
  c.dt_s = 1e-4;
  c.rows = 20000;
  c.window_start_s = 0.5;
  MetricsAccumulator acc(c);
  EXPECT_EQ(acc.reference_scale(), 0.0);
  for (long long i = 0; i < c.rows; ++i) {
    const double t = static_cast<double>(i) * c.dt_s;
    acc.add(t, t < 0.5 ? 5.0 : 1 + 0.25 * std::sin(2 * 3.14159265358979 * 10 * t), 0, 0, false);
  }
  EXPECT_NEAR(acc.reference_scale(), 1.25, 1e-9);
  // A peak to peak beyond the level: a sine about 0.
  MetricsConfig sine = c;
  sine.window_start_s = 0;
  MetricsAccumulator about_zero(sine);
  for (long long i = 0; i < c.rows; ++i) about_zero.add(i * c.dt_s, std::sin(2 * 3.14159265358979 * 10 * i * c.dt_s), 0, 0, false);
  EXPECT_NEAR(about_zero.reference_scale(), 2.0, 1e-6);
  // A 10 nm step from 0 at t = 0: r is 10 nm on every row, the scale is the step's height,
  // and an RMS error 31 times it is off track.
  MetricsConfig step;
  step.dt_s = 1e-4;
  step.rows = 100;
  step.step = StepShape{0.0, 0.0, 10e-9};
  MetricsAccumulator at_zero(step);
  for (long long i = 0; i < step.rows; ++i) at_zero.add(i * step.dt_s, 10e-9, 10e-9 + 3.1e-7, 0, false);
  EXPECT_EQ(at_zero.reference_scale(), 10e-9);
  ASSERT_TRUE(loop_failure(at_zero.finish(), at_zero.reference_scale()));
}

}  // namespace
}  // namespace ctrlbench
