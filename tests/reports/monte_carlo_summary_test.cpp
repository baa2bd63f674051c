// The terminal's Monte Carlo verdict: rankings by the median with its interval and n, the
// win-rate matrix, and the interval's method said once; never a symmetric "±".
#include <cmath>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "reports/monte_carlo_summary.hpp"
#include "reports/summary.hpp"

namespace ctrlbench::report {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

constexpr std::size_t kSamples = 20;

// Controller `label` on one plant and step: RMSE gain · (i + 1) nm in sample i; a settling
// time in only `settled` samples (the rest never settled: no value); sample 0 failed if `fail0`.
Run mc_run(const std::string& label, double gain, std::size_t settled, bool fail0) {
  report::Run run;
  run.id = label + "/stage/step";
  run.controller = "pid";
  run.status = "ok";
  SampleSet s;
  s.status.assign(kSamples, "ok");
  if (fail0) s.status[0] = "diverged";
  std::vector<double> rmse(kSamples), settle(kSamples, NAN);
  for (std::size_t i = 0; i < kSamples; ++i) {
    rmse[i] = gain * static_cast<double>(i + 1) * 1e-9;
    if (i < settled) settle[i] = 1e-3 * gain;
  }
  s.metrics["rmse_m"] = rmse;
  s.metrics["settling_time_s"] = settle;
  run.samples = s;
  return run;
}

std::string summary_of(const Report& r) {
  std::ostringstream os;
  write_summary(os, r);
  return os.str();
}

TEST(MonteCarloSummary, RanksByTheMedianWithItsIntervalAndNAndPrintsTheWinRates) {
  Report r;
  r.runs = {mc_run("slow", 3.0, kSamples, false), mc_run("fast", 1.0, kSamples, true), mc_run("late", 2.0, 3, false)};
  summarize_samples(r);
  const std::string text = summary_of(r);
  const std::string verdict = text.substr(text.find("stage/step, samples not ok"));
  EXPECT_THAT(verdict, HasSubstr("stage/step, samples not ok: slow 0/20 fast 1/20 late 0/20\n"));
  // RMSE: fast (median of 2 … 20 nm: 11) first, then late, then slow; fast stands on 19 of 20.
  const auto rmse = verdict.substr(verdict.find("  RMSE nm:"));
  const auto first = rmse.find("1. fast"), second = rmse.find("2. late"), third = rmse.find("3. slow");
  ASSERT_NE(first, std::string::npos) << rmse;
  EXPECT_LT(first, second);
  EXPECT_LT(second, third);
  EXPECT_THAT(rmse, HasSubstr("1. fast  11 ["));
  EXPECT_THAT(rmse, HasSubstr("] n=19/20"));
  // Settling: late settled in 3 samples only: no interval, and its n says so.
  const auto settle = verdict.substr(verdict.find("  settle ms:"), verdict.find("  RMSE nm:") - verdict.find("  settle ms:"));
  EXPECT_THAT(settle, HasSubstr("late  2 (n too small) n=3/20"));
  // The win-rate matrix of the headline metric: fast beats slow in every pair both ran ok, and
  // the failed sample 0 goes to slow.
  EXPECT_THAT(verdict, HasSubstr("win rate in RMSE nm: the share of the samples where the row's controller beats"));
  const auto fast_row = verdict.substr(verdict.find("\n    fast  "), 40);
  EXPECT_THAT(fast_row, HasSubstr("95 %")) << verdict;
  // The interval's method and level, once for the whole view, and no "±".
  const std::string method = "Intervals [lo, hi]: 95 % BCa bootstrap (2000 resamples), not symmetric";
  ASSERT_NE(text.find(method), std::string::npos) << text;
  EXPECT_EQ(text.find(method), text.rfind(method));
  EXPECT_THAT(text, Not(HasSubstr("\u00b1")));
  // A table cell shows the mean with its interval and n.
  EXPECT_THAT(text, HasSubstr("] n=19/20"));
}

TEST(MonteCarloSummary, NothingForAReportWithoutSamples) {
  Report r;
  report::Run run;
  run.id = "pid/stage/step";
  run.status = "ok";
  run.metrics = {{"rmse_m", 1e-9}};
  r.runs = {run};
  const std::string text = summary_of(r);
  EXPECT_THAT(text, Not(HasSubstr("Monte Carlo")));
  EXPECT_THAT(text, Not(HasSubstr("bootstrap")));
}

TEST(MonteCarloSummary, RankingMetricsAreTheKeyOnesTheRunsCarry) {
  Report r;
  r.runs = {mc_run("a", 1.0, kSamples, false)};
  summarize_samples(r);
  const std::vector<const report::Run*> runs{&r.runs[0]};
  EXPECT_EQ(ranking_metrics(runs), (std::vector<std::string_view>{"settling_time_s", "rmse_m"}));
}

}  // namespace
}  // namespace ctrlbench::report
