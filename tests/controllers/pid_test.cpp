#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "controller_fixtures.hpp"
#include "controllers/pid.hpp"

namespace ctrlbench {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Pid, MatchesItsDiscreteTransferFunction) {
  // C(q) = Kp + Ki·Ts/(1 − q) + Kd·(1 − q)/(a − Tf·q), q = z⁻¹, a = Tf + Ts. Over the common
  // denominator D(q) = (1 − q)(a − Tf·q): u·D = e·N with
  // N = Kp(1 − q)(a − Tf·q) + Ki·Ts(a − Tf·q) + Kd(1 − q)².
  const PidParams p{2.0, 3e4, 1e-4, 5e3, false};
  const double Ts = 1e-5;
  const double tf = 1 / (2 * std::numbers::pi * p.derivative_filter_hz);
  const double a = tf + Ts;
  const std::array<double, 3> d = {a, -(a + tf), tf};
  const std::array<double, 3> n = {p.kp * a + p.ki * Ts * a + p.kd,
                                   -p.kp * (a + tf) - p.ki * Ts * tf - 2 * p.kd,
                                   p.kp * tf + p.kd};
  Pid pid(p);
  pid.reset({0, 1, 1, -kInf, kInf}, Ts);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::array<double, 3> e{}, u{};  // e[0] = e_k, e[1] = e_{k−1}, ...
  double worst = 0, scale = 0;
  for (int k = 0; k < 5000; ++k) {
    e = {k == 0 ? 0.0 : noise(rng), e[0], e[1]};  // e[−1] = e[0] = 0: the TF's rest state
    const double got = pid.step({k * Ts, 0.0, 0.0, e[0], 0.0, 0.0});  // e = r − y = r
    const double want = (n[0] * e[0] + n[1] * e[1] + n[2] * e[2] - d[1] * u[0] - d[2] * u[1]) / d[0];
    u = {want, u[0], u[1]};
    worst = std::max(worst, std::abs(got - want));
    scale = std::max(scale, std::abs(want));
  }
  EXPECT_LE(worst, 1e-12 * scale);
}

TEST(Pid, AntiWindupFreezesTheIntegralAtTheLimit) {
  Pid pid({1.0, 100.0, 0.0, 1e3, false});
  pid.reset({0, 1, 1, -1.0, 1.0}, 1e-3);
  std::vector<double> probe(2);
  for (int k = 0; k < 1000; ++k) EXPECT_EQ(pid.step({k * 1e-3, 0.0, 0.0, 10.0, 0, 0}), 1.0);
  pid.probes(probe);
  // Without anti-windup the integral would be Ki·∫e = 100·10·1 s = 1000 V.
  EXPECT_LE(probe[0], 1.0);
  // Once the error reverses, the output leaves the limit at once.
  EXPECT_LT(pid.step({1.0, 0.0, 0.0, -0.5, 0, 0}), 1.0);
}

TEST(Pid, AntiWindupKeepsASaturatingStepFromOvershooting) {
  // A 4 µm step on li2014's linear part with the amplifier cut to 0..3 V (2.3 V hold the
  // step): the default PID asks for kilovolts and sits at 3 V for most of the rise.
  // Integrating all the while, the integral holds far more than the 2.3 V the end needs once
  // y arrives, and the output overshoots until it has unwound; frozen at the limit, it does not.
  nlohmann::json plant = testing::nominal_li2014();
  plant["u_min_v"] = 0.0;
  plant["u_max_v"] = 3.0;
  // The slow pole (−100 1/s) under 3 V takes ≈ 15 ms to reach 4 µm: a 50 ms run.
  const nlohmann::json step = {{"duration_s", 0.05}};
  const auto with = testing::run_loop("pid", nullptr, "linear2", plant, "step_4um", step, 1e-7, 0.0, 10);
  const auto without = testing::run_loop("pid", {{"anti_windup", false}}, "linear2", plant, "step_4um", step,
                                         1e-7, 0.0, 10);
  EXPECT_GT(with.metrics.at("saturation_fraction"), 0.02);
  EXPECT_GT(without.metrics.at("overshoot_pct"), 10.0);
  EXPECT_LT(with.metrics.at("overshoot_pct"), 0.2 * without.metrics.at("overshoot_pct"));
  EXPECT_LT(with.metrics.at("settling_time_s"), 0.03);  // settles at the plant's saturated pace
}

TEST(Pid, FeedforwardAloneInvertsAnExactModel) {
  // Kp = Ki = Kd = 0: u = (r̈ + a1·ṙ + a0·r)/b makes the nominal plant follow r up to the ZOH.
  const auto run = testing::run_loop("pid", {{"kp", 0.0}, {"ki", 0.0}, {"kd", 0.0}, {"feedforward", true}},
                                     "linear2", testing::nominal_li2014(), "sine", {{"offset_m", 0.0}, {"phase_rad", 0.0}},
                                     1e-7, 0.2);
  // The start: ẏ(0) = 0 ≠ ṙ(0) = 1.26e-4 m/s, a velocity error the plant's poles
  // (−100 and −12 215 1/s) turn into ≈ ṙ(0)/12 215 ≈ 1e-8 m, decaying at −100 1/s.
  EXPECT_LT(run.metrics.at("max_abs_error_m"), 1.2e-8);
  // After 0.1 s that is e^(−10)·1e-8 ≈ 5e-13; what is left is the ZOH's half-sample delay,
  // ṙ·Ts/2 ≤ 1.26e-4·5e-8 ≈ 6.3e-12 m.
  double late = 0;
  for (std::size_t i = 0; i < run.trace.size(); ++i) {
    if (run.trace.t[i] >= 0.1) late = std::max(late, std::abs(run.trace.y[i] - run.trace.r[i]));
  }
  EXPECT_LT(late, 1.3e-11);
}

TEST(Pid, Li2014StepSettlesAsDesigned) {
  // (s + ω)³ with ω = 5e4 rad/s: the default gains.
  const auto run = testing::run_loop("pid", nullptr, "li2014", nullptr, "step_1um", nullptr, 1e-8, 0.0, 10);
  EXPECT_NEAR(run.metrics.at("settling_time_s"), 0.18e-3, 0.02e-3);
  EXPECT_NEAR(run.metrics.at("overshoot_pct"), 24.5, 1.0);  // the PID's zeros: the price of the fast poles
}

}  // namespace
}  // namespace ctrlbench
