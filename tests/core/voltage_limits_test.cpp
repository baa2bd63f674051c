// VoltageLimits: without limits apply() returns its input's bits, which std::clamp to ±inf
// would also give (the claim that lets it skip the clamp); with limits it is std::clamp.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <vector>

#include <boost/random/mersenne_twister.hpp>
#include <boost/random/uniform_int_distribution.hpp>
#include <gtest/gtest.h>

#include "core/voltage_limits.hpp"

namespace ctrlbench {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Doubles of every kind: zeros of both signs, subnormals, the extremes, infinities, NaNs of
// both signs and a payload, and random bit patterns (which cover every binade).
std::vector<double> every_kind_of_double() {
  std::vector<double> v{0.0, -0.0, std::numeric_limits<double>::denorm_min(),
                        -std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::min(),
                        std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(), kInf, -kInf,
                        std::numeric_limits<double>::quiet_NaN(), -std::numeric_limits<double>::quiet_NaN(),
                        std::bit_cast<double>(std::uint64_t{0x7ff4000000000001}), 1.0, -3.5e6};
  boost::random::mt19937_64 rng(20261216);
  boost::random::uniform_int_distribution<std::uint64_t> bits;
  for (int i = 0; i < 100000; ++i) v.push_back(std::bit_cast<double>(bits(rng)));
  return v;
}

std::uint64_t bits_of(double x) { return std::bit_cast<std::uint64_t>(x); }

TEST(VoltageLimits, WithoutLimitsEveryDoubleKeepsItsBitsAsStdClampToInfinitiesKeepsThem) {
  const VoltageLimits none;  // the default: no limit
  const VoltageLimits from_model(-kInf, kInf);
  for (const double u : every_kind_of_double()) {
    ASSERT_EQ(bits_of(none.apply(u)), bits_of(u)) << u;
    ASSERT_EQ(bits_of(from_model.apply(u)), bits_of(u)) << u;
    ASSERT_EQ(bits_of(std::clamp(u, -kInf, kInf)), bits_of(u)) << u;
  }
}

TEST(VoltageLimits, WithALimitItIsStdClamp) {
  const std::vector<VoltageLimits> limited{{-10.0, 10.0}, {-kInf, 150.0}, {-20.0, kInf}, {0.0, 0.5}};
  for (const VoltageLimits& lim : limited) {
    for (const double u : every_kind_of_double()) {
      ASSERT_EQ(bits_of(lim.apply(u)), bits_of(std::clamp(u, lim.lo(), lim.hi()))) << u;
    }
    EXPECT_EQ(lim.apply(1e9), lim.hi() == kInf ? 1e9 : lim.hi());
    EXPECT_EQ(lim.apply(-1e9), lim.lo() == -kInf ? -1e9 : lim.lo());
  }
}

}  // namespace
}  // namespace ctrlbench
