// Measures of stability that a coarse grid cannot fool, on an integral controller and a
// lightly damped 750 Hz mode (the nanopositioner's first, ζ = 0.02), against the sampled
// loop's closed form:
//  - a stepped sine with a band of frequencies around the mode measures the closed-loop peak
//    that a log grid of 14 points from 5 Hz to 2 kHz steps over;
//  - a long hold's growth (hold_growth) finds the critical integral gain by bisection.
#include <cmath>
#include <complex>
#include <numbers>

#include <gtest/gtest.h>

#include "bench/builtins.hpp"
#include "metrics/metrics.hpp"
#include "sim/simulate.hpp"

namespace ctrlbench {
namespace {

using cd = std::complex<double>;

constexpr double kTs = 1e-5;
const double kW = 2 * std::numbers::pi * 750.0, kZeta = 0.02;
const double kA1 = 2 * kZeta * kW, kA0 = kW * kW, kB = kA0 * 1e-6;  // 1 µm/V at DC

// The loop gain per unit ki, H(z) = Ts/(1 − z⁻¹)·G(z), G the plant b/((s − p)(s − p̄)) under a
// zero-order hold by partial fractions (tests/metrics/frequency_response_test.cpp's closed form
// with complex poles).
cd loop_per_ki(double f) {
  const cd p1 = cd(-kZeta * kW, kW * std::sqrt(1 - kZeta * kZeta)), p2 = std::conj(p1);
  const cd zi = std::exp(cd(0, -2 * std::numbers::pi * f * kTs));
  const cd g = kB * (1.0 / (p1 * p2) + (1.0 - zi) / (p1 * (p1 - p2) * (1.0 - std::exp(p1 * kTs) * zi)) +
                     (1.0 - zi) / (p2 * (p2 - p1) * (1.0 - std::exp(p2 * kTs) * zi)));
  return kTs / (1.0 - zi) * g;
}

// The phase crossover (H real and negative) near the mode, by bisection on Im H.
double phase_crossover_hz() {
  double lo = 600, hi = 800;  // the phase falls through −180°: Im H < 0 below the crossover, > 0 above
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    (loop_per_ki(mid).imag() < 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double critical_ki() { return 1.0 / std::abs(loop_per_ki(phase_crossover_hz())); }

Metrics run(double ki, const std::string& reference, const nlohmann::json& params, bool* diverged = nullptr) {
  const Registries reg = builtin_registries();
  auto plant = reg.plants.create("linear2", {{"a1", kA1}, {"a0", kA0}, {"b", kB}});
  auto controller = reg.controllers.create("pid", {{"kp", 0.0}, {"ki", ki}, {"kd", 0.0}});
  auto ref = reg.references.create(reference, params);
  SimConfig sim;
  sim.dt_s = kTs;
  sim.decimation = 100000;
  MetricsAccumulator acc(metrics_config(*ref, kTs, step_count(sim, *ref)));
  const Trace trace = simulate(*plant, *controller, *ref, sim, &acc);
  if (diverged) *diverged = trace.diverged;
  return acc.finish();
}

TEST(StabilityMeasures, TheCrossoverIsBelowTheModeAndTheClosedFormIsConsistent) {
  const double f = phase_crossover_hz();
  EXPECT_GT(f, 700.0);
  EXPECT_LT(f, 760.0);
  EXPECT_NEAR(loop_per_ki(f).imag() / std::abs(loop_per_ki(f)), 0.0, 1e-12);
  EXPECT_LT(loop_per_ki(f).real(), 0.0);
}

// Growth from the approach's kick over a hold of 1 s: below 1 for a stable loop (its transient
// decays), above 1 past the limit. Bisection on it lands on the closed form's critical gain.
TEST(StabilityMeasures, AHoldsGrowthFindsTheCriticalIntegralGain) {
  const nlohmann::json hold = {{"level_m", 1e-6}, {"duration_s", 1.0}, {"approach_s", 0.005}};
  const double kc = critical_ki();
  double lo = 0.5 * kc, hi = 1.5 * kc;
  for (int i = 0; i < 14; ++i) {
    const double mid = 0.5 * (lo + hi);
    bool diverged = false;
    const Metrics m = run(mid, "hold", hold, &diverged);
    (diverged || !(m.at("hold_growth") < 1.0) ? hi : lo) = mid;
  }
  EXPECT_NEAR(0.5 * (lo + hi) / kc, 1.0, 0.01);
  EXPECT_LT(run(0.97 * kc, "hold", hold).at("hold_growth"), 1.0);
  // A loop far inside its limit settles to its last bits within the hold: round-off over
  // round-off is no growth (both spreads are held to 1e-9 of the reference's scale).
  EXPECT_DOUBLE_EQ(run(0.1 * kc, "hold", {{"level_m", 1e-6}, {"duration_s", 20.0}, {"approach_s", 0.005}}).at("hold_growth"),
                   1.0);
  EXPECT_GT(run(1.026 * kc, "hold", hold).at("hold_growth"), 1.0);  // the tuned gain: 2.6 % above
}

// At 80 % of the critical gain the closed loop peaks near the crossover; the log grid's
// neighbours there are 40 % apart and read a gain near 0 dB, a band of 0.5 Hz steps reads the peak.
TEST(StabilityMeasures, ABandAroundTheModeMeasuresThePeakALogGridStepsOver) {
  const double ki = 0.8 * critical_ki(), fc = phase_crossover_hz();
  double true_peak = 0;
  for (double f = fc - 20; f <= fc + 20; f += 0.01) {
    const cd l = ki * loop_per_ki(f);
    true_peak = std::max(true_peak, std::abs(l / (1.0 + l)));
  }
  const double true_db = 20 * std::log10(true_peak);
  nlohmann::json sweep = {{"peak_to_peak_m", 1e-8}, {"offset_m", 1e-6}, {"f_min_hz", 5.0},
                          {"f_max_hz", 2000.0},     {"points", 14},     {"settle_periods", 3},
                          {"settle_min_s", 0.2},    {"measure_periods", 20}, {"approach_s", 0.005}};
  const double coarse = run(ki, "stepped_sine", sweep).at("peak_gain_db");
  sweep["band_f_min_hz"] = fc - 20;
  sweep["band_f_max_hz"] = fc + 20;
  sweep["band_points"] = 81;
  const double banded = run(ki, "stepped_sine", sweep).at("peak_gain_db");
  std::printf("closed-loop peak at 0.8 critical gain: %.2f dB; log grid %.2f dB; with the band %.2f dB\n", true_db,
              coarse, banded);
  EXPECT_GT(true_db, 10.0);
  EXPECT_LT(coarse, true_db - 6.0);
  EXPECT_NEAR(banded, true_db, 1.0);
}

}  // namespace
}  // namespace ctrlbench
