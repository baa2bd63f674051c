// The matrix-exponential discretisation against the closed form from the poles.
#include <cmath>

#include <gtest/gtest.h>

#include "plants/zoh_discretization.hpp"

namespace ctrlbench {
namespace {

// Φ and Γ of ẍ + a1ẋ + a0x = w for two real poles, in long double: Φ = c0·I + c1·A with
// c0 = (p1·e^(p2T) − p2·e^(p1T))/(p1 − p2), c1 = (e^(p1T) − e^(p2T))/(p1 − p2), and
// Γ = A⁻¹(Φ − I)·[0; 1].
ZohDiscretization closed_form(double a1, double a0, double T) {
  using L = long double;
  const L disc = std::sqrt(static_cast<L>(a1) * a1 / 4 - static_cast<L>(a0));
  const L p2 = -static_cast<L>(a1) / 2 - disc;
  const L p1 = static_cast<L>(a0) / p2;  // the slow pole without cancellation
  const L e1 = std::exp(p1 * T), e2 = std::exp(p2 * T);
  const L c0 = (p1 * e2 - p2 * e1) / (p1 - p2);
  const L c1 = (e1 - e2) / (p1 - p2);
  ZohDiscretization z;
  z.phi << static_cast<double>(c0), static_cast<double>(c1), static_cast<double>(-a0 * c1),
      static_cast<double>(c0 - a1 * c1);
  // Γ = [∫c1, c1]; ∫₀ᵀ c1 = (expm1(p1T)/p1 − expm1(p2T)/p2)/(p1 − p2) avoids the
  // cancellation of (1 − c0)/a0.
  const L g0 = (std::expm1(p1 * T) / p1 - std::expm1(p2 * T) / p2) / (p1 - p2);
  z.gamma << static_cast<double>(g0), static_cast<double>(c1);
  return z;
}

void expect_close(double a, double b, double rel) { EXPECT_NEAR(a, b, rel * std::abs(b)) << a << " vs " << b; }

TEST(ZohDiscretization, MatchesThePolesClosedFormOnBothReadingsOfTable1) {
  const double xi = 1.2315e4, wn = 1.2225e6;
  struct Plant { double a1, a0; };
  for (const Plant p : {Plant{1.2315e4, 1.2225e6}, Plant{2 * xi * wn, wn * wn}}) {
    for (double T : {1e-9, 1e-8, 1e-7, 1e-6}) {
      const auto z = discretize_zoh(p.a1, p.a0, T);
      const auto c = closed_form(p.a1, p.a0, T);
      SCOPED_TRACE("a1 = " + std::to_string(p.a1) + ", T = " + std::to_string(T));
      expect_close(z.phi(0, 0), c.phi(0, 0), 1e-12);
      expect_close(z.phi(0, 1), c.phi(0, 1), 1e-12);
      expect_close(z.phi(1, 0), c.phi(1, 0), 1e-12);
      expect_close(z.gamma(1), c.gamma(1), 1e-12);
      expect_close(z.gamma(0), c.gamma(0), 1e-12);
    }
  }
}

TEST(ZohDiscretization, SineMapOfAZeroFrequencyIsTheStepMap) {
  // sin(θ + 0·τ) is the constant sin θ, so the map's first column is Γ.
  const auto z = discretize_zoh(3e3, 4e6, 1e-5);
  const auto s = sine_input_map(3e3, 4e6, 0.0, 1e-5);
  expect_close(s(0, 0), z.gamma(0), 1e-13);
  expect_close(s(1, 0), z.gamma(1), 1e-13);
  EXPECT_EQ(s(0, 1), 0.0);
}

}  // namespace
}  // namespace ctrlbench
