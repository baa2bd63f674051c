// linear2 (eq. (3)) under a constant input against the closed-form step response.
#include <cmath>

#include <gtest/gtest.h>

#include "plant_fixtures.hpp"

namespace ctrlbench {
namespace {

// x(t) of ẍ + 2ζω ẋ + ω² x = ω²·k·u0 from rest.
double step_response(double zeta, double wn, double gain, double t) {
  const double xss = gain;
  if (zeta < 1.0) {
    const double wd = wn * std::sqrt(1 - zeta * zeta);
    return xss * (1 - std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta * wn / wd * std::sin(wd * t)));
  }
  const double r = wn * std::sqrt(zeta * zeta - 1);
  const double p1 = -zeta * wn + r;
  const double p2 = -zeta * wn - r;
  return xss * (1 + (p2 * std::exp(p1 * t) - p1 * std::exp(p2 * t)) / (p1 - p2));
}

struct Case {
  double zeta, wn, Ts;
  int steps;
};

class Linear2Step : public ::testing::TestWithParam<Case> {};

TEST_P(Linear2Step, MatchesClosedFormWithin1e9) {
  const Case c = GetParam();
  const double k = 2e-6;  // m/V
  const double u0 = 1.5;  // V
  auto plant = testing::make_plant("linear2", {{"xi", c.zeta}, {"wn", c.wn}, {"k", k}}, c.Ts);
  const double xss = k * u0;
  double worst = 0;
  for (int i = 1; i <= c.steps; ++i) {
    plant->apply(u0);
    const double expected = step_response(c.zeta, c.wn, xss, i * c.Ts);
    worst = std::max(worst, std::abs(plant->plant().position() - expected) / xss);
  }
  EXPECT_LE(worst, 1e-9) << "zeta " << c.zeta;
  // The run reached a good part of the final value, so the comparison saw the dynamics.
  EXPECT_GT(plant->plant().position(), 0.5 * xss);
}

INSTANTIATE_TEST_SUITE_P(
    DampingRatios, Linear2Step,
    ::testing::Values(Case{0.1, 2e3, 1e-5, 20000},     // lightly damped, 32 oscillations
                      Case{0.7, 1.2e4, 1e-6, 5000},    // well damped
                      Case{3.0, 1e3, 1e-5, 10000},     // overdamped
                      Case{50.0, 1e4, 1e-7, 100000}),  // overdamped and stiff (ratio 1e4)
    [](const auto& info) { return "case" + std::to_string(info.index); });

TEST(Linear2, CoefficientAndPhysicalFormsAgree) {
  const double zeta = 0.4, wn = 3e3, k = 1e-6, Ts = 1e-6;
  auto a = testing::make_plant("linear2", {{"xi", zeta}, {"wn", wn}, {"k", k}}, Ts);
  auto b = testing::make_plant("linear2", {{"a1", 2 * zeta * wn}, {"a0", wn * wn}, {"b", k * wn * wn}}, Ts);
  for (int i = 0; i < 1000; ++i) {
    a->apply(1.0);
    b->apply(1.0);
  }
  EXPECT_DOUBLE_EQ(a->plant().position(), b->plant().position());
  EXPECT_DOUBLE_EQ(a->nominal().b, k * wn * wn);
}

TEST(Linear2, ConstantDisturbanceShiftsTheEquilibrium) {
  // ẍ + a1ẋ + a0x = b·u + F_d: at rest x = (b·u + F_d)/a0.
  const double a1 = 2e3, a0 = 1e6, b = 2.0, fd = 3.0;
  auto p = testing::make_plant("linear2", {{"a1", a1}, {"a0", a0}, {"b", b}, {"dist_const_m_s2", fd}}, 1e-5);
  for (int i = 0; i < 20000; ++i) p->apply(0.5);
  EXPECT_NEAR(p->plant().position(), (b * 0.5 + fd) / a0, 1e-12 * (b * 0.5 + fd) / a0);
}

}  // namespace
}  // namespace ctrlbench
