#pragma once
/// @file
/// x^p for one exponent p fixed at construction: the terminal surface's |e|^λ (eq. 10) and
/// the reaching law's |s|^ρ (eq. 11), on the closed loop's critical path. std::pow cannot know
/// that p never changes, and its latency (≈ 30 ns here) was a third of a TSM+SMDO period.
///
/// For a positive normal x = 2^k·m, m ∈ [1, 2):
///
///   x^p = H_a · L_b · C_j · (1 + t)^p,   H_a = 2^((32a − 1023)·p), L_b = 2^(b·p),
///                                          C_j = (1/r_j)^p,
///
/// with k + 1023 = 32a + b the biased exponent, b ∈ [0, 31], and r_j a 24-bit approximation
/// of 1/m on the j-th of 128 equal intervals of [1, 2) (m's top 7 mantissa bits), so that
/// |t| < 2^−8 + 2^−23.
/// - t = m·r_j − 1 = (m_j·r_j − 1) + (m − m_j)·r_j, with m_j the interval's start: the first
///   term is exact and a table, the second is below 2^−7 and rounds to 2^−61, and so does
///   their sum.
/// - The tables are filled at construction from exp2l (64-bit mantissa). Each entry is a
///   17-bit double, so that H·L·C is an exact product, and its relative remainder (< 2^−17),
///   so that the entry is exact to 2^−63; the remainders, (1 + h)(1 + l)(1 + c) − 1, go into
///   the small terms below, where their rounding no longer matters.
/// - (1 + t)^p − 1 = t·q(t) is the binomial series to t^6: its remainder |binom(p, 7)|·t^7 is
///   below 2^−58 relative for p ∈ [−½, 1) (and vanishes as p → 1); the five roundings of q
///   and of the small terms, each on a term below 2^−8, add at most 2^−58.7.
/// So x^p = S + (S·(1 + R)·t·q + S·R), S = H·L·C and R the remainders' product, is one
/// rounding (½ ulp) of a sum exact to 2^−57 relative (1/16 ulp): within 0.57 ulp of x^p,
/// which with std::pow's own error (glibc measures 0.52 ulp at most) puts the two at most
/// 1 ulp apart. tests/controllers/fixed_power_test.cpp checks both on every binade of double,
/// every table interval's edges and 20 exponents up to the one below 1. It needs
/// no fused multiply-add, which x86-64's baseline lacks (std::fma would be a library call).
/// Zero, subnormals, negatives, infinities and NaN go to std::pow itself (one predictable
/// branch), so they give std::pow's bits; so do the x whose power lies below 2^−958 (only for
/// p > 0.937 and x < 2^(−958/p)), where S·R could be subnormal and lose bits.

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

namespace ctrlbench {

class FixedPower {
 public:
  /// The exponents it is built for: the TSM's λ ∈ (½, 1), λ − 1 ∈ (−½, 0) and ρ ∈ (0, 1).
  static constexpr double kMinExponent = -0.5;
  static constexpr double kMaxExponent = 1.0;
  /// The distance to std::pow this file's derivation gives, in units in the last place.
  static constexpr int kMaxUlpFromStdPow = 1;

  /// Fills the tables; `p` must lie in [kMinExponent, kMaxExponent) (a ConfigError naming
  /// `field` otherwise).
  explicit FixedPower(double p, const char* field = "fixed_power.p");

  double operator()(double x) const noexcept {
    const auto bits = std::bit_cast<std::uint64_t>(x);
    const auto biased = static_cast<std::uint32_t>(bits >> kMantissaBits);  // sign and exponent
    // Not a positive normal, or one whose power is too small for S·R (first_fast_biased_).
    if (biased - first_fast_biased_ >= fast_biased_count_) [[unlikely]] return std::pow(x, p_);
    const Entry& h = high_[biased >> 5];
    const Entry& l = low_[biased & 31u];
    const auto j = static_cast<std::size_t>((bits >> kBelowIntervalBits) & (kIntervals - 1));
    const Interval& c = intervals_[j];
    // Off the critical path through t: S (exact), S·R and S·(1 + R).
    const double scale = (h.value * l.value) * c.power.value;
    const double hl = h.remainder + l.remainder + h.remainder * l.remainder;
    const double remainder = hl + c.power.remainder + hl * c.power.remainder;  // R
    const double scaled_remainder = scale * remainder;
    const double scaled_one_plus = scale * (1.0 + remainder);
    // m − m_j, exactly: the mantissa's bits below the interval's, over 1, minus 1.
    const double below = std::bit_cast<double>((bits & kBelowIntervalMask) | kOneBits) - 1.0;
    const double t = c.start_times_reciprocal_minus_one + below * c.reciprocal;
    // Estrin's form of q = binom(p, 1) + binom(p, 2)·t + … + binom(p, 6)·t^5: three levels deep
    // instead of five.
    const double t2 = t * t;
    const double q = (b_[0] + b_[1] * t) + t2 * ((b_[2] + b_[3] * t) + t2 * (b_[4] + b_[5] * t));
    return scale + ((scaled_one_plus * t) * q + scaled_remainder);
  }

 private:
  static constexpr int kMantissaBits = 52;
  static constexpr int kIntervalBits = 7;
  static constexpr int kBelowIntervalBits = kMantissaBits - kIntervalBits;
  static constexpr std::size_t kIntervals = std::size_t{1} << kIntervalBits;
  static constexpr std::uint64_t kBelowIntervalMask = (std::uint64_t{1} << kBelowIntervalBits) - 1;
  static constexpr std::uint64_t kOneBits = std::uint64_t{1023} << kMantissaBits;

  /// A power as a 17-bit double and its relative remainder: value·(1 + remainder), to 2^−63.
  struct Entry {
    double value = 1.0;
    double remainder = 0.0;
  };
  /// The power rounded to 17 significant bits, so that a product of three is exact in
  /// double, and its relative remainder.
  static Entry entry(long double power);
  static double interval_start(std::size_t j);  ///< m_j = 1 + j/128
  static double reciprocal(std::size_t j);      ///< r_j: 1/(the interval's centre), in 24 bits
  static const std::array<long double, kIntervals>& log2_of_reciprocals();
  /// The j-th interval [m_j, m_j + 1/128) of the mantissa.
  struct Interval {
    double reciprocal = 1.0;                        ///< r_j ≈ 1/m, 24 bits
    double start_times_reciprocal_minus_one = 0.0;  ///< m_j·r_j − 1, exact
    Entry power;                                    ///< (1/r_j)^p
  };

  double p_;
  std::uint32_t first_fast_biased_ = 1;      ///< the smallest biased exponent of the table path
  std::uint32_t fast_biased_count_ = 2046;   ///< up to 2046, the largest finite one
  std::array<double, 6> b_{};                   ///< binom(p, n) for n = 1 … 6
  std::array<Entry, 64> high_{};                ///< 2^((32a − 1023)·p)
  std::array<Entry, 32> low_{};                 ///< 2^(b·p)
  std::array<Interval, kIntervals> intervals_{};
};

}  // namespace ctrlbench
