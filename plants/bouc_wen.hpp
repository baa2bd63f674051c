#pragma once
/// @file
/// Bouc-Wen hysteresis, paper eq. (31): ḣ = α·d·u̇ − β·|u̇|·h·|h|^(n−1) − γ·u̇·|h|^n.
///
/// Under a zero-order-hold input u jumps at the sample instants, and the law is rate
/// independent: over an increment Δu, h follows dh/dq = s·α·d − β·h·|h|^(n−1) − γ·s·|h|^n for
/// q from 0 to |Δu|, s = sgn(Δu). For n = 1 this is linear in h on either side of h = 0 and has
/// a closed form; for any n it is integrated in q with Boost.Odeint.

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
  /// The closed form; exact for n = 1 only.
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
  const BoucWenParams& params() const noexcept { return p_; }

 private:
  double rise(double h, double q) const noexcept;  // s = +1, n = 1
  BoucWenParams p_;
  double ad_;      // α·d
  double bound_;
  bool closed_form_;
};

}  // namespace ctrlbench
