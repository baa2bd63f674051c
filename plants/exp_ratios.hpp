#pragma once
/// @file
/// The two ratios of the Bouc-Wen closed form (bouc_wen.hpp), inline: they sit on the closed
/// loop's critical path (u → h → x → y → u).

#include <cmath>

namespace ctrlbench {

/// Beyond this x, std::expm1(−x) is exactly −1 in double precision, so (1 − e^(−x))/x is 1/x.
/// Proof: e^(−x) − 1 lies in (−1, −1 + e^(−x)). The doubles next to −1 are −1 and
/// −1 + 2^(−53) (the spacing of doubles in [½, 1) is 2^(−53)), so the exact value rounds to −1
/// (to nearest) as soon as e^(−x) < 2^(−54), half that spacing: x > 54·ln 2 = 37.4299477502…
/// (a tie at exactly 2^(−54) would also go to −1, the even neighbour). 37.43 leaves a margin
/// of 5e-5 for a libm within 1 ulp. Tested in tests/plants/bouc_wen_test.cpp against
/// std::expm1 itself: −1 on and beyond 37.43, not −1 at 37.42.
inline constexpr double kExpm1IsMinusOneBeyond = 37.43;

/// (1 − e^(−x))/x for x ≥ 0: the exact gain of dh/dq = a − c·h over q, divided by q.
/// A ZOH input at a short period moves by small increments (x ≈ 1e-5 in closed loop at
/// 10 ns), where the series 1 − x/2 + x²/6 − x³/24 + x⁴/120 is exact to rounding
/// (remainder ≤ x⁵/720 < 2e-18 below 1e-3) and costs a few multiply-adds instead of an
/// expm1 and a division; it is evaluated in Estrin's form, three operations deep instead of
/// Horner's eight. A sampled sliding mode moves u by about a megavolt a step (x ≈ 6e4): there
/// expm1 would return −1 (kExpm1IsMinusOneBeyond) and is skipped, with the same result.
inline double one_minus_exp_ratio(double x) noexcept {
  if (x < 1e-3) {
    constexpr double c1 = -1.0 / 2, c2 = 1.0 / 6, c3 = -1.0 / 24, c4 = 1.0 / 120;
    const double x2 = x * x;
    return (1.0 + c1 * x) + x2 * ((c2 + c3 * x) + x2 * c4);
  }
  if (x > kExpm1IsMinusOneBeyond) return 1.0 / x;
  return -std::expm1(-x) / x;
}

/// log(1 + x)/x, continuous at 0.
inline double log1p_ratio(double x) noexcept { return x == 0.0 ? 1.0 : std::log1p(x) / x; }

}  // namespace ctrlbench
