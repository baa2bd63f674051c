// The page's timing figure: drawn from the histogram, on an axis that ends at the p99.9, with
// the steps beyond it counted.
#include <gtest/gtest.h>

#include "reports/page/timing_cdf.hpp"

namespace ctrlbench::report {
namespace {

Run timed_run(std::initializer_list<std::pair<double, int>> steps) {
  Run r;
  r.id = "c/p/r";
  r.status = "ok";
  r.timing = Timing{};
  for (auto [ns, count] : steps) {
    for (int i = 0; i < count; ++i) r.timing->histogram.add(ns);
    r.timing->samples += static_cast<std::size_t>(count);
  }
  return r;
}

TEST(TimingCdf, TheAxisEndsAtTheP999BinAndTheOutliersAreCounted) {
  // 9990 steps of 40 ns, 10 of 5 ms (interrupts): the p99.9 is 40 ns.
  const report::Run fast = timed_run({{40.0, 9990}, {5e6, 10}});
  const TimedRuns timed{{"fast", &fast}};
  const double end = timing_axis_end_ns(timed, 0.0);
  EXPECT_EQ(end, StepHistogram::upper_edge(StepHistogram::bin_of(40.0)));
  EXPECT_EQ(steps_beyond(*fast.timing, end), 10u);
  const std::string caption = timing_cdf_caption(timed, 0.0);
  EXPECT_NE(caption.find("steps beyond it: fast 10 of 10000"), std::string::npos) << caption;
  // A budget beyond the distribution stretches the axis to show it.
  EXPECT_GE(timing_axis_end_ns(timed, 2000.0), 2000.0);
  EXPECT_EQ(steps_beyond(*fast.timing, timing_axis_end_ns(timed, 2000.0)), 10u);
}

// The caption said the axis ends at the largest p99.9 where a budget had stretched it to 1.25
// times the budget (the nanopositioner's 10 us against steps of 100 ns), and named a red line
// that a suite without a budget does not draw.
TEST(TimingCdf, TheCaptionSaysWhereAndWhyTheAxisEnds) {
  const report::Run fast = timed_run({{40.0, 9990}, {5e6, 10}});
  const TimedRuns timed{{"fast", &fast}};
  const std::string stretched = timing_cdf_caption(timed, 2000.0);
  EXPECT_NE(stretched.find("logarithmic time axis from 0.5 ns to 2500 ns: 1.25 times the budget"), std::string::npos)
      << stretched;
  EXPECT_NE(stretched.find("the data's end, 50 ns, the largest p99.9"), std::string::npos) << stretched;
  EXPECT_NE(stretched.find("The red line is the suite's budget, 2000 ns."), std::string::npos) << stretched;
  const std::string by_data = timing_cdf_caption(timed, 0.0);
  EXPECT_NE(by_data.find("to 50 ns: the largest p99.9 rounded up to its bin;"), std::string::npos) << by_data;
  EXPECT_EQ(by_data.find("budget"), std::string::npos) << by_data;
  EXPECT_EQ(by_data.find("red line"), std::string::npos) << by_data;
}

TEST(TimingCdf, EachCurveIsAStaircaseFromZeroToOne) {
  const report::Run a = timed_run({{12.0, 500}, {25.0, 400}, {300.0, 100}});
  const Figure f = timing_cdf({{"a", &a}}, [](const std::string&) { return std::string("#000000"); }, 2000.0);
  ASSERT_EQ(f.series.size(), 1u);
  const Series& s = f.series[0];
  ASSERT_EQ(s.x.size(), 4u);  // a start at 0, then one point per filled bin
  EXPECT_EQ(s.y.front(), 0.0);
  EXPECT_DOUBLE_EQ(s.y[1], 0.5);
  EXPECT_DOUBLE_EQ(s.y[2], 0.9);
  EXPECT_DOUBLE_EQ(s.y.back(), 1.0);
  for (std::size_t i = 1; i < s.x.size(); ++i) EXPECT_GT(s.x[i], s.x[i - 1]);
  ASSERT_EQ(f.markers.size(), 1u);
  EXPECT_EQ(f.markers[0].x, 2000.0);
}

TEST(TimingCdf, AReportFromBeforeHistogramsDrawsItsQuantiles) {
  report::Run old = timed_run({});
  old.timing->min_ns = 10;
  old.timing->p50_ns = 20;
  old.timing->p90_ns = 30;
  old.timing->p99_ns = 40;
  old.timing->p999_ns = 50;
  old.timing->max_ns = 9e6;
  const Figure f = timing_cdf({{"old", &old}}, [](const std::string&) { return std::string("#000000"); }, 0.0);
  EXPECT_EQ(f.series[0].x.size(), 6u);
  EXPECT_EQ(f.series[0].y.back(), 1.0);
  EXPECT_EQ(steps_beyond(*old.timing, 100.0), 0u);
}

}  // namespace
}  // namespace ctrlbench::report
