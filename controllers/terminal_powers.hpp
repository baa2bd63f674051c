#pragma once
/// @file
/// The fractional powers of the terminal sliding surface, computed with as few powers as the
/// math allows: |e|^λ and max(|e|, Δ)^(λ−1) share one (the second is the first divided by
/// |e|, or the constant Δ^(λ−1) inside the guard band of eq. (14)), and sig(s)^ρ is a square
/// root for the paper's ρ = ½. The powers are FixedPower's (controllers/fixed_power.hpp),
/// within 1 ulp of std::pow.

#include <cmath>

#include "controllers/fixed_power.hpp"

namespace ctrlbench {

/// sig(x)^p = |x|^p·sign(x), eq. (4), by a straightforward pow.
inline double sig(double x, double p) noexcept { return std::copysign(std::pow(std::abs(x), p), x); }

/// |e|^λ and max(|e|, Δ)^(λ−1) for the TSM surface; `delta_pow` is Δ^(λ−1).
struct TerminalPowers {
  double abs_pow_lambda;        ///< |e|^λ
  double guarded_pow_lambda_m1; ///< max(|e|, Δ)^(λ−1), eq. (14)
};

inline TerminalPowers terminal_powers(double abs_e, const FixedPower& pow_lambda, double delta,
                                      double delta_pow) noexcept {
  const double p = pow_lambda(abs_e);  // 0^λ = 0 for λ > 0
  return {p, abs_e >= delta ? p / abs_e : delta_pow};
}

/// sig(s)^ρ: `pow_rho` of |s|, or its square root where there is none (ρ = ½).
inline double reaching_power(double s, const FixedPower* pow_rho) noexcept {
  const double a = std::abs(s);
  return std::copysign(pow_rho ? (*pow_rho)(a) : std::sqrt(a), s);
}

}  // namespace ctrlbench
