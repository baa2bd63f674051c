// The Monte Carlo gate is quiet on noise and still sharp: no raw means compared when values
// are few, a share of samples judged by an exact test, every test corrected with the others.
#include <cmath>
#include <limits>
#include <string>

#include <boost/random/normal_distribution.hpp>
#include <gtest/gtest.h>

#include "../common/draws.hpp"
#include "../common/ok_run.hpp"
#include "compare/compare.hpp"

namespace ctrlbench::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kN = 200;

std::vector<double> normal(std::size_t n, double mean, double sd, std::uint64_t seed) {
  return ctrlbench::testing::draws(n, boost::random::normal_distribution<double>(mean, sd), seed);
}

// A Monte Carlo run of the given per-sample metrics, drawn with uncertainty seed `seed`.
Report mc_report(const std::map<std::string, std::vector<double>>& metrics, std::uint64_t seed) {
  Run r = testing::ok_run("pid");
  SampleSet s;
  s.seed = seed;
  s.status.assign(metrics.begin()->second.size(), "ok");
  s.drawn["k"] = normal(s.status.size(), 1.0, 0.05, seed);
  s.metrics = metrics;
  r.samples = s;
  Report out;
  out.runs.push_back(r);
  summarize_samples(out);
  return out;
}

// `v` with every sample from `first` on missing.
std::vector<double> defined_below(std::vector<double> v, std::size_t first) {
  for (std::size_t i = first; i < v.size(); ++i) v[i] = kNaN;
  return v;
}

// Metric m's name, "m0", "m1", ... (appended: GCC 12 sees a false overlap in "m" + std::string).
std::string metric(int m) {
  std::string name = "m";
  name.append(std::to_string(m));
  return name;
}

// A policy judging metrics m0, m1, ... as errors (lower is better) at `alpha`, corrected by `c`.
Policy policy(double alpha, stats::Correction c) {
  Policy p = Policy::parse(nlohmann::json{{"rules", {{{"metric", "m*"}, {"direction", "lower"}, {"alpha", alpha}}}}},
                           "test policy");
  p.correction = c;
  return p;
}

Comparison judge(const Report& a, const Report& b, const Policy& p = Policy::builtin()) {
  return compare(a, b, p, Scope::accuracy, false);
}

// Five settling times a side, 10 % apart: the old gate compared their means raw at 1e-6 and
// alarmed. Five values are no ground for a verdict; the shares with a value are equal.
TEST(QuietGate, FewValuesAreNeverComparedAsRawMeans) {
  const auto base = defined_below(normal(kN, 0.10, 0.001, 1), 5);
  const auto next = defined_below(normal(kN, 0.11, 0.001, 2), 5);
  for (const std::uint64_t next_seed : {7u, 8u}) {  // paired, then unpaired
    const Comparison c = judge(mc_report({{"settling_time_s", base}}, 7), mc_report({{"settling_time_s", next}}, next_seed));
    EXPECT_TRUE(c.changes.empty()) << next_seed;
    EXPECT_FALSE(c.regressed());
    EXPECT_EQ(c.too_few_values, 1u);
  }
}

// A step that stops settling on 30 of 200 plants, the rest unchanged: the share with a value
// falls, which Fisher's exact test (200/200 against 170/200, p = 5.75e-10 by SciPy) judges.
TEST(QuietGate, AStepThatStopsSettlingIsCaughtByTheShareWithAValue) {
  const auto base = normal(kN, 0.10, 0.01, 1);
  const Comparison c = judge(mc_report({{"settling_time_s", base}}, 7),
                             mc_report({{"settling_time_s", defined_below(base, 170)}}, 8));
  ASSERT_EQ(c.changes.size(), 1u);
  const Change& ch = c.changes[0];
  EXPECT_EQ(ch.metric, "settling_time_s (share of ok samples with a value)");
  EXPECT_EQ(ch.rule, AccuracyRule::fisher_exact);
  EXPECT_EQ(ch.verdict, Verdict::regressed);
  EXPECT_NEAR(ch.p_value / 5.750302264871046e-10, 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(ch.next, 0.85);
  EXPECT_GE(ch.p_adjusted, ch.p_value);
  // The same draws: McNemar's test over the 30 samples that lost their value.
  const Comparison paired = judge(mc_report({{"settling_time_s", base}}, 7),
                                  mc_report({{"settling_time_s", defined_below(base, 170)}}, 7));
  ASSERT_EQ(paired.changes.size(), 1u);
  EXPECT_EQ(paired.changes[0].rule, AccuracyRule::mcnemar_exact);
  EXPECT_NEAR(paired.changes[0].p_value, 2 * std::ldexp(1.0, -30), 1e-22);
}

constexpr int kMetrics = 60;

// Two independent Monte Carlo runs (uncertainty seeds 7 and 8) of kMetrics metrics m0, m1, ...,
// each normal of mean 1 and sd `sd` over kN samples; m0 of the second run has mean `m0_next`.
// Metric m of pair `pair` is drawn from seeds first + 1000·pair + 2m and one more.
struct RunPair {
  Report a, b;
};

RunPair run_pair(int pair, std::uint64_t first, double sd, double m0_next) {
  std::map<std::string, std::vector<double>> a, b;
  for (int m = 0; m < kMetrics; ++m) {
    const std::uint64_t seed = first + 1000 * pair + 2 * m;
    a[metric(m)] = normal(kN, 1.0, sd, seed);
    b[metric(m)] = normal(kN, m == 0 ? m0_next : 1.0, sd, seed + 1);
  }
  return {mc_report(a, 7), mc_report(b, 8)};
}

// Sixty metrics of one distribution, two independent runs of 200 samples, 20 times: at
// alpha = 0.01 per test about a dozen alarms would fire on noise; corrected together by Holm,
// the chance of any in a compare is at most 0.01 and none fires.
TEST(QuietGate, NoiseOverManyMetricsStaysQuietUnderHolm) {
  constexpr int kPairs = 20;
  int raw = 0, holm = 0;
  for (int pair = 0; pair < kPairs; ++pair) {
    const RunPair r = run_pair(pair, 0, 0.1, 1.0);
    raw += static_cast<int>(judge(r.a, r.b, policy(0.01, stats::Correction::none)).changes.size());
    const Comparison c = judge(r.a, r.b, policy(0.01, stats::Correction::holm));
    holm += static_cast<int>(c.changes.size());
    EXPECT_EQ(c.tests_by_rule.at("unpaired"), static_cast<std::size_t>(kMetrics));
    EXPECT_EQ(c.tests_by_rule.count("fisher_exact"), 0u);  // no failures on either side: no test that cannot reject
  }
  EXPECT_GE(raw, 5);  // about 20 · 60 · 0.01 = 12: the correction is what keeps the gate quiet
  EXPECT_EQ(holm, 0);
}

// The same sixty metrics with one of them 5 % worse (a CV of 8 % between plants, other
// plants on each side): Holm still finds it in at least 9 of 10 pairs, and nothing else.
TEST(QuietGate, AFivePercentDegradationAmongSixtyMetricsIsCaught) {
  constexpr int kPairs = 10;
  int caught = 0, others = 0;
  for (int pair = 0; pair < kPairs; ++pair) {
    const RunPair r = run_pair(pair, 5000, 0.08, 1.05);
    const Comparison c = judge(r.a, r.b, policy(0.01, stats::Correction::holm));
    for (const Change& ch : c.changes) (ch.metric == "m0" && ch.verdict == Verdict::regressed ? caught : others)++;
  }
  EXPECT_GE(caught, 9);
  EXPECT_EQ(others, 0);
}

// Five samples a run: no metric can be judged by its values, so the gate cannot judge the run
// and says so rather than pass it on its failure rate alone.
TEST(QuietGate, ARunOfFewerThanTenSamplesIsAProblemNotAPass) {
  const Comparison c = judge(mc_report({{"rmse_m", normal(5, 1e-8, 1e-9, 1)}}, 7),
                             mc_report({{"rmse_m", normal(5, 2e-8, 1e-9, 2)}}, 8));
  ASSERT_EQ(c.problems.size(), 2u);  // each side's
  EXPECT_NE(c.problems[0].find("has 5 samples, fewer than 10: no metric's values can be judged"), std::string::npos);
  EXPECT_TRUE(c.regressed());
}

// A metric's own tolerance is in its unit: an overshoot's abs_tol of 1 % must not hide that 30
// of 200 steps stopped having one.
TEST(QuietGate, AShareIsJudgedWithoutTheMetricsTolerance) {
  const auto base = normal(kN, 5.0, 0.5, 1);
  Policy p = Policy::parse(
      nlohmann::json{{"rules", {{{"metric", "overshoot_pct"}, {"direction", "lower"}, {"abs_tol", 1.0}}}}}, "p.json");
  const Comparison c = judge(mc_report({{"overshoot_pct", base}}, 7),
                             mc_report({{"overshoot_pct", defined_below(base, 170)}}, 8), p);
  ASSERT_EQ(c.changes.size(), 1u);
  EXPECT_EQ(c.changes[0].metric, "overshoot_pct (share of ok samples with a value)");
}

TEST(QuietGate, AMonteCarloRunAgainstASingleRunIsAProblemNotAVerdict) {
  Report mc = mc_report({{"rmse_m", normal(kN, 1e-8, 1e-9, 1)}}, 7), single = mc;
  single.runs[0].samples.reset();
  const Comparison c = judge(mc, single);
  ASSERT_EQ(c.problems.size(), 1u);
  EXPECT_NE(c.problems[0].find("a Monte Carlo run in the base, one plant in the other"), std::string::npos);
  EXPECT_TRUE(c.regressed());
}

TEST(QuietGate, APolicyNamesItsCorrectionOrIsRefused) {
  EXPECT_EQ(Policy::parse(nlohmann::json{{"correction", "bh"}}, "p.json").correction,
            stats::Correction::benjamini_hochberg);
  EXPECT_EQ(Policy::parse(nlohmann::json::object(), "p.json").correction, stats::Correction::holm);
  try {
    Policy::parse(nlohmann::json{{"correction", "bonferroni"}}, "p.json");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("p.json: correction: expected holm, bh or none, got \"bonferroni\""),
              std::string::npos);
  }
}

}  // namespace
}  // namespace ctrlbench::report
