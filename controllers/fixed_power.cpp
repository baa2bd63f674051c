#include "controllers/fixed_power.hpp"

#include <limits>

#include "core/params.hpp"

namespace ctrlbench {

namespace {

// The tables' remainders need a wider type than double to be worth anything.
static_assert(std::numeric_limits<long double>::digits >= 64, "long double narrower than x87's 64-bit mantissa");

// The power rounded to 17 significant bits, so that a product of three is exact in double,
// and the relative remainder.
template <class Entry>
Entry entry(long double power) {
  int exponent = 0;
  const long double fraction = std::frexp(power, &exponent);  // ∈ [½, 1)
  const auto value = static_cast<double>(std::ldexp(std::round(std::ldexp(fraction, 17)), exponent - 17));
  return Entry{value, static_cast<double>((power - value) / value)};
}

}  // namespace

FixedPower::FixedPower(double p, const char* field) : p_(p) {
  require_in(field, p, Range{kMinExponent, kMaxExponent, false, true});
  // x ≥ 2^k with k·p ≥ −958 keeps x^p at least 2^64 above the subnormals, and S·R ≈ 2^−17·S
  // normal.
  constexpr double kSmallestPowerExponent = -958.0;
  if (p * -1022.0 < kSmallestPowerExponent) {
    first_fast_biased_ = static_cast<std::uint32_t>(1023.0 + std::ceil(kSmallestPowerExponent / p));
    fast_biased_count_ = 2047 - first_fast_biased_;
  }
  const long double lp = p;
  long double binomial = 1.0L;
  for (std::size_t n = 1; n <= b_.size(); ++n) {
    binomial *= (lp - static_cast<long double>(n - 1)) / static_cast<long double>(n);
    b_[n - 1] = static_cast<double>(binomial);
  }
  // 32a·p and b·p are exact in long double (p has 53 bits, 32a and b at most 11).
  for (std::size_t i = 0; i < high_.size(); ++i) {
    high_[i] = entry<Entry>(std::exp2(32.0L * (static_cast<long double>(i) - 31.0L) * lp));
  }
  for (std::size_t i = 0; i < low_.size(); ++i) low_[i] = entry<Entry>(std::exp2(-static_cast<long double>(i) * lp));
  for (std::size_t j = 0; j < kIntervals; ++j) {
    const double start = 1.0 + static_cast<double>(j) / static_cast<double>(kIntervals);
    const double centre = start + 0.5 / static_cast<double>(kIntervals);
    Interval& in = intervals_[j];
    in.reciprocal = static_cast<double>(static_cast<float>(1.0 / centre));
    in.start_times_reciprocal_minus_one = start * in.reciprocal - 1.0;  // 8 bits × 24 bits, exact
    in.power = entry<Entry>(std::pow(static_cast<long double>(in.reciprocal), -lp));
  }
}

}  // namespace ctrlbench
