// TSM+SMDO, eq. (9)–(22), in the consistent reading.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "../common/ulps_apart.hpp"
#include "controller_fixtures.hpp"
#include "controllers/terminal_powers.hpp"
#include "controllers/tsm_smdo.hpp"
#include "reaching_law.hpp"

namespace ctrlbench {
namespace {

constexpr double kTs = 1e-8;

using testing::quasi_sliding_band;
using testing::reaching_time;

TEST(TsmSmdo, SlidingVariableReachesItsBandWithinTheReachingTimeOfEq29) {
  // Nominal linear plant, F_d = 0: the model is exact, so only the reaching law acts on s.
  const double Ts = 1e-9;
  const auto run = testing::run_loop("tsm_smdo", nullptr, "linear2", testing::nominal_li2014(), "step_1um",
                                     nullptr, Ts, 2e-5);
  const auto& s = run.trace.probes[0];
  ASSERT_EQ(run.trace.probe_names[0], "s");
  const TsmSmdoParams p;
  const double s0 = s[0];
  const double t_reach = reaching_time(s0, p.k1, p.k2, p.rho);
  const double band = quasi_sliding_band(p.k1, p.k2, Ts);
  double worst = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (run.trace.t[i] > t_reach + 2 * Ts) worst = std::max(worst, std::abs(s[i]));
  }
  EXPECT_GT(std::abs(s0), 100 * band);  // the test starts far outside the band
  EXPECT_LE(worst, band * (1 + 1e-3)) << "s0 " << s0 << " T " << t_reach;
  EXPECT_NEAR(std::abs(s.back()), band, 1e-3 * band);
}

TEST(TsmSmdo, AtThePapersPeriodTheSlidingVariableCyclesAtTheSampledBand) {
  const double Ts = 1e-8;
  const auto run = testing::run_loop("tsm_smdo", nullptr, "linear2", testing::nominal_li2014(), "step_1um",
                                     nullptr, Ts, 1e-5);
  const auto& s = run.trace.probes[0];
  const TsmSmdoParams p;
  const double band = quasi_sliding_band(p.k1, p.k2, Ts);
  EXPECT_NEAR(std::abs(s.back()), band, 1e-3 * band);
  EXPECT_LT(s.back() * s[s.size() - 2], 0.0);  // alternating sign: a period-2 cycle
}

TEST(TsmSmdo, ObserverEstimatesAConstantDisturbanceWithin2PercentAfter5Tau) {
  const double fd = 3.0;  // m/s², below D + ε = 5
  const TsmSmdoParams p;
  const auto run = testing::run_loop("tsm_smdo", nullptr, "linear2", testing::nominal_li2014(fd), "step_1um",
                                     nullptr, kTs, 5 * p.tau, 1000);
  ASSERT_EQ(run.trace.probe_names[3], "f_hat");
  const auto* c = dynamic_cast<const TsmSmdo*>(run.controller.get());
  ASSERT_NE(c, nullptr);
  EXPECT_NEAR(c->disturbance_estimate(), fd, 0.02 * fd);
  // σ (σ̇ = F_d − v) is held far tighter than s's sampled band (Remark 3: σ must converge
  // faster than s).
  EXPECT_LE(std::abs(c->observer_sliding_variable()), 1e-3 * quasi_sliding_band(p.k1, p.k2, kTs));
}

TEST(TsmSmdo, Li2014OneMicronStepSettlesWithUnderOnePercentOvershoot) {
  const auto run = testing::run_loop("tsm_smdo", nullptr, "li2014", nullptr, "step_1um", nullptr, kTs, 0.0, 10);
  ASSERT_FALSE(run.trace.diverged);
  const Metrics& m = run.metrics;
  ASSERT_FALSE(std::isnan(m.at("settling_time_s"))) << "never settled into the 1 % band";
  // The paper's Table 3 reports 1.40 ms and 0.50 %; an independent simulation of the
  // consistent reading settles in ≈ 0.18 ms with ≈ 0.04 % overshoot.
  EXPECT_NEAR(m.at("settling_time_s"), 0.18e-3, 0.02e-3);
  EXPECT_LT(m.at("overshoot_pct"), 1.0);
  EXPECT_LT(m.at("overshoot_pct"), 0.06);
  EXPECT_LT(std::abs(m.at("steady_state_error_m")), 1e-9);
}

TEST(TsmSmdo, AsPrintedVariantDoesNotSettleInFiveMilliseconds) {
  // e = e0 + k0·∬e0 makes e = 0 an undamped oscillation of e0 at √k0 ≈ 158 rad/s.
  const auto run = testing::run_loop("tsm_smdo", {{"variant", "as_printed"}}, "li2014", nullptr, "step_1um",
                                     nullptr, kTs, 0.0, 100);
  EXPECT_TRUE(std::isnan(run.metrics.at("settling_time_s")));
  EXPECT_GT(std::abs(run.metrics.at("steady_state_error_m")), 0.1e-6);
}

Sample sample(double y, double ydot, double r, double rdot) { return {0.0, y, ydot, r, rdot, 0.0}; }

TEST(TsmSmdo, FiniteAtZeroErrorWithNonzeroRate) {
  TsmSmdo c{TsmSmdoParams{}};
  NominalModel m{1.2315e4, 1.2225e6, 2.12, -std::numeric_limits<double>::infinity(),
                 std::numeric_limits<double>::infinity()};
  c.reset(m, kTs);
  // e0 = 0 and ∫e0 = 0, so e = 0 while ė = ė0 ≠ 0: eq. (14)'s guard Δ keeps |e|^(λ−1) finite.
  const double u = c.step(sample(1e-6, 1e-3, 1e-6, 0.0));
  EXPECT_TRUE(std::isfinite(u));
  EXPECT_TRUE(std::isfinite(c.sliding_variable()));
  c.reset(m, kTs);
  const double u0 = c.step(sample(0.0, 0.0, 0.0, 0.0));  // zero initial error
  EXPECT_EQ(u0, 0.0);
  for (int i = 0; i < 1000; ++i) ASSERT_TRUE(std::isfinite(c.step(sample(0.0, 0.0, 0.0, 0.0))));
}

// Eq. (22) written plainly, with three std::pow calls: what the shared powers must equal.
struct Plain {
  double u;
  double largest_term;  // the sum's largest addend, for the scale of rounding
};
Plain straightforward_u(const Sample& x, double integral, const TsmSmdoParams& p, const NominalModel& m,
                        double f_hat) {
  const double e0 = x.y - x.r, e0dot = x.ydot - x.rdot;
  const double e = e0 + p.k0 * integral, edot = e0dot + p.k0 * e0;
  const double s = edot + p.mu * sig(e, p.lambda);
  const double ebar = std::pow(std::max(std::abs(e), p.delta), p.lambda - 1) * edot;
  const double a = -m.a1 * x.ydot - m.a0 * x.y + p.k0 * e0dot + p.mu * p.lambda * ebar - x.rddot;
  const double terms[] = {m.a1 * x.ydot, m.a0 * x.y, p.k0 * e0dot, p.mu * p.lambda * ebar, x.rddot,
                          p.k1 * s, p.k2 * sig(s, p.rho), f_hat};
  double largest = 0;
  for (double t : terms) largest = std::max(largest, std::abs(t));
  return {(-a - p.k1 * s - p.k2 * sig(s, p.rho) - f_hat) / m.b, largest / std::abs(m.b)};
}

TEST(TsmSmdo, SharedPowersEqualTheStraightforwardFormula) {
  // Replay a closed loop through the controller and through the plain formula, for the
  // paper's ρ = ½ (square root) and a general ρ (pow).
  for (double rho : {0.5, 0.7}) {
    const auto& reg = testing::registries();
    auto plant = reg.plants.create("li2014", nullptr);
    auto ref = reg.references.create("sine_100hz", nullptr);
    TsmSmdoParams p;
    p.rho = rho;
    TsmSmdo c{p};
    plant->reset(kTs, 0);
    const NominalModel m = plant->nominal();
    c.reset(m, kTs);
    double integral = 0, worst_u = 0;
    for (int k = 0; k < 200000; ++k) {
      const RefPoint rp = ref->at(k * kTs);
      const Measurement meas = plant->measure();
      const Sample x{k * kTs, meas.y, meas.ydot, rp.r, rp.rdot, rp.rddot};
      integral += kTs * (x.y - x.r);
      const Plain plain = straightforward_u(x, integral, p, m, c.disturbance_estimate());
      const double u = c.step(x);
      // u sums terms far larger than itself; their rounding, not the powers, sets this scale.
      worst_u = std::max(worst_u, std::abs(u - plain.u) / std::max(std::abs(plain.u), plain.largest_term));
      plant->apply(u);
    }
    EXPECT_LE(worst_u, 1e-12) << "rho " << rho;
  }
}

TEST(TsmSmdo, TerminalPowersAreWithinAnUlpOrTwoOfThreePowCalls) {
  const double lambda = 0.85, delta = 1e-9, delta_pow = std::pow(delta, lambda - 1);
  const FixedPower pow_lambda(lambda), pow_rho(0.7);
  for (double e = 1e-13; e < 1e-3; e *= 1.37) {
    const TerminalPowers tp = terminal_powers(e, pow_lambda, delta, delta_pow);
    EXPECT_LE(testing::ulps_apart(tp.abs_pow_lambda, std::pow(e, lambda)), 1u) << e;
    // |e|^λ / |e|: one more rounding than a pow of its own.
    EXPECT_LE(testing::ulps_apart(tp.guarded_pow_lambda_m1, std::pow(std::max(e, delta), lambda - 1)), 2u) << e;
  }
  for (double s : {-0.3, -1e-7, 0.0, 2e-9, 0.04}) {
    EXPECT_EQ(reaching_power(s, nullptr), std::copysign(std::sqrt(std::abs(s)), s));
    EXPECT_LE(testing::ulps_apart(reaching_power(s, &pow_rho), sig(s, 0.7)), 1u) << s;
  }
}

}  // namespace
}  // namespace ctrlbench
