// FixedPower (controllers/fixed_power.hpp) against std::pow and against powl (64-bit
// mantissa, an independent reference for the exact value) over every binade of double.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "../common/ulps_apart.hpp"
#include "controllers/fixed_power.hpp"
#include "core/config_error.hpp"

namespace ctrlbench {
namespace {

// λ, ρ and λ − 1 across their ranges, with the ends and the paper's values (λ = 0.85, ρ = ½).
// Near 1, the largest table entry comes within a rounding of overflowing.
const std::vector<double> kExponents = {0.5000000001, 0.5, 0.6, 2.0 / 3.0, 0.75, 0.85, 0.9, 0.99, 0.9999999,
                                        1 - 1e-9, std::nextafter(1.0, 0.0), 0.3, 0.01, 1e-9, 0.0, -1e-9, -0.15,
                                        -0.25, -1.0 / 3.0, -0.5};

using testing::ulps_apart;

// |y − exact| in units of y's last place, where `exact` comes from powl.
double ulp_error(double y, long double exact) {
  const double ulp = std::ldexp(1.0, std::ilogb(static_cast<double>(exact)) - 52);
  return static_cast<double>(std::abs(static_cast<long double>(y) - exact)) / ulp;
}

// Mantissas of one binade [1, 2): both ends and random ones (fixed seed), and where `edges`,
// every table interval's first value and its predecessor (where the table index changes).
std::vector<double> mantissas(std::mt19937_64& rng, bool edges) {
  std::vector<double> m = {1.0, std::nextafter(2.0, 1.0)};
  for (int j = 1; edges && j < 128; ++j) {
    const double start = 1.0 + j / 128.0;
    m.push_back(start);
    m.push_back(std::nextafter(start, 1.0));
  }
  std::uniform_real_distribution<double> uniform(1.0, 2.0);
  for (int i = 0; i < 16; ++i) m.push_back(uniform(rng));
  return m;
}

struct Worst {
  std::uint64_t ulps_from_std_pow = 0;
  double ulp_error = 0;
  double x_at_ulp_error = 0;
};

// Every binade of the normals, each of the 64·32 (a, b) table pairs; the mantissa table's
// edges in every 64th binade and at both ends (its index does not depend on the binade).
Worst worst_over_normals(double p) {
  const FixedPower power(p);
  std::mt19937_64 rng(20261216);
  Worst w;
  for (int k = -1022; k <= 1023; ++k) {
    for (double m : mantissas(rng, k % 64 == 0 || k == -1022 || k == 1023)) {
      const double x = std::ldexp(m, k);
      const double y = power(x);
      EXPECT_TRUE(std::isfinite(y)) << "x " << x << " p " << p;
      w.ulps_from_std_pow = std::max(w.ulps_from_std_pow, ulps_apart(y, std::pow(x, p)));
      const double e = ulp_error(y, std::pow(static_cast<long double>(x), static_cast<long double>(p)));
      if (!(e <= w.ulp_error)) {  // a NaN too
        w.ulp_error = e;
        w.x_at_ulp_error = x;
      }
    }
  }
  return w;
}

TEST(FixedPower, EveryBinadeOfDoubleIsWithinItsBoundOfStdPowAndOfTheExactPower) {
  for (double p : kExponents) {
    const Worst w = worst_over_normals(p);
    EXPECT_LE(w.ulps_from_std_pow, static_cast<std::uint64_t>(FixedPower::kMaxUlpFromStdPow)) << "p " << p;
    // The derivation in controllers/fixed_power.hpp: one rounding of a sum exact to 1/16 ulp.
    EXPECT_LE(w.ulp_error, 0.57) << "p " << p << " x " << w.x_at_ulp_error;
    // The margins, for a reader of the test log.
    std::cout << std::setprecision(10) << "p " << p << ": at most " << w.ulps_from_std_pow << " ulp from std::pow, "
              << w.ulp_error << " ulp from powl\n";
  }
}

TEST(FixedPower, LambdaOfThePaperIsCorrectlyRoundedAlmostEverywhere) {
  // λ = 0.85 on a million random positive normals spread over all binades: the result is the
  // double nearest powl's in all but a few cases (each then within 0.57 ulp).
  const FixedPower power(0.85);
  std::mt19937_64 rng(15);
  std::uniform_int_distribution<std::uint64_t> bits(std::bit_cast<std::uint64_t>(std::numeric_limits<double>::min()),
                                                    std::bit_cast<std::uint64_t>(std::numeric_limits<double>::max()));
  int not_nearest = 0;
  constexpr int kDraws = 1'000'000;
  for (int i = 0; i < kDraws; ++i) {
    const double x = std::bit_cast<double>(bits(rng));
    const long double exact = std::pow(static_cast<long double>(x), static_cast<long double>(0.85));
    if (power(x) != static_cast<double>(exact)) ++not_nearest;
  }
  // 1089 with this seed and glibc's powl. Broken variants give more: one term fewer in the
  // series 4154, table entries of 18 bits (an inexact product) 2479.
  EXPECT_LT(not_nearest, 1500);
  std::cout << not_nearest << " of " << kDraws << " not the nearest double\n";
}

TEST(FixedPower, ZeroSubnormalsNegativesInfinityAndNanGiveStdPowsBits) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double specials[] = {0.0,  -0.0, std::numeric_limits<double>::denorm_min(), 3e-310,
                             std::nextafter(std::numeric_limits<double>::min(), 0.0), -1.0, -1e-300, -inf, inf,
                             nan, -nan};
  for (double p : kExponents) {
    const FixedPower power(p);
    for (double x : specials) {
      const double expected = std::pow(x, p);
      if (std::isnan(expected)) {
        EXPECT_TRUE(std::isnan(power(x))) << "x " << x << " p " << p;
      } else {
        EXPECT_EQ(std::bit_cast<std::uint64_t>(power(x)), std::bit_cast<std::uint64_t>(expected))
            << "x " << x << " p " << p;
      }
    }
    // The ends of the normal range: through the tables (the smallest not for p > 0.937).
    for (double x : {std::numeric_limits<double>::min(), std::numeric_limits<double>::max()}) {
      EXPECT_LE(ulps_apart(power(x), std::pow(x, p)), 1u) << "x " << x << " p " << p;
    }
  }
}

TEST(FixedPower, AnExponentOutsideItsRangeIsRefusedByName) {
  for (double p : {1.0, 1.5, -0.5000001, std::numeric_limits<double>::quiet_NaN()}) {
    try {
      const FixedPower power(p, "tsm.rho");
      ADD_FAILURE() << "accepted " << p;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("tsm.rho"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace ctrlbench
