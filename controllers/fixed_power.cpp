#include "controllers/fixed_power.hpp"

#include <limits>

#include "framework/params.hpp"

namespace ctrlbench {

namespace {

// The tables' remainders need a wider type than double to be worth anything.
static_assert(std::numeric_limits<long double>::digits >= 64, "long double narrower than x87's 64-bit mantissa");

}  // namespace

double FixedPower::interval_start(std::size_t j) { return 1.0 + static_cast<double>(j) / static_cast<double>(kIntervals); }

double FixedPower::reciprocal(std::size_t j) {
  const double centre = interval_start(j) + 0.5 / static_cast<double>(kIntervals);
  return static_cast<double>(static_cast<float>(1.0 / centre));  // 24 bits: m·r_j has 77
}

// log2 r_j does not depend on p: computed once, on first use (a constant after that).
const std::array<long double, FixedPower::kIntervals>& FixedPower::log2_of_reciprocals() {
  static const std::array<long double, kIntervals> table = [] {
    std::array<long double, kIntervals> t{};
    for (std::size_t j = 0; j < kIntervals; ++j) t[j] = std::log2(static_cast<long double>(reciprocal(j)));
    return t;
  }();
  return table;
}

FixedPower::Entry FixedPower::entry(long double power) {
  int exponent = 0;
  const long double fraction = std::frexp(power, &exponent);  // ∈ [½, 1)
  const auto value = static_cast<double>(std::ldexp(std::round(std::ldexp(fraction, 17)), exponent - 17));
  return Entry{value, static_cast<double>((power - value) / value)};
}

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
  // (32a − 1023)·p and b·p are exact in long double (p has 53 bits, the integers at most 11).
  // H_a stays below 2^(993p) and finite for every p < 1; H_0 and H_1, below 2^−958 for p
  // near 1, are then not used (first_fast_biased_ ≥ 65).
  for (std::size_t a = 0; a < high_.size(); ++a) {
    high_[a] = entry(std::exp2((32.0L * static_cast<long double>(a) - 1023.0L) * lp));
  }
  for (std::size_t b = 0; b < low_.size(); ++b) low_[b] = entry(std::exp2(static_cast<long double>(b) * lp));
  const std::array<long double, kIntervals>& log2_reciprocals = log2_of_reciprocals();
  for (std::size_t j = 0; j < kIntervals; ++j) {
    Interval& in = intervals_[j];
    in.reciprocal = reciprocal(j);
    in.start_times_reciprocal_minus_one = interval_start(j) * in.reciprocal - 1.0;  // 8 bits × 24, exact
    // exp2l(−p·log2l(r_j)) rather than powl: a fraction of the time, and as exact (2^−63).
    in.power = entry(std::exp2(-lp * log2_reciprocals[j]));
  }
}

}  // namespace ctrlbench
