#pragma once
/// @file
/// Bouc-Wen hysteresis, paper eq. (31): ḣ = α·d·u̇ − β·|u̇|·h·|h|^(n−1) − γ·u̇·|h|^n.
///
/// Under a zero-order-hold input u jumps at the sample instants, and the law is rate
/// independent: over an increment Δu, h follows dh/dq = s·α·d − β·h·|h|^(n−1) − γ·s·|h|^n for
/// q from 0 to |Δu|, s = sgn(Δu). For n = 1 this is linear in h on either side of h = 0 and has
/// a closed form; for any n it is integrated in q with Boost.Odeint.

#include <algorithm>

#include "plants/exp_ratios.hpp"

namespace ctrlbench {

struct BoucWenParams {
  double alpha = 0.3575;   ///< dimensionless (Table 1)
  double beta = 0.0364;    ///< 1/V for n = 1 (Table 1)
  double gamma = 0.0272;   ///< 1/V for n = 1 (Table 1)
  double d = 1.7339e-6;    ///< piezoelectric coefficient, m/V (not in Table 1; taken = k)
  double n = 1.0;          ///< smoothness order, ≥ 1
};

class BoucWen {
 public:
  /// Validates: α > 0, d > 0, β > 0, |γ| ≤ β (bounded, BIBO-stable loops), n ≥ 1, all finite.
  explicit BoucWen(const BoucWenParams& p);

  /// h after the input increment `du` (the rate-independent jump of a ZOH input).
  /// Closed form when n = 1, Odeint in q otherwise.
  double jump(double h, double du) const noexcept {
    return closed_form_ ? jump_closed_form(h, du) : jump_odeint(h, du);
  }
  /// The closed form; exact for n = 1 only. Inline: it is on the closed loop's critical path.
  double jump_closed_form(double h, double du) const noexcept;
  /// Adaptive Dormand-Prince in q (tolerance 1e-12 of the bound); any n.
  double jump_odeint(double h, double du) const noexcept;

  /// ḣ for a continuous input rate, eq. (31): for plants whose input is itself a state.
  double rate(double h, double udot) const noexcept;
  /// ∂ḣ/∂h at (h, u̇), for stiff integrators' Jacobians.
  double rate_dh(double h, double udot) const noexcept;
  /// ḣ/u̇ : ḣ = u̇ · slope(h, sgn u̇).
  double slope(double h, double direction) const noexcept;

  /// |h| ≤ bound() for any input, once |h(0)| ≤ bound(): (α·d/(β+γ))^(1/n).
  double bound() const noexcept { return bound_; }
  bool closed_form() const noexcept { return closed_form_; }
  /// n = 1: an increment |Δu| beyond this (V) takes any |h| ≤ bound() to ±bound() within
  /// 1 ulp of the exact result; rise() then returns ±bound() without the closed form.
  double saturating_increment() const noexcept { return q_sat_; }
  const BoucWenParams& params() const noexcept { return p_; }

 private:
  double rise(double h, double q) const noexcept;  // s = +1, n = 1
  BoucWenParams p_;
  double ad_;      // α·d
  double bound_;
  double q_sat_;   // saturating_increment()
  double h_sat_;   // |h| up to which q_sat_ holds: bound() with a margin for rounding
  bool closed_form_;
};

// dh/dq = α·d − β·h − γ·|h| for q ≥ 0 (increasing input, n = 1). On h < 0 the decay rate is
// c = β − γ ≥ 0 and h rises through zero after q0 = log(1 − c·h/(α·d))/c; on h ≥ 0 it is
// β + γ and h approaches the bound α·d/(β + γ).
//
// A sampled sliding mode moves u by about a megavolt a period: h then ends on the bound, in
// exact arithmetic within bound·e^(−(β+γ)·(q − q0)) < bound·2^(−54) of α·d/(β+γ) (the
// argument of kExpm1IsMinusOneBeyond), so bound() (that ratio rounded) is within 1 ulp of the
// exact end, and is its rounding once the increment is well past the threshold. The closed
// form's own roundings give a few ulp. The shortcut skips the crossing's logarithm and three
// divisions on the loop's critical path.
inline double BoucWen::rise(double h, double q) const noexcept {
  if (q > q_sat_ && h >= -h_sat_) return bound_;
  if (h < 0.0) {
    const double c = p_.beta - p_.gamma;
    // h rises monotonically, so it has not crossed zero iff the end value is still negative;
    // only a crossing needs q0 (and its logarithm).
    const double end = h + (ad_ - c * h) * q * one_minus_exp_ratio(c * q);
    if (end < 0.0) return end;
    const double q0 = (-h / ad_) * log1p_ratio(-c * h / ad_);
    q = std::max(q - q0, 0.0);
    h = 0.0;
  }
  const double c = p_.beta + p_.gamma;
  return h + (ad_ - c * h) * q * one_minus_exp_ratio(c * q);
}

inline double BoucWen::jump_closed_form(double h, double du) const noexcept {
  if (du > 0.0) return rise(h, du);
  if (du < 0.0) return -rise(-h, -du);  // the law is odd in (h, u)
  return h;
}

}  // namespace ctrlbench
