// Bouc-Wen hysteresis, eq. (31), under a zero-order-hold input.
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/config_error.hpp"
#include "plants/bouc_wen.hpp"
#include "plants/exp_ratios.hpp"

namespace ctrlbench {
namespace {

const BoucWenParams kTable1{};  // Table 1 with d = k

// h along u_i = (U/2)(1 − cos 2π i/N), i = 0 … periods·N.
std::vector<double> h_along_cosine(const BoucWen& bw, double U, int per_period, int periods) {
  std::vector<double> h(1, 0.0);
  double u_prev = 0.0;
  for (int i = 1; i <= per_period * periods; ++i) {
    const double u = U / 2 * (1 - std::cos(2 * std::numbers::pi * i / per_period));
    h.push_back(bw.jump(h.back(), u - u_prev));
    u_prev = u;
  }
  return h;
}

TEST(BoucWen, JumpsComposeAlongAMonotonicInput) {
  // Rate independence in its exact form: one jump of a + b equals a jump of a then of b.
  const BoucWen bw(kTable1);
  for (double h0 : {-8e-6, -1e-7, 0.0, 3e-6, 9e-6}) {
    for (double a : {0.01, 0.7, 4.0}) {
      for (double b : {0.02, 1.3, 6.0}) {
        for (double s : {1.0, -1.0}) {
          const double once = bw.jump(h0, s * (a + b));
          const double twice = bw.jump(bw.jump(h0, s * a), s * b);
          EXPECT_NEAR(once, twice, 1e-13 * bw.bound()) << h0 << " " << a << " " << b << " " << s;
        }
      }
    }
  }
}

TEST(BoucWen, SameLoopAt1HzAnd10Hz) {
  // A 1 Hz and a 10 Hz input sampled at the same period: 10× fewer, larger increments at
  // 10 Hz. The law is rate independent, so h at equal input levels is the same.
  const BoucWen bw(kTable1);
  const double U = 10.0;
  const int n_slow = 100000;  // 1 Hz at Ts = 10 µs
  const int n_fast = 10000;   // 10 Hz at Ts = 10 µs
  const auto slow = h_along_cosine(bw, U, n_slow, 2);
  const auto fast = h_along_cosine(bw, U, n_fast, 2);
  for (int j = 0; j <= 2 * n_fast; j += 250) {
    EXPECT_NEAR(fast[j], slow[j * 10], 1e-12 * bw.bound()) << "sample " << j;
  }
}

TEST(BoucWen, HysteresisIsBoundedByAlphaDOverBetaPlusGamma) {
  const BoucWen bw(kTable1);
  const double bound = kTable1.alpha * kTable1.d / (kTable1.beta + kTable1.gamma);
  EXPECT_DOUBLE_EQ(bw.bound(), bound);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> du(-40.0, 40.0);
  double h = 0, peak = 0;
  for (int i = 0; i < 200000; ++i) {
    h = bw.jump(h, du(rng));
    peak = std::max(peak, std::abs(h));
  }
  EXPECT_LE(peak, bound);
  EXPECT_GT(peak, 0.99 * bound);  // large swings do reach the bound
}

TEST(BoucWen, LoopClosesAtTheContractionRate) {
  // Two trajectories of dh/dq = ±αd − βh ∓ γ|h| approach each other at a rate between
  // β − γ and β + γ per volt travelled: after each period of travel 2U the gap between
  // successive periods' end values shrinks by a factor in [e^(−2U(β+γ)), e^(−2U(β−γ))].
  const BoucWen bw(kTable1);
  const double U = 10.0;
  const int n = 2000;
  const auto h = h_along_cosine(bw, U, n, 5);
  std::vector<double> gap;
  for (int p = 1; p < 5; ++p) gap.push_back(std::abs(h[(p + 1) * n] - h[p * n]));
  for (std::size_t p = 1; p < gap.size(); ++p) {
    const double ratio = gap[p] / gap[p - 1];
    EXPECT_LE(ratio, std::exp(-2 * U * (kTable1.beta - kTable1.gamma)) * (1 + 1e-9));
    EXPECT_GE(ratio, std::exp(-2 * U * (kTable1.beta + kTable1.gamma)) * (1 - 1e-9));
  }
  EXPECT_GT(gap.front(), 0.0);  // the first period does start off the limit cycle
}

// The right-hand side of dh/dq has a kink at h = 0 (|h|), which costs the adaptive stepper
// accuracy when a jump crosses zero: 2e-9 of the bound there (2e-14 m), 1e-12 elsewhere.
double odeint_tolerance(const BoucWen& bw, double h, double h_after) {
  return (h * h_after <= 0 ? 2e-9 : 1e-12) * bw.bound();
}

TEST(BoucWen, ClosedFormAgreesWithOdeintInQ) {
  const BoucWen bw(kTable1);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> hs(-bw.bound(), bw.bound());
  std::uniform_real_distribution<double> dus(-30.0, 30.0);
  auto check = [&](double h, double du) {
    const double exact = bw.jump_closed_form(h, du);
    EXPECT_NEAR(exact, bw.jump_odeint(h, du), odeint_tolerance(bw, h, exact)) << "h " << h << " du " << du;
  };
  for (int i = 0; i < 500; ++i) check(hs(rng), dus(rng));
  // Small increments (the series branch of the closed form) and crossings of h = 0.
  for (double du : {1e-7, 3e-5, 1e-3, 0.0157, 0.0158}) {
    for (double h : {-bw.bound(), -1e-9, -1e-12, 0.0, 1e-9, 0.5 * bw.bound()}) {
      check(h, du);
      check(h, -du);
    }
  }
}

TEST(BoucWen, CrossesZeroWhereTheNegativeBranchSaysSo) {
  // On h < 0 with a rising input, dh/dq = αd − (β − γ)·h reaches 0 at q0 = ln(1 − c·h/(αd))/c.
  const BoucWen bw(kTable1);
  const double ad = kTable1.alpha * kTable1.d, c = kTable1.beta - kTable1.gamma;
  for (double h : {-9e-6, -1e-6, -1e-9}) {
    const double q0 = std::log(1 - c * h / ad) / c;
    EXPECT_NEAR(bw.jump(h, q0), 0.0, 1e-15 * bw.bound()) << h;
    EXPECT_NEAR(bw.jump(-h, -q0), 0.0, 1e-15 * bw.bound()) << h;
  }
}

TEST(BoucWen, ASaturatingIncrementEndsExactlyOnTheBound) {
  // Beyond saturating_increment() the shortcut returns ±bound; checked against the closed
  // form in long double (64-bit mantissa): within 1 ulp of the exact result at the threshold
  // (there the exact end is bound·(1 − 2^(−54)) at most below α·d/(β+γ), which itself may lie
  // up to half an ulp from its rounding), the same double far beyond it.
  const BoucWen bw(kTable1);
  // The constants as the plant holds them (rounded to double), the rest in long double.
  const long double ad = kTable1.alpha * kTable1.d;
  const long double cn = kTable1.beta - kTable1.gamma;
  const long double cp = kTable1.beta + kTable1.gamma;
  auto rise_ld = [&](long double h, long double q) {
    if (h < 0) {
      const long double q0 = std::log1p(-cn * h / ad) / cn;
      if (q <= q0) return ad / cn - (ad / cn - h) * std::exp(-cn * q);
      q -= q0;
      h = 0;
    }
    return ad / cp - (ad / cp - h) * std::exp(-cp * q);
  };
  const double b = bw.bound(), q_sat = bw.saturating_increment();
  EXPECT_GT(q_sat, kExpm1IsMinusOneBeyond / (kTable1.beta + kTable1.gamma));
  EXPECT_LT(q_sat, 1e3);
  for (double q : {q_sat * (1 + 1e-12), 1e3, 1.2e6, 1e12, std::numeric_limits<double>::infinity()}) {
    for (double h : {-b, -0.5 * b, -1e-12, 0.0, 1e-12, 0.5 * b, b}) {
      EXPECT_EQ(bw.jump(h, q), b) << "h " << h << " q " << q;
      EXPECT_EQ(bw.jump(-h, -q), -b) << "h " << h << " q " << q;
      if (!std::isfinite(q)) continue;
      const long double exact = rise_ld(h, q);
      if (q < 1e3) {
        EXPECT_LE(std::abs(exact - b), std::nextafter(b, 1.0) - b) << "h " << h << " q " << q;
      } else {
        EXPECT_EQ(static_cast<double>(exact), b) << "h " << h << " q " << q;
      }
    }
  }
  // Just below the threshold nothing is skipped: from −bound the end is still short of it.
  const double below = kExpm1IsMinusOneBeyond / (kTable1.beta + kTable1.gamma);
  EXPECT_LT(bw.jump(-b, below), b);
  EXPECT_NEAR(bw.jump(-b, below), bw.jump_odeint(-b, below), 1e-9 * b);
}

TEST(ExpRatios, Expm1IsExactlyMinusOneBeyondTheThreshold) {
  // The skip of exp_ratios.hpp is exact only if the libm agrees: −1 on and beyond 37.43
  // (densely near it, then log-uniformly to the largest double and at infinity) ...
  for (double x = kExpm1IsMinusOneBeyond; x < kExpm1IsMinusOneBeyond + 1e-12;
       x = std::nextafter(x, 100.0)) {
    ASSERT_EQ(std::expm1(-x), -1.0) << x;
  }
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> log10x(std::log10(kExpm1IsMinusOneBeyond), 308.0);
  for (int i = 0; i < 100000; ++i) {
    const double x = std::pow(10.0, log10x(rng));
    ASSERT_EQ(std::expm1(-x), -1.0) << x;
  }
  EXPECT_EQ(std::expm1(-std::numeric_limits<double>::infinity()), -1.0);
  // ... and the bound is tight: at 54·ln 2 − 1e-5 the result is the double above −1.
  EXPECT_EQ(std::expm1(-(54 * std::numbers::ln2 - 1e-5)), std::nextafter(-1.0, 0.0));
  EXPECT_EQ(std::expm1(-37.42), std::nextafter(-1.0, 0.0));
}

TEST(ExpRatios, SkippingExpm1GivesTheSameBits) {
  // one_minus_exp_ratio against its definition −expm1(−x)/x, bit for bit, on both sides of
  // the threshold and of the series branch.
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> log10x(-12.0, 12.0);
  for (int i = 0; i < 100000; ++i) {
    const double x = std::pow(10.0, log10x(rng));
    if (x < 1e-3) continue;  // the series branch, exact to rounding but not bitwise
    ASSERT_EQ(one_minus_exp_ratio(x), -std::expm1(-x) / x) << x;
  }
  EXPECT_EQ(one_minus_exp_ratio(std::numeric_limits<double>::infinity()), 0.0);
  EXPECT_TRUE(std::isnan(one_minus_exp_ratio(std::nan(""))));
}

TEST(BoucWen, GeneralOrderStaysBoundedAndComposes) {
  BoucWenParams p = kTable1;
  p.n = 2.0;
  p.beta = 5e4;   // 1/(V·m) so that β·|h|ⁿ is comparable to α·d at micrometres
  p.gamma = 3e4;
  const BoucWen bw(p);
  EXPECT_FALSE(bw.closed_form());
  EXPECT_NEAR(bw.bound(), std::sqrt(p.alpha * p.d / (p.beta + p.gamma)), 1e-18);
  double h = 0;
  for (int i = 0; i < 200; ++i) {
    h = bw.jump(h, i % 2 ? -25.0 : 25.0);
    EXPECT_LE(std::abs(h), bw.bound() * (1 + 1e-9));
  }
  EXPECT_NEAR(bw.jump(1e-4, 3.0), bw.jump(bw.jump(1e-4, 1.0), 2.0), 1e-9 * bw.bound());
}

TEST(BoucWen, InvalidParametersNameTheField) {
  BoucWenParams p = kTable1;
  p.alpha = -0.1;
  try {
    BoucWen bw(p);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "bouc_wen.alpha = -0.1 is outside the allowed range (0, inf)");
  }
  p = kTable1;
  p.gamma = 0.05;
  EXPECT_THROW(BoucWen{p}, ConfigError);
  p = kTable1;
  p.n = std::nan("");
  EXPECT_THROW(BoucWen{p}, ConfigError);
}

}  // namespace
}  // namespace ctrlbench
