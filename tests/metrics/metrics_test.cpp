// Metrics on signals with known answers.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "metrics/metrics.hpp"
#include "references/waveforms.hpp"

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

TEST(Metrics, StepErrorAfterTheRiseAndAnAbsoluteSettlingBand) {
  // y = 2(1 − e^(−t/τ)) against r = 2: the output reaches 90 % at τ·ln 10, where |e| = 0.2,
  // the largest from then on; |e| = 2e^(−t/τ) leaves the ±2e-3 band last at τ·ln 1000.
  const double tau = 1e-3, dt = 1e-7;
  MetricsConfig c = step_config(2.0);
  c.step->band_m = 2e-3;
  const Metrics m = feed(c, 20 * tau, dt, [&](double t) { return 2.0 * (1 - std::exp(-t / tau)); },
                         [](double) { return 2.0; });
  EXPECT_EQ(m.at("max_abs_error_m"), 2.0);  // the initial error: what the step table did show
  EXPECT_NEAR(m.at("post_rise_max_abs_error_m"), 0.2, 0.2 * dt / tau);
  EXPECT_NEAR(m.at("settling_time_band_s"), tau * std::log(1000.0), 2 * dt);
  EXPECT_NEAR(m.at("settling_time_s"), tau * std::log(100.0), 2 * dt);  // the 1 % band, unchanged
  // Without a band there is no band metric.
  EXPECT_FALSE(feed(step_config(2.0), tau, dt, [](double) { return 0.0; }, [](double) { return 2.0; })
                   .count("settling_time_band_s"));
}

TEST(Metrics, ScanTakesTheCentralEightyPercentOfEveryWholeRamp) {
  // e = A on each ramp between 9.5 % and 90.5 % of it, 100·A at the turnarounds, 1000·A
  // before the first turnaround and 50·A on the last ramp, which the run cuts: RMS and max
  // are A only if exactly the central 80 % of the whole ramps are taken.
  const double f = 10.0, half = 0.5 / f, t_first = 0.25 / f, A = 1e-9, dt = 1e-6;
  const double T = t_first + 2.6 * half;
  MetricsConfig c;
  c.scan = ScanShape{t_first, half};
  auto e = [&](double t) {
    if (t < t_first) return 1000 * A;
    const double x = (t - t_first) / half;
    if (x >= 2) return 50 * A;
    const double frac = x - std::floor(x);
    return frac > 0.095 && frac < 0.905 ? (x < 1 ? A : -A) : 100 * A;
  };
  const Metrics m = feed(c, T, dt, e, [](double) { return 0.0; });
  EXPECT_NEAR(m.at("scan_rmse_m"), A, 1e-12 * A);
  EXPECT_EQ(m.at("scan_max_abs_error_m"), A);
  EXPECT_EQ(m.at("max_abs_error_m"), 1000 * A);  // the whole run's, for contrast
}

TEST(Metrics, TheTriangleDeclaresItsTurnarounds) {
  // The first turnaround is the peak, then one every half period: r is extremal there.
  const TriangleReference tri(80e-6, 10.0, 50e-6, 3.0);
  const ScanShape s = *tri.scan_shape();
  for (int k = 0; k < 5; ++k) {
    const double t = s.t_first + k * s.half_period;
    EXPECT_NEAR(tri.at(t).r, k % 2 ? 10e-6 : 90e-6, 1e-12) << k;
    EXPECT_NE(tri.at(t - 1e-4).rdot, tri.at(t + 1e-4).rdot);
  }
}

TEST(Metrics, HoldNoiseIsTheRmsAboutTheMeanAndThePeakToPeakOfTheHoldsSecondHalf) {
  // e = m + A·exp(−(t − t_start)/τ) + a·sin(2πft) after t_start, over 100 whole periods: the
  // second half (50 periods, from 0.06 s) is the settled window, where the slow approach's
  // tail (A = 5a, τ = 2 ms: e^−25 of it is left) is gone. About its mean: RMS a/√2, whatever
  // the offset m; peak-to-peak 2a. Before t_start, e = 1 (the settle) counts for neither.
  const double mean = 0.3e-9, a = 2e-9, tail = 5 * a, tau = 2e-3, f = 1e3, t_start = 0.01, dt = 1e-7;
  MetricsConfig c;
  c.hold = HoldShape{t_start};
  const Metrics m = feed(c, t_start + 100 / f, dt, [&](double t) {
    return t < t_start ? 1.0 : mean + tail * std::exp(-(t - t_start) / tau) + a * std::sin(2 * kPi * f * t);
  }, [](double) { return 0.0; });
  EXPECT_NEAR(m.at("hold_noise_rms_m"), a / std::sqrt(2.0), 1e-6 * a);
  EXPECT_NEAR(m.at("hold_noise_pp_m"), 2 * a, 1e-6 * a);
  // The RMS of e over the whole window, offset and tail included, is rmse_m's and larger.
  EXPECT_GT(m.at("rmse_m"), 1.5 * m.at("hold_noise_rms_m"));
}

TEST(Metrics, ControlEffortIsTheRmsOfUAboutItsOperatingPoint) {
  // u = 49 V + b·sin(2πft) over 100 whole periods: u_rms_v is dominated by the 49 V, the
  // effort u_dev_rms_v is b/√2, to 1e-9 of b although b is 4e-7 of the operating point.
  const double u0 = 49.0, b = 2e-5, f = 1e3, dt = 1e-6;
  MetricsConfig c;
  c.dt_s = dt;
  c.rows = std::lround(0.1 / dt);
  MetricsAccumulator acc(c);
  for (long long i = 0; i < c.rows; ++i) acc.add(i * dt, 0, 0, u0 + b * std::sin(2 * kPi * f * (i * dt)), false);
  const Metrics m = acc.finish();
  EXPECT_NEAR(m.at("u_dev_rms_v"), b / std::sqrt(2.0), 1e-9 * b);
  EXPECT_NEAR(m.at("u_rms_v"), std::sqrt(u0 * u0 + b * b / 2), 1e-12 * u0);
}

TEST(Metrics, RowsBeforeTheWindowAreNotPartOfTheTest) {
  // An approach of 0.5 s with e = 1 and u = 100 V, then e = 1e-9 and u = 1 V: every metric
  // is the window's. The window's start is counted in rows, exactly.
  const double dt = 1e-3;
  MetricsConfig c;
  c.dt_s = dt;
  c.rows = 1000;
  c.window_start_s = 0.5;
  MetricsAccumulator acc(c);
  for (int i = 0; i < 1000; ++i) {
    const bool before = i < 500;
    acc.add(i * dt, 0.0, before ? 1.0 : 1e-9, before ? 100.0 : 1.0, false);
  }
  const Metrics m = acc.finish();
  EXPECT_NEAR(m.at("rmse_m"), 1e-9, 1e-21);
  EXPECT_EQ(m.at("max_abs_error_m"), 1e-9);
  EXPECT_DOUBLE_EQ(m.at("time_at_max_s"), 0.5);
  EXPECT_EQ(m.at("u_max_abs_v"), 1.0);
  EXPECT_EQ(m.at("u_total_variation_v_per_s"), 0.0);
  EXPECT_NEAR(m.at("iae"), 500 * 1e-9 * dt, 1e-12 * 500 * 1e-9 * dt);
}

}  // namespace
}  // namespace ctrlbench
