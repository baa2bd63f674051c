// What makes the paper's controller what it is, tested by what the closed loop does rather
// than by re-typing its formula: the terminal term of eq. (10) takes e to zero in the finite
// time of eq. (7) where it dominates; the reaching law of eq. (11) takes s to zero along its
// closed form in the time of eq. (29); the observer of eq. (15)–(22) removes a bounded
// disturbance that the reaching law alone leaves in the tracking error.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "controller_fixtures.hpp"
#include "controllers/tsm_smdo.hpp"
#include "reaching_law.hpp"

namespace ctrlbench {
namespace {

// e = e0 + k0·∫e0 of the consistent reading, from the true trajectory of a trace recorded at
// every period (the integral summed as the controller sums it).
std::vector<double> surface_error(const Trace& tr, double Ts, double k0) {
  std::vector<double> e(tr.size());
  double integral = 0;
  for (std::size_t i = 0; i < tr.size(); ++i) {
    const double e0 = tr.y[i] - tr.r[i];
    integral += Ts * e0;
    e[i] = e0 + k0 * integral;
  }
  return e;
}

std::size_t row_at(const Trace& tr, double t, double Ts) {
  return std::min(tr.size() - 1, static_cast<std::size_t>(std::llround(t / Ts)));
}

TEST(TsmBehaviour, TerminalTermTakesTheSurfaceErrorToZeroInTheFiniteTimeOfEq7) {
  // In SI units the terminal term is tiny: μ·|e|^λ = 8e-6 m/s for e = 1 µm and Table 2's μ = 1,
  // against k0·e0 = 0.025 m/s, and eq. (7) gives T = 0.84 s. With μ = 1e4 it dominates and
  // T = 84 µs. The model is exact (linear2 with li2014's nominal coefficients, F_d = 0), so s
  // is held at zero within its sampled band (5.7e-5 m/s at 1 ns) and on the surface
  // ė = −μ·sig(e)^λ: |e|^(1−λ) falls on a straight line to zero at T, and e stays there.
  const double Ts = 1e-9, mu = 1e4;
  const TsmSmdoParams p;
  const double T = std::pow(1e-6, 1 - p.lambda) / (mu * (1 - p.lambda));
  const auto run = testing::run_loop("tsm", {{"mu", mu}}, "linear2", testing::nominal_li2014(), "step_1um", nullptr, Ts,
                                     1.5 * T);
  const std::vector<double> e = surface_error(run.trace, Ts, p.k0);
  const double e_start = e[0];  // −1 µm: s reaches zero within 40 ns, e has not moved yet
  ASSERT_NEAR(e_start, -1e-6, 1e-9);
  const double scale = std::pow(std::abs(e_start), 1 - p.lambda);
  for (double f : {0.1, 0.25, 0.5, 0.75}) {
    const double t = f * T;
    const double e_t = e[row_at(run.trace, t, Ts)];
    EXPECT_LT(e_t, 0.0) << "t = " << f << " T";  // approached from its own side, not crossed
    EXPECT_NEAR(std::pow(std::abs(e_t), 1 - p.lambda), testing::surface_abs_e_pow(e_start, mu, p.lambda, t),
                1e-3 * scale)
        << "t = " << f << " T";
  }
  double after = 0;
  for (std::size_t i = row_at(run.trace, 1.05 * T, Ts); i < e.size(); ++i) after = std::max(after, std::abs(e[i]));
  EXPECT_LE(after, 1e-6 * std::abs(e_start)) << "T " << T;

  // The same run with Table 2's μ = 1: e has not moved by 0.1 % in 1.5·T.
  const auto slow = testing::run_loop("tsm", nullptr, "linear2", testing::nominal_li2014(), "step_1um", nullptr, Ts,
                                      1.5 * T);
  const std::vector<double> e1 = surface_error(slow.trace, Ts, p.k0);
  EXPECT_NEAR(e1.back(), e1[0], 1e-3 * std::abs(e1[0]));
}

TEST(TsmBehaviour, SlidingVariableFollowsTheReachingLawToZeroAtTheTimeOfEq29) {
  // With the model exact, every term of ṡ but the reaching law cancels: s follows the closed
  // form of eq. (11) and reaches zero at eq. (29)'s T. Table 2's gains reach in ≈ 0.1 µs,
  // a few samples; k1 = 1e5, k2 = 1e3 take 56 µs, resolved by 5600 samples at 10 ns
  // (k1·Ts = 1e-3). A term of ṡ the control law forgets (the k0·ė0 of the consistent
  // reading is 25 % of k1·s near the end) bends the trajectory off the closed form.
  const double Ts = 1e-8, k1 = 1e5, k2 = 1e3;
  const TsmSmdoParams p;
  const auto run = testing::run_loop("tsm_smdo", {{"k1", k1}, {"k2", k2}}, "linear2", testing::nominal_li2014(),
                                     "step_1um", nullptr, Ts, 1e-4);
  const std::vector<double>& s = run.trace.probes[0];
  ASSERT_EQ(run.trace.probe_names[0], "s");
  const double s0 = s[0];
  const double T = testing::reaching_time(s0, k1, k2, p.rho);
  ASSERT_NEAR(T, 56.4e-6, 0.1e-6);
  double worst = 0, after = 0, t_zero = -1;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double t = run.trace.t[i];
    if (t < T) worst = std::max(worst, std::abs(s[i] - testing::reaching_law_s(s0, k1, k2, p.rho, t)));
    if (t > T) after = std::max(after, std::abs(s[i]));
    if (t_zero < 0 && s[i] * s0 <= 0) t_zero = t;
  }
  EXPECT_LE(worst, 2e-3 * std::abs(s0));
  EXPECT_GT(t_zero, 0.99 * T);
  EXPECT_LE(t_zero, T);
  EXPECT_LE(after, 1e-6 * std::abs(s0));
}

// The largest |y − r| from `from_s` on.
double max_error_after(const Trace& tr, double from_s) {
  double worst = 0;
  for (std::size_t i = 0; i < tr.size(); ++i) {
    if (tr.t[i] >= from_s) worst = std::max(worst, std::abs(tr.y[i] - tr.r[i]));
  }
  return worst;
}

TEST(TsmBehaviour, ObserverRemovesABoundedDisturbanceTheReachingLawAloneLeaves) {
  // F_d = 2 + 2·sin(2π·100 t) m/s², within the observer's D + ε = 5 (eq. 17), holding r = 0.
  // Without the observer, ṡ = −k1·s − k2·√|s|·sign(s) + F_d holds s near the equilibrium
  // k1·s + k2·√s = F_d, and the error follows ė0 + k0·e0 ≈ s: |e0| up to s_eq(4 m/s²)/k0.
  // With it, F̂ = v_eq follows F_d and s, and with it e0, stays at zero. Table 2's gains
  // (k1 = k2 = 1.5e7) leave only s_eq ≈ 7e-14 m/s, so the test takes k1 = 1e5, k2 = 1e3,
  // where s_eq = 9.4e-6 m/s, and τ = 0.1 ms so that F̂ follows 100 Hz (eq. 20: a lag of ωτ).
  const double Ts = 1e-7, k1 = 1e5, k2 = 1e3, tau = 1e-4;
  nlohmann::json plant = testing::nominal_li2014(2.0);
  plant["dist_sine_m_s2"] = 2.0;
  plant["dist_sine_hz"] = 100.0;
  const nlohmann::json hold_zero = {{"amplitude_m", 0.0}, {"duration_s", 2e-2}};
  const auto tsm = testing::run_loop("tsm", {{"k1", k1}, {"k2", k2}}, "linear2", plant, "step", hold_zero, Ts);
  const auto smdo =
      testing::run_loop("tsm_smdo", {{"k1", k1}, {"k2", k2}, {"tau", tau}}, "linear2", plant, "step", hold_zero, Ts);
  const TsmSmdoParams p;
  const double sq = (-k2 + std::sqrt(k2 * k2 + 4 * k1 * 4.0)) / (2 * k1);  // √s_eq for F_d = 4
  const double bound = sq * sq / p.k0;
  // Over the second half (100 periods of τ): the TSM's error is the reaching law's
  // equilibrium, the TSM+SMDO's a hundred times smaller.
  const double e_tsm = max_error_after(tsm.trace, 1e-2), e_smdo = max_error_after(smdo.trace, 1e-2);
  EXPECT_LE(e_tsm, bound);
  EXPECT_GE(e_tsm, 0.5 * bound);
  EXPECT_LE(e_smdo, 1e-2 * e_tsm) << "TSM " << e_tsm;
  // F̂ is the disturbance, within twice the lag of the low-pass: ωτ·2 m/s² = 0.13 m/s² at 100 Hz.
  const auto* c = dynamic_cast<const TsmSmdo*>(smdo.controller.get());
  ASSERT_NE(c, nullptr);
  const double t_end = smdo.trace.t.back() + Ts;  // F̂ as the last step left it
  const double fd_end = 2.0 + 2.0 * std::sin(2 * std::numbers::pi * 100.0 * t_end);
  EXPECT_NEAR(c->disturbance_estimate(), fd_end, 2 * (2 * std::numbers::pi * 100.0 * tau) * 2.0);
}

}  // namespace
}  // namespace ctrlbench
