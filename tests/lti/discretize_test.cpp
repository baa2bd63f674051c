// Each method against its closed form on systems small enough to work by hand, and the
// balanced exponential against the plant's own scaled one (plants/zoh_discretization.hpp) on
// li2014's stiff literal reading. (The oracle tests against SciPy and Octave are
// tests/lti/oracle_test.cpp.)
#include <cmath>
#include <complex>
#include <numbers>

#include <gtest/gtest.h>

#include "lti/conversions.hpp"
#include "lti/discretize.hpp"
#include "lti/expm_balanced.hpp"
#include "lti/frequency_response.hpp"
#include "plants/zoh_discretization.hpp"

namespace ctrlbench::lti {
namespace {

using Complex = std::complex<double>;

StateSpace ss_of(const Zpk& z) { return to_state_space(z); }

double relative(Complex got, Complex want) { return std::abs(got - want) / std::abs(want); }

// Points on the unit circle between DC and Nyquist, away from z = 1.
std::vector<Complex> circle_points() {
  std::vector<Complex> out;
  for (double w : {0.01, 0.1, 0.5, 1.0, 2.0, 3.0}) out.push_back(std::polar(1.0, w));
  return out;
}

TEST(Discretize, ZohOfAFirstOrderLagIsItsStepInvariantForm) {
  const double a = 300.0, T = 1e-3;
  const StateSpace d = c2d_zoh(ss_of({{}, {Complex(-a, 0)}, a}), T);
  const double p = std::exp(-a * T);
  for (Complex z : circle_points()) EXPECT_LT(relative(evaluate(d, z), (1.0 - p) / (z - p)), 1e-13);
}

TEST(Discretize, FohOfAnIntegratorIsTheTrapezoid) {
  const double T = 2e-4;
  const StateSpace d = c2d_foh(ss_of({{}, {Complex(0, 0)}, 1.0}), T);
  for (Complex z : circle_points()) EXPECT_LT(relative(evaluate(d, z), T / 2.0 * (z + 1.0) / (z - 1.0)), 1e-12);
}

TEST(Discretize, TustinSubstitutesAndPrewarpIsExactAtItsFrequency) {
  const Zpk c{{Complex(-50, 0)}, {Complex(-20, 300), Complex(-20, -300), Complex(-900, 0)}, 4e4};
  const double T = 1e-3;
  const StateSpace d = c2d_tustin(ss_of(c), T);
  for (Complex z : circle_points()) {
    EXPECT_LT(relative(evaluate(d, z), evaluate(c, 2.0 / T * (z - 1.0) / (z + 1.0))), 1e-12);
  }
  const double w0 = 2.0 * std::numbers::pi * 200.0;
  const StateSpace warped = c2d_tustin(ss_of(c), T, w0);
  EXPECT_LT(relative(evaluate(warped, std::polar(1.0, w0 * T)), evaluate(c, Complex(0, w0))), 1e-12);
  // Plain tustin is off there by its frequency warping.
  EXPECT_GT(relative(evaluate(d, std::polar(1.0, w0 * T)), evaluate(c, Complex(0, w0))), 1e-3);
}

TEST(Discretize, MatchedMapsPolesAndZerosAndKeepsTheDcGain) {
  const double T = 1e-3;
  const Zpk c{{Complex(-5, 0)}, {Complex(-40, 0), Complex(-40, 0), Complex(-7, 0)}, 30.0};
  const Zpk d = c2d_matched(c, T);
  ASSERT_EQ(d.poles.size(), 3u);
  ASSERT_EQ(d.zeros.size(), 2u);  // the finite zero, and one of the two at infinity at z = −1
  EXPECT_DOUBLE_EQ(d.zeros[0].real(), std::exp(-5 * T));
  EXPECT_DOUBLE_EQ(d.zeros[1].real(), -1.0);
  EXPECT_DOUBLE_EQ(d.poles[0].real(), std::exp(-40 * T));
  EXPECT_LT(relative(evaluate(d, 1.0), evaluate(c, 0.0)), 1e-13);
  // With an integrator the gain is matched at 0.1/T instead (Octave's c2d).
  const Zpk ci{{}, {Complex(0, 0), Complex(-40, 0)}, 30.0};
  const Zpk di = c2d_matched(ci, T);
  EXPECT_LT(relative(evaluate(di, std::exp(0.1)), evaluate(ci, 0.1 / T)), 1e-13);
}

TEST(Discretize, BalancedExponentialIsAccurateOnTheStiffLiteralReading) {
  // Table 1 read literally: a1 ≈ 3.0e10 1/s, a0 ≈ 1.5e12 1/s² (docs/li2014.md); the plant's
  // own discretization is scaled by hand for it.
  for (const auto& [a1, a0] : {std::pair{1.2315e4, 1.2225e6}, std::pair{3.0e10, 1.5e12}}) {
    const double T = 1e-8;
    StateSpace c;
    c.a = Eigen::MatrixXd{{0.0, 1.0}, {-a0, -a1}};
    c.b = Eigen::MatrixXd{{0.0}, {1.0}};
    c.c = Eigen::MatrixXd{{1.0, 0.0}};
    c.d = Eigen::MatrixXd::Zero(1, 1);
    const StateSpace d = c2d_zoh(c, T);
    const ZohDiscretization want = discretize_zoh(a1, a0, T);
    for (int i = 0; i < 2; ++i) {
      EXPECT_NEAR(d.b(i, 0), want.gamma(i), 1e-10 * std::abs(want.gamma(i))) << a1 << " gamma " << i;
      for (int j = 0; j < 2; ++j) {
        EXPECT_NEAR(d.a(i, j), want.phi(i, j), 1e-10 * std::abs(want.phi(i, j)) + 1e-300) << a1 << " phi " << i << j;
      }
    }
  }
}

}  // namespace
}  // namespace ctrlbench::lti
