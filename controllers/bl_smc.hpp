#pragma once
/// @file
/// Boundary-layer sliding mode control: s = ė0 + c·e0,
/// u = (a1·ẏ + a0·y + r̈ − c·ė0 − K·sat(s/φ))/b, so that ṡ = −K·sat(s/φ) + F_d.
/// Inside the layer |s| < φ the loop is linear with bandwidth K/φ; as φ → 0 it switches
/// like K·sign(s) and chatters.

#include <algorithm>

#include "core/voltage_limits.hpp"
#include "framework/controller.hpp"

namespace ctrlbench {

/// Defaults for li2014: c = k0 of Table 2 (the TSM's integral pole), K/φ = k1 = 1.5e7 1/s
/// (the TSM's linear reaching rate), and K large enough that the reaching phase of a 4 µm
/// step, |s(0)| = c·4 µm = 0.1 m/s, takes |s(0)|/K = 10 µs. A K just above the hysteresis's
/// |F_d| (a few m/s²) would take 5 ms to reach the layer.
struct BlSmcParams {
  double c = 2.5e4;      ///< 1/s: sliding-surface pole, e0 → 0 like e^(−c·t)
  double k = 1e4;        ///< K, m/s²: switching gain
  double phi = 6.667e-4; ///< φ, m/s: boundary-layer width
};

class BlSmc final : public Controller {
 public:
  explicit BlSmc(const BlSmcParams& p);
  void reset(const NominalModel& model, double Ts) override;
  double step(const Sample& s) noexcept override;
  std::vector<std::string> probe_names() const override { return {"s"}; }
  void probes(std::span<double> out) const noexcept override { out[0] = s_; }

 private:
  BlSmcParams p_;
  double a1_ = 0, a0_ = 0, b_inv_ = 0, inv_phi_ = 0;
  VoltageLimits limits_;
  double s_ = 0;
};

// Inline: the closed loop instantiated for BlSmc (sim/closed_loop.hpp) inlines it.
inline double BlSmc::step(const Sample& x) noexcept {
  const double e0 = x.y - x.r;
  const double e0dot = x.ydot - x.rdot;
  const double s = e0dot + p_.c * e0;
  const double sat = std::clamp(s * inv_phi_, -1.0, 1.0);
  s_ = s;
  const double u = (a1_ * x.ydot + a0_ * x.y + x.rddot - p_.c * e0dot - p_.k * sat) * b_inv_;
  return limits_.apply(u);
}

}  // namespace ctrlbench
