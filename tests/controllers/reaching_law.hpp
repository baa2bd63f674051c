#pragma once
// Closed forms of the TSM's reaching law and surface, for the controller tests.

#include <algorithm>
#include <cmath>

namespace ctrlbench::testing {

/// Eq. (29): the time ṡ = −k1·s − k2·sig(s)^ρ (eq. 11) takes to bring s from s0 to zero, from
/// V = s²/2. It is the exact reaching time of the continuous law, not only a bound: with
/// w = |s|^(1−ρ), ẇ = −(1−ρ)·(k1·w + k2).
inline double reaching_time(double s0, double k1, double k2, double rho) {
  const double v = 0.5 * s0 * s0;
  const double c = std::pow(2.0, (rho - 1) / 2) * k2;
  return std::log((k1 * std::pow(v, (1 - rho) / 2) + c) / c) / (k1 * (1 - rho));
}

/// s(t) of eq. (11) from s0, by the same substitution: w(t) = (w0 + k2/k1)·e^(−(1−ρ)·k1·t) − k2/k1
/// until it reaches zero, and zero after.
inline double reaching_law_s(double s0, double k1, double k2, double rho, double t) {
  const double w0 = std::pow(std::abs(s0), 1 - rho);
  const double w = std::max(0.0, (w0 + k2 / k1) * std::exp(-(1 - rho) * k1 * t) - k2 / k1);
  return std::copysign(std::pow(w, 1 / (1 - rho)), s0);
}

/// Sampled at Ts with u held, s follows s[k+1] = s[k] − Ts·(k1·s[k] + k2·sig(s[k])^½): for
/// |s| small the power term overshoots zero and s settles on a period-2 cycle ±s* with
/// 2·s* = Ts·(k1·s* + k2·√s*), s* = (k2·Ts/(2 − k1·Ts))². That is the band a sampled
/// reaching law can hold: 5.7e-5 at 1 ns, 6.6e-3 at the paper's 10 ns (where u alternates).
inline double quasi_sliding_band(double k1, double k2, double Ts) { return std::pow(k2 * Ts / (2 - k1 * Ts), 2); }

/// On the surface s = 0 of eq. (10), ė = −μ·sig(e)^λ: |e|^(1−λ) falls linearly at μ(1−λ) and
/// e reaches zero at T = |e0|^(1−λ)/(μ(1−λ)), eq. (7). This is |e(t)|^(1−λ).
inline double surface_abs_e_pow(double e0, double mu, double lambda, double t) {
  return std::max(0.0, std::pow(std::abs(e0), 1 - lambda) - mu * (1 - lambda) * t);
}

}  // namespace ctrlbench::testing
