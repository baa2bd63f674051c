// The closed-loop frequency response from a stepped sine, against the closed form of a linear
// plant under a linear controller: linear2 (li2014's nominal coefficients) under the PID.
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include <gtest/gtest.h>

#include "bench/builtins.hpp"
#include "controllers/pid.hpp"
#include "metrics/metrics.hpp"
#include "references/waveforms.hpp"
#include "sim/simulate.hpp"

namespace ctrlbench {
namespace {

using cd = std::complex<double>;

// The sampled loop's T(z) = C(z)·G(z)/(1 + C(z)·G(z)) at z = e^(jωTs), with
//  - G(z), the plant b/((s − p1)(s − p2)) under a zero-order hold, from partial fractions:
//    G(z) = b·[1/(p1·p2) + Σ_i (1 − z⁻¹)/(p_i·(p_i − p_j)·(1 − e^(p_i·Ts)·z⁻¹))],
//    (1 − z⁻¹)·Z{G(s)/s}, with no matrix exponential;
//  - C(z) = Kp + Ki·Ts/(1 − z⁻¹) + Kd·(1 − z⁻¹)/((Tf + Ts) − Tf·z⁻¹), controllers/pid.hpp.
// y_k is the position at t_k, before u_k is applied: y = T·r sample for sample.
cd closed_loop(double f, double Ts, double a1, double a0, double b, const PidParams& p) {
  const double disc = std::sqrt(a1 * a1 - 4 * a0);  // real poles for li2014's coefficients
  const double p1 = (-a1 + disc) / 2, p2 = (-a1 - disc) / 2;
  const cd zi = std::exp(cd(0, -2 * std::numbers::pi * f * Ts));  // z⁻¹
  const cd g = b * (1 / (p1 * p2) + (1.0 - zi) / (p1 * (p1 - p2) * (1.0 - std::exp(p1 * Ts) * zi)) +
                    (1.0 - zi) / (p2 * (p2 - p1) * (1.0 - std::exp(p2 * Ts) * zi)));
  const double tf = 1 / (2 * std::numbers::pi * p.derivative_filter_hz);
  const cd c = p.kp + p.ki * Ts / (1.0 - zi) + p.kd * (1.0 - zi) / ((tf + Ts) - tf * zi);
  return c * g / (1.0 + c * g);
}

TEST(FrequencyResponse, SteppedSineMatchesTheClosedLoopTransferFunction) {
  const double Ts = 1e-6, a1 = 1.2315e4, a0 = 1.2225e6, b = 1.7339e-6 * 1.2225e6;
  const PidParams pid;  // li2014's defaults: (s + 5e4)³, a resonant closed loop with its zeros
  const nlohmann::json sweep = {{"peak_to_peak_m", 1e-7}, {"offset_m", 2e-6}, {"f_min_hz", 300.0},
                                {"f_max_hz", 3e5},      {"points", 31},      {"settle_periods", 4},
                                {"settle_min_s", 1e-3}, {"measure_periods", 3}, {"approach_s", 1e-3}};
  const Registries reg = builtin_registries();
  auto plant = reg.plants.create("linear2", {{"a1", a1}, {"a0", a0}, {"b", b}});
  auto controller = reg.controllers.create("pid", nullptr);
  auto reference = reg.references.create("stepped_sine", sweep);
  SimConfig sim;
  sim.dt_s = Ts;
  sim.decimation = 1000;
  MetricsAccumulator acc(metrics_config(*reference, Ts, step_count(sim, *reference)));
  simulate(*plant, *controller, *reference, sim, &acc);

  const std::vector<FrequencyPoint> frf = acc.frequency_response();
  ASSERT_EQ(frf.size(), 31u);
  double peak = 0;
  for (const FrequencyPoint& p : frf) {
    const cd want = closed_loop(p.f_hz, Ts, a1, a0, b, pid);
    // What is left after the settle: the closed loop's slowest transient (the PID's zero
    // near the slow pole) at 1e-5 of the amplitude.
    EXPECT_NEAR(p.gain, std::abs(want), 1e-4 * std::abs(want)) << p.f_hz << " Hz";
    EXPECT_NEAR(p.phase_rad, std::arg(want), 1e-4) << p.f_hz << " Hz";
    peak = std::max(peak, std::abs(want));
  }
  // −3 dB of the closed form by bisection between the grid's neighbours that bracket it.
  std::size_t i = 1;
  while (i < frf.size() && std::abs(closed_loop(frf[i].f_hz, Ts, a1, a0, b, pid)) >= std::sqrt(0.5)) ++i;
  ASSERT_LT(i, frf.size());
  double lo = frf[i - 1].f_hz, hi = frf[i].f_hz;
  for (int k = 0; k < 60; ++k) {
    const double mid = std::sqrt(lo * hi);
    (std::abs(closed_loop(mid, Ts, a1, a0, b, pid)) >= std::sqrt(0.5) ? lo : hi) = mid;
  }
  const Metrics m = acc.finish();
  // The metric interpolates dB linearly in log f between grid points a tenth of a decade apart.
  EXPECT_NEAR(m.at("bandwidth_hz"), lo, 0.01 * lo);
  EXPECT_NEAR(m.at("peak_gain_db"), 20 * std::log10(peak), 1e-3);
  EXPECT_GT(m.at("peak_gain_db"), 1.0);  // the PID's zeros: a resonant loop, as its 24 % overshoot says
}

TEST(FrequencyResponse, SegmentsAreWholePeriodsAfterTheirSettle) {
  const SteppedSineReference s(1e-6, 5e-6, SteppedSineGrid{10.0, 1000.0, 3}, 2.0, 0.05, 4);
  const FrfShape shape = *s.frf_shape();
  ASSERT_EQ(shape.segments.size(), 3u);
  EXPECT_DOUBLE_EQ(shape.segments[1].f_hz, 100.0);
  // 10 Hz: 2 periods (0.2 s > 0.05 s) to settle; 100 Hz: 5 (0.05 s); 1 kHz: 50.
  EXPECT_DOUBLE_EQ(shape.segments[0].t_measure, 0.2);
  EXPECT_NEAR(shape.segments[1].t_measure - shape.segments[1].t_begin, 0.05, 1e-12);
  EXPECT_NEAR(shape.segments[2].t_measure - shape.segments[2].t_begin, 0.05, 1e-12);
  EXPECT_NEAR(shape.segments[2].t_end - shape.segments[2].t_measure, 4e-3, 1e-12);
  // r is continuous across the segments: each begins and ends at the offset.
  for (const FrfSegment& g : shape.segments) {
    EXPECT_NEAR(s.at(g.t_begin).r, 5e-6, 1e-15);
    EXPECT_NEAR(s.at(g.t_end - 1e-12).r, 5e-6, 1e-14);
  }
  EXPECT_DOUBLE_EQ(s.duration(), shape.segments[2].t_end);
}

// A band around a mode adds evenly spaced frequencies to the log grid, each frequency once;
// a band of two or more points needs two distinct ends.
TEST(FrequencyResponse, ABandAddsItsFrequenciesOnceEach) {
  const SteppedSineGrid grid{10.0, 1000.0, 3, 90.0, 110.0, 5};  // 90, 95, 100, 105, 110: 100 is on the grid
  const std::vector<double> f = grid.frequencies();
  ASSERT_EQ(f.size(), 7u);
  EXPECT_DOUBLE_EQ(f[0], 10.0);
  EXPECT_DOUBLE_EQ(f[1], 90.0);
  EXPECT_DOUBLE_EQ(f[3], 100.0);
  EXPECT_DOUBLE_EQ(f[6], 1000.0);
  EXPECT_TRUE(std::is_sorted(f.begin(), f.end()));
  const SteppedSineReference s(1e-6, 0.0, grid, 2.0, 0.0, 1);
  EXPECT_EQ(s.frf_shape()->segments.size(), 7u);
  EXPECT_THROW(SteppedSineReference(1e-6, 0.0, SteppedSineGrid{10.0, 1000.0, 3, 90.0, 90.0, 4}, 2.0, 0.0, 1),
               std::exception);
  EXPECT_EQ(SteppedSineGrid({10.0, 1000.0, 3, 90.0, 90.0, 1}).frequencies().size(), 4u);
}

}  // namespace
}  // namespace ctrlbench
