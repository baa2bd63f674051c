// The statistics of Monte Carlo verdicts: quantiles by their definition, bootstrap intervals
// that are reproducible and behave as intervals, and the samples' JSON round trip.
#include <cmath>

#include <boost/math/special_functions/erf.hpp>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "results/report.hpp"

namespace ctrlbench {
namespace {

using ::testing::HasSubstr;

TEST(Quantile, InterpolatesBetweenOrderStatisticsAsRsDefault) {
  const std::vector<double> v{1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(stats::quantile_sorted(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(stats::quantile_sorted(v, 0.05), 1.15);  // R: quantile(1:4, 0.05) = 1.15
  EXPECT_DOUBLE_EQ(stats::quantile_sorted(v, 0.95), 3.85);
  EXPECT_DOUBLE_EQ(stats::quantile_sorted(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(stats::quantile_sorted(v, 1.0), 4.0);
  EXPECT_TRUE(std::isnan(stats::quantile_sorted(std::vector<double>{}, 0.5)));
}

TEST(Bootstrap, IsReproducibleAndItsIntervalsHoldTheEstimate) {
  std::vector<double> v;
  for (int i = 0; i < 40; ++i) v.push_back(std::sin(i * 1.7) + 0.01 * i);
  stats::Bootstrap a, b;
  const stats::Summary s = stats::summarize(v, true, a);
  const stats::Summary t = stats::summarize(v, true, b);
  EXPECT_EQ(s.mean_ci.lo, t.mean_ci.lo);  // bit for bit: the seed is fixed
  EXPECT_EQ(s.median_ci.hi, t.median_ci.hi);
  EXPECT_LT(s.mean_ci.lo, s.mean);
  EXPECT_GT(s.mean_ci.hi, s.mean);
  EXPECT_LE(s.median_ci.lo, s.median);
  EXPECT_GE(s.median_ci.hi, s.median);
  // The interval of the mean is about ±1.96 standard errors wide.
  double var = 0;
  for (double x : v) var += (x - s.mean) * (x - s.mean) / (v.size() - 1);
  const double se = std::sqrt(var / v.size());
  EXPECT_NEAR(s.mean_ci.hi - s.mean_ci.lo, 2 * 1.96 * se, 0.15 * 2 * 1.96 * se);
  EXPECT_EQ(s.worst, *std::max_element(v.begin(), v.end()));
  EXPECT_EQ(stats::summarize(v, false, a).worst, *std::min_element(v.begin(), v.end()));
  // Equal values: every resample is the same, the interval is that value.
  const std::vector<double> same(10, 3.0);
  const stats::Summary c = stats::summarize(same, true, a);
  EXPECT_EQ(c.mean_ci.lo, 3.0);
  EXPECT_EQ(c.median_ci.hi, 3.0);
}

TEST(Paired, CountsWinsByTheMetricsDirection) {
  stats::Bootstrap boot;
  const std::vector<double> a{1, 2, 3, 4}, b{2, 2, 1, 5};
  const stats::Paired lower = stats::paired(a, b, true, boot);
  EXPECT_EQ(lower.a_wins, 2u);
  EXPECT_EQ(lower.b_wins, 1u);
  EXPECT_EQ(lower.ties, 1u);
  EXPECT_DOUBLE_EQ(lower.mean_diff, 0.0);
  EXPECT_FALSE(lower.excludes_zero());
  const stats::Paired higher = stats::paired(a, b, false, boot);
  EXPECT_EQ(higher.a_wins, 1u);
  EXPECT_EQ(higher.b_wins, 2u);
}

// The win rate is a's wins over every pair, ties included in the denominator: 1 win, 1 loss
// and 3 ties is a rate of 1/5, not 1/2. Samples that tie throughout win nothing either way.
TEST(Paired, AWinRateCountsTiesInItsDenominator) {
  stats::Bootstrap boot;
  report::PairVerdict v;
  v.a = "a/p/r";
  v.b = "b/p/r";
  v.metrics["rmse_m"] = stats::paired(std::vector<double>{1, 2, 3, 4, 5}, std::vector<double>{2, 2, 3, 3, 5}, true, boot);
  const std::vector<double> same{4, 1, 3, 3, 2};
  v.metrics["ise"] = stats::paired(same, same, true, boot);
  const stats::Paired& mixed = v.metrics.at("rmse_m");
  EXPECT_EQ(mixed.a_wins, 1u);
  EXPECT_EQ(mixed.b_wins, 1u);
  EXPECT_EQ(mixed.ties, 3u);
  EXPECT_EQ(mixed.n_pairs, 5u);
  const nlohmann::json j = report::to_json(v).at("metrics");
  EXPECT_DOUBLE_EQ(j.at("rmse_m").at("a_win_rate").get<double>(), 0.2);
  const stats::Paired& tied = v.metrics.at("ise");
  EXPECT_EQ(tied.ties, 5u);
  EXPECT_EQ(tied.a_wins + tied.b_wins, 0u);
  EXPECT_EQ(tied.mean_diff, 0.0);
  EXPECT_FALSE(tied.excludes_zero());
  EXPECT_EQ(j.at("ise").at("a_win_rate").get<double>(), 0.0);
}

// On a large sample the (BCa) bootstrap of the mean is the normal approximation: each
// half-width (not only their sum) is 1.96 s/√n, the 95 % level's quantile, and the median's is
// √(π/2) times that for normal data (its asymptotic variance, π σ²/2n). The sample is the
// normal quantiles at (i − 0.5)/n: symmetric about 0 and with s within 0.1 % of 1. The
// tolerance is about three times the Monte Carlo error of 2000 resamples' 2.5 % quantile.
TEST(Bootstrap, EachHalfWidthIsTheNormalApproximationsAtTheStatedLevel) {
  constexpr std::size_t n = 4000;
  std::vector<double> v;
  for (std::size_t i = 0; i < n; ++i) {
    v.push_back(std::sqrt(2.0) * boost::math::erf_inv(2.0 * ((static_cast<double>(i) + 0.5) / n) - 1.0));
  }
  double var = 0;
  for (double x : v) var += x * x / (n - 1);
  const double se = std::sqrt(var / n), half = 1.959964 * se;
  stats::Bootstrap boot;
  const stats::Summary s = stats::summarize(v, true, boot);
  EXPECT_NEAR(s.mean, 0.0, 1e-12);
  EXPECT_NEAR(s.mean - s.mean_ci.lo, half, 0.1 * half);
  EXPECT_NEAR(s.mean_ci.hi - s.mean, half, 0.1 * half);
  const double median_half = std::sqrt(std::acos(-1.0) / 2) * half;
  EXPECT_NEAR(s.median - s.median_ci.lo, median_half, 0.15 * median_half);
  EXPECT_NEAR(s.median_ci.hi - s.median, median_half, 0.15 * median_half);
}

report::Report with_samples() {
  report::Report r;
  r.context = {{"host", "h"}};
  r.suite = nlohmann::json::object();
  for (const char* c : {"a", "b"}) {
    report::Run run;
    run.id = std::string(c) + "/linear2/step";
    run.controller = "pid";
    run.plant = "linear2";
    run.reference = "step";
    run.params = nlohmann::json::object();
    run.status = "ok";
    report::SampleSet s;
    s.seed = 7;
    s.status = {"ok", "ok", "diverged"};
    s.drawn["k"] = {1.0, 1.1, 0.9};
    s.metrics["rmse_m"] = {c[0] == 'a' ? 1e-9 : 2e-9, 3e-9, std::nan("")};
    run.samples = s;
    r.runs.push_back(run);
  }
  report::summarize_samples(r);
  return r;
}

TEST(MonteCarloReport, AggregatesAndPairsRoundTripAndAreRecomputedAlike) {
  const report::Report r = with_samples();
  const auto& s = *r.runs[0].samples;
  EXPECT_DOUBLE_EQ(s.failure_rate, 1.0 / 3);
  EXPECT_EQ(s.aggregates.at("rmse_m").n, 2u);  // the diverged sample is a failure, not a value
  EXPECT_DOUBLE_EQ(r.runs[0].metrics.at("rmse_m"), 2e-9);
  EXPECT_DOUBLE_EQ(r.runs[0].metrics.at("failure_rate"), 1.0 / 3);
  ASSERT_EQ(r.pairs.size(), 1u);
  EXPECT_EQ(r.pairs[0].metrics.at("rmse_m").a_wins, 1u);
  EXPECT_EQ(r.pairs[0].metrics.at("rmse_m").ties, 2u);  // 3e-9 twice, and both diverged
  EXPECT_EQ(r.pairs[0].metrics.at("rmse_m").n_pairs, 3u);
  EXPECT_EQ(s.aggregates.at("rmse_m").n_samples, 3u);
  const nlohmann::json j = report::to_json(r);
  const report::Report back = report::from_json(j, "mc.json");
  EXPECT_EQ(report::to_json(back), j);
  report::Report again = back;
  report::summarize_samples(again);  // what a merge does: the same bits from the samples alone
  EXPECT_EQ(report::to_json(again), j);
}

TEST(MonteCarloReport, TablesShowTheMeanWithItsIntervalAndItsNOrThatNIsTooSmall) {
  const report::Report r = with_samples();
  // Two of three samples have a value: no interval from two.
  EXPECT_EQ(report::format_metric(r.runs[0], "rmse_m"), "2 (n too small) n=2/3");
  EXPECT_EQ(report::format_metric(r.runs[0], "failure_rate"), "33.3");
  report::Report big = r;
  report::SampleSet& s = *big.runs[0].samples;
  s.status.assign(12, "ok");
  s.drawn["k"].assign(12, 1.0);
  s.metrics["rmse_m"].clear();
  for (int i = 0; i < 12; ++i) s.metrics["rmse_m"].push_back(1e-9 * (1 + i % 3));
  big.runs.resize(1);
  report::summarize_samples(big);
  const auto& agg = big.runs[0].samples->aggregates.at("rmse_m");
  char expected[96];
  std::snprintf(expected, sizeof expected, "%.4g [%.4g, %.4g] n=12", agg.mean * 1e9, agg.mean_ci.lo * 1e9,
                agg.mean_ci.hi * 1e9);
  EXPECT_EQ(report::format_metric(big.runs[0], "rmse_m"), expected);
}

TEST(Bootstrap, NoIntervalFromFewerThanTheDocumentedMinimum) {
  stats::Bootstrap boot;
  const std::vector<double> nine{1, 2, 3, 4, 5, 6, 7, 8, 9};
  std::vector<double> ten = nine;
  ten.push_back(10);
  EXPECT_TRUE(std::isnan(stats::summarize(nine, true, boot).mean_ci.lo));
  EXPECT_TRUE(std::isnan(stats::summarize(nine, true, boot).median_ci.hi));
  EXPECT_LT(stats::summarize(ten, true, boot).mean_ci.lo, 5.5);
  // Nine pairs of which a wins every one by 1: no interval, so not "significant".
  const std::vector<double> b(9, 0.0);
  const stats::Paired p = stats::paired(b, nine, true, boot);
  EXPECT_EQ(p.a_wins, 9u);
  EXPECT_TRUE(std::isnan(p.ci.lo));
  EXPECT_FALSE(p.excludes_zero());
}

// Run a's and b's samples of one metric (NaN: no value) and statuses, paired.
stats::Paired pair_of(const std::string& metric, const std::vector<double>& a, const std::vector<double>& b,
                      const std::vector<std::string>& status_a, const std::vector<std::string>& status_b) {
  report::Report r;
  for (int k = 0; k < 2; ++k) {
    report::Run run;
    run.id = std::string(k ? "b" : "a") + "/p/step";
    run.status = "ok";
    report::SampleSet s;
    s.seed = 1;
    s.status = k ? status_b : status_a;
    s.metrics[metric] = k ? b : a;
    run.samples = s;
    r.runs.push_back(run);
  }
  report::summarize_samples(r);
  return r.pairs.at(0).metrics.at(metric);
}

TEST(MonteCarloReport, ASettledStepBeatsOneThatNeverSettlesAndAnOkSampleAFailedOne) {
  const double none = std::nan("");
  const std::vector<std::string> ok(7, "ok");
  std::vector<std::string> b_status = ok;
  b_status[5] = b_status[6] = "saturated";
  // Samples: defined (a wins), defined (b wins), a settles b not, b settles a not, neither
  // settles, b failed against a value, b failed against a step of a's that never settles.
  const stats::Paired p =
      pair_of("settling_time_s", {1, 3, 2, none, none, 4, none}, {2, 1, none, 5, none, 1, 1}, ok, b_status);
  EXPECT_EQ(p.n, 2u);  // the mean difference's pairs
  EXPECT_EQ(p.n_pairs, 7u);
  EXPECT_EQ(p.decided_by_missing, 5u);
  EXPECT_EQ(p.a_wins, 4u);  // 1 < 2, settled against never, ok against saturated twice
  EXPECT_EQ(p.b_wins, 2u);
  EXPECT_EQ(p.ties, 1u);    // neither settles
  EXPECT_DOUBLE_EQ(p.mean_diff, 0.5);
  // rmse_m's missing value ranks nothing against a value (that pair is left out), but an ok
  // sample still beats a failed one.
  const stats::Paired q = pair_of("rmse_m", {1, 3, 2, none, 1, 4, none}, {2, 1, 1, 5, 1, 1, 1}, ok, b_status);
  EXPECT_EQ(q.n_pairs, 6u);
  EXPECT_EQ(q.decided_by_missing, 2u);
  EXPECT_EQ(q.a_wins, 3u);  // 1 < 2, and both of b's failures
  EXPECT_EQ(q.b_wins, 2u);  // 3 > 1, 2 > 1
  EXPECT_EQ(q.ties, 1u);    // 1 = 1
  EXPECT_EQ(q.a_wins + q.b_wins + q.ties, q.n_pairs);
}

TEST(MonteCarloReport, AReaderRefusesWinsThatDoNotAddUpToThePairs) {
  nlohmann::json j = report::to_json(with_samples());
  EXPECT_EQ(j["pairs"][0]["metrics"]["rmse_m"]["n_pairs"], 3);  // two ok pairs and the tie of two failures
  EXPECT_EQ(j["pairs"][0]["metrics"]["rmse_m"]["decided_by_missing"], 1);
  j["pairs"][0]["metrics"]["rmse_m"]["decided_by_missing"] = 5;
  EXPECT_THROW(report::from_json(j, "mc.json"), std::exception);
}

TEST(MonteCarloReport, AReaderRefusesSamplesOfTheWrongLengthOrPairsOfUnknownRuns) {
  nlohmann::json j = report::to_json(with_samples());
  j["runs"][0]["samples"]["metrics"]["rmse_m"].push_back(1.0);
  try {
    report::from_json(j, "mc.json");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("samples.metrics.rmse_m: expected a list of 3 numbers"));
  }
  j = report::to_json(with_samples());
  j["pairs"][0]["b"] = "c/linear2/step";
  EXPECT_THROW(report::from_json(j, "mc.json"), std::runtime_error);
}

// A stranger's report cannot make the bootstrap of a merge or a compare allocate without
// bound: one sample past the bound is refused before any array is read; the bound itself is
// read (and every suite's samples are bounded by it).
TEST(MonteCarloReport, AReaderRefusesMoreSamplesThanARunMayHave) {
  constexpr std::size_t n = report::kMaxSamplesPerRun;
  nlohmann::json j = report::to_json(with_samples());
  nlohmann::json& s = j["runs"][0]["samples"];
  s["count"] = n;
  s["status"] = std::vector<std::string>(n, "ok");
  s["drawn"]["k"] = std::vector<double>(n, 1.0);
  s["metrics"]["rmse_m"] = std::vector<double>(n, 1e-9);
  s["aggregates"]["rmse_m"]["n_samples"] = n;  // an aggregate's counts agree with its run's
  EXPECT_EQ(report::from_json(j, "mc.json").runs[0].samples->status.size(), n);
  s["count"] = n + 1;
  s["status"].push_back("ok");
  try {
    report::from_json(j, "mc.json");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("samples.count: 10001, more than the 10000 a run may have"));
  }
}

}  // namespace
}  // namespace ctrlbench
