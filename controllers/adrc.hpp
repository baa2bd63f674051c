#pragma once
/// @file
/// Linear active disturbance rejection control (Gao, "Scaling and bandwidth-parameterization
/// based controller tuning", ACC 2003): the plant is taken as ÿ = f + b0·u, with everything
/// else (stiffness, damping, hysteresis, load) lumped into the total disturbance f, which an
/// extended state observer (ESO) estimates beside y and ẏ; a PD on the estimates then
/// cancels it:
///   u = (ωc²·(r − z1) + 2ωc·(ṙ − z2) + r̈ − z3)/b0,
/// so that ÿ ≈ r̈ + 2ωc·(ṙ − ẏ) + ωc²·(r − y): a double pole at −ωc. Gains by Gao's bandwidth
/// parametrisation: the controller's ωc, the observer's ωo, and b0.
///
/// The ESO is discrete, the current-estimator form of Miklosovic, Radke & Gao (2006): the
/// model x = [y, ẏ, f] discretised exactly under the held u (Φ = [[1, T, T²/2], [0, 1, T],
/// [0, 0, 1]], Γ = b0·[T²/2, T, 0]), predicted one period and corrected by the new y,
///   x̄ = Φ·z + Γ·u_prev,   z = x̄ + L·(y − x̄1),
/// with L = [1 − β³, 3(1 − β)²(1 + β)/(2T), (1 − β)³/T²], β = e^(−ωo·T): every eigenvalue of
/// the estimation error's map (I − L·H)·Φ is β, the sampled image of a triple pole at −ωo.
/// The observer is fed the u the controller returns after its own clamp at the nominal
/// model's limits, so the estimate of f does not wind up when the output saturates.
/// `feedforward = false` drops ṙ and r̈ from the law (the PD acts on −z2 and the error only).

#include "core/voltage_limits.hpp"
#include "framework/controller.hpp"

namespace ctrlbench {

/// Defaults for li2014, to the time scale the other baselines are tuned to (a 1 µm step
/// settled to 1 % in ≈ 0.18 ms): the double pole's 1 % settling is 6.638/ωc, so
/// ωc = 3.7e4 rad/s, and ωo = 10·ωc, Gao's rule of thumb (3–10).
struct AdrcParams {
  double wc = 3.7e4;  ///< ωc, rad/s: closed-loop double pole
  double wo = 3.7e5;  ///< ωo, rad/s: observer triple pole
  double b0 = 0.0;  ///< m/(V·s²); 0: the nominal model's b
  bool feedforward = true;
};

class Adrc final : public Controller {
 public:
  explicit Adrc(const AdrcParams& p);
  void reset(const NominalModel& model, double Ts) override;
  double step(const Sample& s) noexcept override;
  std::vector<std::string> probe_names() const override { return {"z1", "z2", "f_hat"}; }
  void probes(std::span<double> out) const noexcept override {
    out[0] = z1_;
    out[1] = z2_;
    out[2] = z3_;
  }
  /// The observer's gains L (for tests).
  double l1() const noexcept { return l1_; }
  double l2() const noexcept { return l2_; }
  double l3() const noexcept { return l3_; }

 private:
  AdrcParams p_;
  double T_ = 0, b0_ = 0, b0_inv_ = 0, kp_ = 0, kd_ = 0;
  VoltageLimits limits_;
  double l1_ = 0, l2_ = 0, l3_ = 0;
  double z1_ = 0, z2_ = 0, z3_ = 0, u_prev_ = 0;
  bool first_ = true;
};

// Inline: the closed loop instantiated for Adrc (sim/closed_loop.hpp) inlines it.
inline double Adrc::step(const Sample& x) noexcept {
  if (first_) {  // start the observer on the first reading, at rest: no estimate transient from y(0)
    z1_ = x.y;
    first_ = false;
  } else {
    // Predict over the last period under the held u, then correct by the new reading.
    const double g = b0_ * u_prev_;
    const double p1 = z1_ + T_ * z2_ + 0.5 * T_ * T_ * (z3_ + g);
    const double p2 = z2_ + T_ * (z3_ + g);
    const double p3 = z3_;
    const double innovation = x.y - p1;
    z1_ = p1 + l1_ * innovation;
    z2_ = p2 + l2_ * innovation;
    z3_ = p3 + l3_ * innovation;
  }
  const double ff = p_.feedforward ? 1.0 : 0.0;
  const double u0 = kp_ * (x.r - z1_) + kd_ * (ff * x.rdot - z2_) + ff * x.rddot;
  const double u = limits_.apply((u0 - z3_) * b0_inv_);
  u_prev_ = u;
  return u;
}

}  // namespace ctrlbench
