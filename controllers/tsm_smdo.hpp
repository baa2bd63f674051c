#pragma once
/// @file
/// Finite-time terminal sliding mode control with a sliding mode disturbance observer,
/// Li & Yang 2014, eq. (9)–(22), in the consistent reading (design.md §6):
///
///   I  += Ts·e0,   e = e0 + k0·I,   ė = ė0 + k0·e0                       (eq. 9, corrected)
///   s   = ė + μ·sig(e)^λ                                                    (eq. 10)
///   ē   = max(|e|, Δ)^(λ−1)·ė                                               (eq. 14)
///   A   = −a1·ẏ − a0·y + k0·ė0 + μλ·ē − r̈                                   (eq. 12, corrected)
///   u   = (−A − k1·s − k2·sig(s)^ρ − F̂)/b                                   (eq. 22)
///   σ   = s + z,  v = (D+ε)·sign(σ),  ż = −A − b·u − v,  τ·v̇_eq = v − v_eq,  F̂ = v_eq
///                                                                           (eq. 15–21)
/// so that ṡ = −k1·s − k2·sig(s)^ρ + F_d − F̂ and σ̇ = F_d − v.
///
/// The printed eq. (9) uses a double integral, e = e0 + k0·∬e0, which makes e = 0 an
/// undamped oscillation of e0 at √k0 rad/s, and the printed eq. (12) drops the k0 term of ṡ.
/// `variant = as_printed` runs them as printed, to show what the errata do.
/// Without the observer (`tsm`), F̂ = 0.

#include <algorithm>
#include <cmath>
#include <optional>

#include "controllers/terminal_powers.hpp"
#include "core/voltage_limits.hpp"
#include "framework/controller.hpp"

namespace ctrlbench {

struct TsmSmdoParams {
  double mu = 1.0;        ///< μ, eq. (10)
  double lambda = 0.85;   ///< λ ∈ (0.5, 1), eq. (10)
  double rho = 0.5;       ///< ρ ∈ (0, 1), eq. (11)
  double tau = 0.01;      ///< τ of the observer's low-pass, s, eq. (20)
  double k0 = 2.5e4;      ///< 1/s, eq. (9)
  double k1 = 1.5e7;      ///< 1/s, eq. (11)
  double k2 = 1.5e7;      ///< eq. (11)
  double d_eps = 5.0;     ///< D + ε, m/s², eq. (17)
  double delta = 1e-9;    ///< Δ of eq. (14), m (the paper gives no value)
  bool as_printed = false;
  bool observer = true;
};

class TsmSmdo final : public Controller {
 public:
  /// Validates every parameter (ConfigError naming the field, the value and the range).
  explicit TsmSmdo(const TsmSmdoParams& p);

  void reset(const NominalModel& model, double Ts) override;
  double step(const Sample& s) noexcept override;
  std::vector<std::string> probe_names() const override;
  void probes(std::span<double> out) const noexcept override;

  const TsmSmdoParams& params() const noexcept { return p_; }
  double sliding_variable() const noexcept { return s_; }
  double disturbance_estimate() const noexcept { return f_hat_; }
  double observer_sliding_variable() const noexcept { return sigma_; }

 private:
  TsmSmdoParams p_;
  FixedPower pow_lambda_;                // |e|^λ
  std::optional<FixedPower> pow_rho_;    // |s|^ρ, none for ρ = ½ (a square root)
  // From reset(): the model and derived constants.
  double a1_ = 0, a0_ = 0, b_inv_ = 0, b_ = 0, Ts_ = 0;
  VoltageLimits limits_;
  double mu_lambda_ = 0, delta_pow_ = 0, filter_gain_ = 0;
  // State.
  double i1_ = 0, i2_ = 0;  // ∫e0, and ∬e0 for the as-printed variant
  double z_ = 0, f_hat_ = 0;
  // Last values, for probes.
  double s_ = 0, sigma_ = 0, e_ = 0;
};

// Inline: the closed loop instantiated for TsmSmdo (sim/closed_loop.hpp) inlines it.
inline double TsmSmdo::step(const Sample& x) noexcept {
  const double e0 = x.y - x.r;        // eq. (8)
  const double e0dot = x.ydot - x.rdot;
  i1_ += Ts_ * e0;
  double e, edot, k0_term;
  if (p_.as_printed) {
    // eq. (9) as printed: e = ė01 + k0·e02 with ė01 = e0, ė02 = e01; eq. (12) without k0.
    i2_ += Ts_ * i1_;
    e = e0 + p_.k0 * i2_;
    edot = e0dot + p_.k0 * i1_;
    k0_term = 0.0;
  } else {
    e = e0 + p_.k0 * i1_;
    edot = e0dot + p_.k0 * e0;
    k0_term = p_.k0 * e0dot;
  }
  const TerminalPowers pw = terminal_powers(std::abs(e), pow_lambda_, p_.delta, delta_pow_);
  const double s = edot + p_.mu * std::copysign(pw.abs_pow_lambda, e);  // eq. (10)
  const double ebar = pw.guarded_pow_lambda_m1 * edot;                  // eq. (14)
  const double a = -a1_ * x.ydot - a0_ * x.y + k0_term + mu_lambda_ * ebar - x.rddot;
  const double reach = p_.k1 * s + p_.k2 * reaching_power(s, pow_rho_ ? &*pow_rho_ : nullptr);
  const double u = limits_.apply((-a - reach - f_hat_) * b_inv_);  // eq. (22)

  if (p_.observer) {
    // eq. (15)–(21): σ = s + z, v = (D+ε)·sign(σ), ż = −A − b·u − v, v_eq low-passed.
    const double sigma = s + z_;
    const double v = sigma > 0 ? p_.d_eps : (sigma < 0 ? -p_.d_eps : 0.0);
    z_ += Ts_ * (-a - b_ * u - v);
    f_hat_ += filter_gain_ * (v - f_hat_);
    sigma_ = sigma;
  }
  s_ = s;
  e_ = e;
  return u;
}

}  // namespace ctrlbench
