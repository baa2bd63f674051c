// Monte Carlo over plant uncertainty: the uncertainty block's validation, pinned draws, common
// random numbers across controllers, bit-identity across thread counts, the confidence
// interval's coverage and the paired verdicts.
#include <cmath>

#include <boost/math/distributions/binomial.hpp>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../common/test_controllers.hpp"
#include "bench/runner.hpp"
#include "framework/sensor.hpp"

namespace ctrlbench {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const Registries& registries() {
  static const Registries reg = testing::registries_with_test_controllers();
  return reg;
}

report::Report run(const nlohmann::json& j, unsigned threads) {
  const Suite s = parse_suite(j, "mc suite", registries());
  RunOptions opt;
  opt.threads = threads;
  opt.timing = false;
  Progress quiet(null_stream(), false);
  return run_suite(s, registries(), opt, quiet);
}

const report::Run& find(const report::Report& r, const std::string& id) {
  for (const auto& run : r.runs) {
    if (run.id == id) return run;
  }
  throw std::runtime_error("no run " + id);
}

// linear2 with a double pole at 1e4 rad/s, a step to 1 mm at t = 0 for 10 ms in periods of
// 0.1 ms: after 9 ms the transient is below e^-90 of it, so the steady-state error (the mean
// over the last 10 %) of a constant u is b·u/a0 − 1 mm.
constexpr double kA0 = 1e8;
constexpr double kStep = 1e-3;
nlohmann::json open_loop_suite(const nlohmann::json& controllers, const nlohmann::json& uncertainty) {
  return {{"name", "mc"},
          {"controllers", controllers},
          {"plants", {{{"name", "linear2"}, {"params", {{"a1", 2e4}, {"a0", kA0}, {"b", 2e5}}}}}},
          {"references", {{{"name", "step"}, {"label", "hold"}, {"params", {{"amplitude_m", kStep}, {"duration_s", 1e-2}}}}}},
          {"sim", {{"dt_s", 1e-4}}},
          {"uncertainty", uncertainty}};
}

void expect_refused(const nlohmann::json& uncertainty, const std::vector<std::string>& parts) {
  try {
    parse_suite(open_loop_suite({"constant_test"}, uncertainty), "mc.json", registries());
    ADD_FAILURE() << "accepted " << uncertainty.dump();
  } catch (const ConfigError& e) {
    for (const auto& p : parts) EXPECT_THAT(e.what(), HasSubstr(p)) << uncertainty.dump();
  }
}

TEST(MonteCarloSuite, UncertaintyIsValidatedNamingTheFieldTheValueAndTheBound) {
  expect_refused({{"samples", 4}, {"plant", {{"stiffness", {{"uniform_rel", {0.9, 1.1}}}}}}},
                 {"mc.json", "uncertainty.plant.stiffness", "declares no parameter stiffness"});
  expect_refused({{"samples", 4}, {"plant", {{"a0", {{"uniform", {-1.0, 2e8}}}}}}},
                 {"uncertainty.plant.a0", "a0 = -1", "(0, inf)"});
  expect_refused({{"samples", 4}, {"plant", {{"a0", {{"uniform_rel", {-0.5, 1.1}}}}}}}, {"a0 = -5e+07", "(0, inf)"});
  expect_refused({{"samples", 4}, {"plant", {{"delay_samples", {{"uniform", {0, 2}}}}}}},
                 {"delay_samples", "only numbers can be drawn"});
  expect_refused({{"samples", 4}, {"plant", {{"a0", {{"normal_rel", -0.1}}}}}}, {"normal_rel", "-0.1"});
  expect_refused({{"samples", 4}, {"plant", {{"a0", {{"uniform", {2e8, 1e8}}}}}}}, {"is not below hi"});
  expect_refused({{"samples", 4}, {"plant", {{"a0", {{"lognormal", 0.1}}}}}}, {"lognormal", "unknown form"});
  expect_refused({{"samples", 4}, {"plant", {{"dist_const_m_s2", {{"normal_rel", 0.1}}}}}},
                 {"dist_const_m_s2", "non-zero nominal"});
  expect_refused({{"samples", 0}}, {"uncertainty.samples", "[1, 10000]"});
  expect_refused({{"samples", 4}, {"sample", 7}}, {"uncertainty.sample", "unknown key"});
  expect_refused({{"samples", 4}, {"seed", -1}}, {"uncertainty.seed", "non-negative integer"});
}

TEST(MonteCarloSuite, TheReportSizeIsBoundedByCasesTimesSamples) {
  nlohmann::json j = open_loop_suite({"constant_test"}, {{"samples", 10000}});
  j["sim"]["seeds"] = nlohmann::json::array();
  for (int s = 0; s < 51; ++s) j["sim"]["seeds"].push_back(s);
  try {
    parse_suite(j, "mc.json", registries());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("uncertainty.samples"), HasSubstr("510000 sample runs"), HasSubstr("500000")));
  }
}

// Boost.Random's distributions are specified by Boost, not by the standard library: these
// numbers are the same with libstdc++ and libc++. A change here changes every Monte Carlo
// report.
TEST(MonteCarloDraws, AreTheSameOnEveryStandardLibrary) {
  const Suite s = parse_suite(
      open_loop_suite({"constant_test"}, {{"samples", 3}, {"seed", 7},
                                          {"plant", {{"a0", {{"normal_rel", 0.05}}}, {"b", {{"uniform", {1e5, 3e5}}}}}}}),
      "mc.json", registries());
  const auto& specs = registries().plants.get("linear2").specs;
  const nlohmann::json nominal = validate_params(specs, s.plants[0].params, "linear2").to_json();
  const auto d0 = draw_plant(*s.uncertainty, specs, nominal, 0);
  const auto d2 = draw_plant(*s.uncertainty, specs, nominal, 2);
  ASSERT_EQ(d0.size(), 2u);
  EXPECT_EQ(d0[0].first, "a0");
  EXPECT_EQ(d0[1].first, "b");
  EXPECT_DOUBLE_EQ(d0[0].second, 91351980.794959202);
  EXPECT_DOUBLE_EQ(d0[1].second, 270788.10813158471);
  EXPECT_DOUBLE_EQ(d2[0].second, 93591737.026036188);
  EXPECT_DOUBLE_EQ(d2[1].second, 254665.85154469358);
  // The sensor's noise: N(0, 1 m) through Boost.Random.
  SensorConfig c;
  c.noise_std_m = 1.0;
  Sensor sensor(c);
  sensor.reset(1e-4, noise_seed(*s.uncertainty, 0, 1));
  EXPECT_DOUBLE_EQ(sensor.measure(0, 0).y, 1.0004370349557803);
  EXPECT_DOUBLE_EQ(sensor.measure(0, 0).y, -1.6395487021093245);
}

TEST(MonteCarloRun, SampleIDrawsOnePlantAndOneNoiseForEveryController) {
  nlohmann::json j = open_loop_suite(
      {{{"name", "constant_test"}, {"label", "a"}}, {{"name", "constant_test"}, {"label", "b"}}, "model_scaled_test"},
      {{"samples", 12}, {"seed", 3}, {"plant", {{"b", {{"uniform_rel", {0.5, 1.5}}}}, {"noise_std_m", {{"uniform", {1e-9, 3e-9}}}}}}});
  j["plants"][0]["params"]["noise_std_m"] = 2e-9;
  j["plants"][0]["params"]["velocity"] = "filtered_difference";
  const report::Report r = run(j, 2);
  ASSERT_EQ(r.runs.size(), 3u);
  const auto& a = *find(r, "a/linear2/hold").samples;
  const auto& b = *find(r, "b/linear2/hold").samples;
  const auto& m = *find(r, "model_scaled_test/linear2/hold").samples;
  ASSERT_EQ(a.status.size(), 12u);
  EXPECT_EQ(a.drawn, b.drawn);
  EXPECT_EQ(a.drawn, m.drawn);
  EXPECT_NE(a.drawn.at("b")[0], a.drawn.at("b")[1]);
  // Two instances of one controller on the same plants and noise: the same numbers, bit for bit.
  EXPECT_EQ(report::to_json(a).at("metrics"), report::to_json(b).at("metrics"));  // NaN as null: equal
  // The controller is built for the nominal b (2e5): its steady state follows the drawn b.
  for (std::size_t i = 0; i < 12; ++i) {
    EXPECT_NEAR(m.metrics.at("steady_state_error_m")[i], 1e-3 * a.drawn.at("b")[i] / 2e5 - kStep, 1e-15) << i;
  }
}

TEST(MonteCarloRun, OneAndTwoThreadsGiveBitIdenticalSamplesAggregatesAndPairs) {
  const nlohmann::json j = open_loop_suite(
      {"constant_test", {{"name", "constant_test"}, {"label", "double"}, {"params", {{"u_v", 2.0}}}}, "pid"},
      {{"samples", 16}, {"seed", 11}, {"plant", {{"a0", {{"normal_rel", 0.1}}}, {"b", {{"uniform_rel", {0.8, 1.2}}}}}}});
  const report::Report one = run(j, 1), two = run(j, 2);
  ASSERT_EQ(one.runs.size(), two.runs.size());
  for (std::size_t i = 0; i < one.runs.size(); ++i) {
    EXPECT_EQ(report::to_json(*one.runs[i].samples), report::to_json(*two.runs[i].samples)) << one.runs[i].id;
    EXPECT_EQ(report::to_json(one.runs[i]).at("metrics"), report::to_json(two.runs[i]).at("metrics"));
  }
  EXPECT_EQ(report::to_json(one).at("pairs"), report::to_json(two).at("pairs"));
}

TEST(MonteCarloPairs, IdenticalControllersTieAndAKnownAdvantageWinsWithACiExcludingZero) {
  const nlohmann::json j = open_loop_suite(
      {{{"name", "constant_test"}, {"label", "one"}},
       {{"name", "constant_test"}, {"label", "same"}},
       {{"name", "constant_test"}, {"label", "two"}, {"params", {{"u_v", 2.0}}}}},
      {{"samples", 30}, {"seed", 5}, {"plant", {{"b", {{"uniform_rel", {0.5, 1.5}}}}}}});
  const report::Report r = run(j, 2);
  ASSERT_EQ(r.pairs.size(), 3u);  // one-same, one-two, same-two
  const auto& tie = r.pairs[0];
  EXPECT_EQ(tie.a, "one/linear2/hold");
  EXPECT_EQ(tie.b, "same/linear2/hold");
  const stats::Paired& t = tie.metrics.at("steady_state_error_m");
  EXPECT_EQ(t.mean_diff, 0.0);
  EXPECT_EQ(t.ties, 30u);
  EXPECT_FALSE(t.excludes_zero());
  // e_ss = x − 1 mm with x = b·u/a0 ≥ 1 mm: u = 1 V leaves the smaller |e_ss| on every drawn
  // plant, by x of u = 1 V (|x − 1 mm| − |2x − 1 mm| = −x).
  const auto& win = r.pairs[1];
  EXPECT_EQ(win.b, "two/linear2/hold");
  const stats::Paired& w = win.metrics.at("steady_state_error_m");
  EXPECT_EQ(w.a_wins, 30u);
  EXPECT_TRUE(w.excludes_zero());
  EXPECT_LT(w.ci.hi, 0.0);
  const auto& b = find(r, "one/linear2/hold").samples->drawn.at("b");
  double mean_x = 0;
  for (double x : b) mean_x += x / kA0 / 30;
  EXPECT_NEAR(w.mean_diff, -mean_x, 1e-9 * mean_x);
  EXPECT_LE(w.ci.lo, w.mean_diff);
  EXPECT_GE(w.ci.hi, w.mean_diff);
}

// A closed loop that reads its sensor, with sensor noise on: two entries of one PID see the
// same drawn plant and the same noise in every sample (common random numbers), so every
// sample's metrics are bit-identical and every pair of every metric is a tie. The noise does
// reach the loop: without it the errors differ.
TEST(MonteCarloPairs, IdenticalControllersUnderSensorNoiseTieInEverySample) {
  nlohmann::json j = nlohmann::json::parse(R"({"name": "crn",
    "controllers": [
      {"name": "pid", "label": "one", "params": {"kp": 1, "ki": 0, "kd": 0.01, "derivative_filter_hz": 200}},
      {"name": "pid", "label": "same", "params": {"kp": 1, "ki": 0, "kd": 0.01, "derivative_filter_hz": 200}}],
    "plants": [{"name": "linear2", "params": {"a1": 1, "a0": 1, "b": 100, "noise_std_m": 1e-5}}],
    "references": [{"name": "step", "label": "step", "params": {"amplitude_m": 1e-3, "duration_s": 0.3}}],
    "sim": {"dt_s": 1e-3},
    "uncertainty": {"samples": 12, "seed": 4, "plant": {"b": {"uniform_rel": [0.8, 1.2]}}}})");
  const report::Report r = run(j, 2);
  const report::SampleSet& a = *find(r, "one/linear2/step").samples;
  const report::SampleSet& b = *find(r, "same/linear2/step").samples;
  EXPECT_EQ(report::to_json(a).at("metrics"), report::to_json(b).at("metrics"));
  ASSERT_EQ(r.pairs.size(), 1u);
  ASSERT_FALSE(r.pairs[0].metrics.empty());
  for (const auto& [metric, p] : r.pairs[0].metrics) {
    EXPECT_EQ(p.ties, p.n_pairs) << metric;
    EXPECT_EQ(p.a_wins + p.b_wins, 0u) << metric;
    if (p.n > 0) {
      EXPECT_EQ(p.mean_diff, 0.0) << metric;
    }
  }
  const stats::Paired& rmse = r.pairs[0].metrics.at("rmse_m");
  EXPECT_EQ(rmse.n_pairs, 12u);
  EXPECT_EQ(report::to_json(r.pairs[0]).at("metrics").at("rmse_m").at("a_win_rate"), 0.0);
  j["plants"][0]["params"]["noise_std_m"] = 0.0;
  const report::Report without_noise = run(j, 2);
  const report::SampleSet& quiet = *find(without_noise, "one/linear2/step").samples;
  for (std::size_t i = 0; i < 12; ++i) {
    EXPECT_NE(quiet.metrics.at("rmse_m")[i], a.metrics.at("rmse_m")[i]) << "sample " << i << ": the noise did not reach the loop";
  }
}

// e_ss = b·u/a0 − 1 mm with b uniform on [1e5, 3e5]: the mean is 2e5/a0 − 1 mm = 1 mm. Over 200 suites of 50
// samples (uncertainty seeds 0..199), the 95 % interval of the mean should cover it in about
// 190; the band is the binomial's central 99.9 % for p = 0.95 widened by the percentile
// bootstrap's known undercoverage at n = 50 (about one point: its interval is the plug-in
// ±1.96 s/√n without the t factor).
TEST(MonteCarloCi, CoversTheTrueMeanInAbout95PercentOfRepeatedSuites) {
  constexpr int kSuites = 200;
  const double truth = 2e5 / kA0 - kStep;
  int covered = 0, covered_median = 0;
  for (int seed = 0; seed < kSuites; ++seed) {
    const report::Report r = run(open_loop_suite({"constant_test"}, {{"samples", 50}, {"seed", seed},
                                                                     {"plant", {{"b", {{"uniform", {1e5, 3e5}}}}}}}),
                                 1);
    const stats::Summary& s = r.runs.at(0).samples->aggregates.at("steady_state_error_m");
    ASSERT_EQ(s.n, 50u);
    covered += s.mean_ci.lo <= truth && truth <= s.mean_ci.hi;
    covered_median += s.median_ci.lo <= truth && truth <= s.median_ci.hi;  // symmetric: median = mean
  }
  const boost::math::binomial_distribution<double> binomial(kSuites, 0.95);
  const double lo = boost::math::quantile(binomial, 0.0005) - 0.01 * kSuites;
  const double hi = boost::math::quantile(boost::math::complement(binomial, 0.0005));
  EXPECT_GE(covered, lo);
  EXPECT_LE(covered, hi);
  EXPECT_GE(covered_median, lo);
  EXPECT_LE(covered_median, hi);
}

}  // namespace
}  // namespace ctrlbench
