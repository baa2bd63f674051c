// Metrics on signals with known answers.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "bench/metrics.hpp"

namespace ctrlbench {
namespace {

constexpr double kPi = std::numbers::pi;

// Feeds y(t) against the reference r(t) over [0, T) at dt.
template <class Y, class R>
Metrics feed(const MetricsConfig& base, double T, double dt, Y y, R r, double u = 0.0) {
  MetricsConfig c = base;
  c.dt_s = dt;
  c.rows = std::lround(T / dt);
  MetricsAccumulator acc(c);
  for (long long i = 0; i < c.rows; ++i) {
    const double t = i * dt;
    acc.add(t, r(t), y(t), u, false);
  }
  return acc.finish();
}

MetricsConfig step_config(double height) {
  MetricsConfig c;
  c.step = StepShape{0.0, 0.0, height};
  return c;
}

TEST(Metrics, FirstOrderStepSettlesAtTauLn100AndRisesInTauLn9) {
  const double tau = 1e-3, dt = 1e-7;
  const Metrics m = feed(step_config(2.0), 20 * tau, dt, [&](double t) { return 2.0 * (1 - std::exp(-t / tau)); },
                         [](double) { return 2.0; });
  EXPECT_NEAR(m.at("settling_time_s"), tau * std::log(100.0), 2 * dt);
  EXPECT_NEAR(m.at("rise_time_s"), tau * std::log(9.0), 2 * dt);
  EXPECT_EQ(m.at("overshoot_pct"), 0.0);
  // Mean of −2·e^(−t/τ) over the last 10 %, [18τ, 20τ]: −(e^−18 − e^−20).
  EXPECT_NEAR(m.at("steady_state_error_m"), -(std::exp(-18.0) - std::exp(-20.0)), 1e-3 * std::exp(-18.0));
}

TEST(Metrics, SecondOrderOvershootIsExpOfMinusPiZetaOverRoot) {
  const double zeta = 0.5, wn = 2e3, dt = 1e-7;
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  auto y = [&](double t) { return 1 - std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta * wn / wd * std::sin(wd * t)); };
  const Metrics m = feed(step_config(1.0), 0.02, dt, y, [](double) { return 1.0; });
  EXPECT_NEAR(m.at("overshoot_pct"), 100 * std::exp(-kPi * zeta / std::sqrt(1 - zeta * zeta)), 1e-4);
  // The response leaves the 1 % band for the last time at t_s: |y(t_s) − 1| = 1 % within a
  // sample, and the envelope e^(−ζωt)/√(1−ζ²) bounds t_s from above.
  const double ts = m.at("settling_time_s");
  EXPECT_NEAR(std::abs(y(ts - dt) - 1), 0.01, 2 * wn * dt * 0.01 + 1e-6);
  EXPECT_LE(ts, std::log(100 / std::sqrt(1 - zeta * zeta)) / (zeta * wn));
}

TEST(Metrics, NeverSettlingStepIsNaNNotAbsent) {
  const Metrics m = feed(step_config(1.0), 1e-3, 1e-6, [](double) { return 0.5; }, [](double) { return 1.0; });
  ASSERT_TRUE(m.count("settling_time_s"));
  EXPECT_TRUE(std::isnan(m.at("settling_time_s")));
  EXPECT_TRUE(std::isnan(m.at("rise_time_s")));
}

TEST(Metrics, SineErrorRmsIsAmplitudeOverRoot2) {
  const double A = 3e-9, f = 50.0, dt = 1e-6;
  const Metrics m = feed(MetricsConfig{}, 2.0 / f, dt, [&](double t) { return A * std::sin(2 * kPi * f * t); },
                         [](double) { return 0.0; });
  EXPECT_NEAR(m.at("rmse_m"), A / std::sqrt(2.0), 1e-9 * A);
  EXPECT_NEAR(m.at("max_abs_error_m"), A, 1e-6 * A);
  EXPECT_FALSE(m.count("settling_time_s"));  // not a step: absent
  EXPECT_FALSE(m.count("stairs"));
}

TEST(Metrics, LargestErrorIsTheLargestMagnitudeEvenWhenItIsNegative) {
  // e = A·sin(ωt) − A/2 over one period: the largest |e| is 1.5·A, below r, at t = 3/(4f);
  // the largest signed e is only A/2.
  const double A = 2e-9, f = 100.0, dt = 1e-7;
  const Metrics m = feed(MetricsConfig{}, 1.0 / f, dt, [&](double t) { return A * std::sin(2 * kPi * f * t) - A / 2; },
                         [](double) { return 0.0; });
  EXPECT_NEAR(m.at("max_abs_error_m"), 1.5 * A, 1e-6 * A);
  EXPECT_NEAR(m.at("error_at_max_m"), -1.5 * A, 1e-6 * A);
  EXPECT_NEAR(m.at("time_at_max_s"), 0.75 / f, dt);
}

TEST(Metrics, RampIntegralsMatchTheirClosedForms) {
  // e = a·t over [0, T]: IAE = aT²/2, ISE = a²T³/3, ITAE = aT³/3 (rectangle sums: O(dt/T)).
  const double a = 2.0, T = 1.0, dt = 1e-6;
  const Metrics m = feed(MetricsConfig{}, T, dt, [&](double t) { return a * t; }, [](double) { return 0.0; });
  EXPECT_NEAR(m.at("iae"), a * T * T / 2, 2e-6 * a * T * T);
  EXPECT_NEAR(m.at("ise"), a * a * T * T * T / 3, 2e-6 * a * a);
  EXPECT_NEAR(m.at("itae"), a * T * T * T / 3, 2e-6 * a);
}

TEST(Metrics, ControlTotalVariationOfASquareWave) {
  // ±1 V switching every 1 ms for 10 ms: 9 jumps of 2 V over 10 ms = 1800 V/s.
  MetricsConfig c;
  c.dt_s = 1e-5;
  c.rows = 1000;
  MetricsAccumulator acc(c);
  for (int i = 0; i < 1000; ++i) acc.add(i * 1e-5, 0, 0, (i / 100) % 2 ? -1.0 : 1.0, i % 4 == 0);
  const Metrics m = acc.finish();
  EXPECT_NEAR(m.at("u_total_variation_v_per_s"), 1800.0, 1e-9);
  EXPECT_EQ(m.at("u_max_abs_v"), 1.0);
  EXPECT_EQ(m.at("u_rms_v"), 1.0);
  EXPECT_EQ(m.at("saturation_fraction"), 0.25);
}

TEST(Metrics, StaircaseOfFirstOrderStairs) {
  // Each stair is met by a first-order lag τ: per stair settling τ·ln 100, and the error is
  // within half a stair once e^(−t/τ) ≤ ½: a fraction 1 − τ·ln 2/dwell of the time.
  const double h = 1e-8, dwell = 0.01, tau = 2e-4, dt = 1e-6;
  const int count = 5;
  MetricsConfig c;
  c.staircase = StaircaseShape{h, dwell, count};
  auto r = [&](double t) { return h * (std::floor(t / dwell) + 1); };
  auto y = [&](double t) {
    const double k = std::floor(t / dwell);
    return h * k + h * (1 - std::exp(-(t - k * dwell) / tau));
  };
  const Metrics m = feed(c, count * dwell, dt, y, r);
  EXPECT_EQ(m.at("stairs"), count);
  EXPECT_EQ(m.at("stairs_settled"), count);
  EXPECT_NEAR(m.at("stair_settling_time_mean_s"), tau * std::log(100.0), 2 * dt);
  EXPECT_NEAR(m.at("stair_settling_time_max_s"), tau * std::log(100.0), 2 * dt);
  EXPECT_NEAR(m.at("within_half_stair_fraction"), 1 - tau * std::log(2.0) / dwell, 2 * dt / dwell);
  EXPECT_EQ(m.at("stair_overshoot_max_pct"), 0.0);
}

}  // namespace
}  // namespace ctrlbench
