#pragma once
/// @file
/// Parallel PID on e = r − y: u = Kp·e + Ki·∫e + D + u_ff, with
///  - the integral by backward Euler, I[k] = I[k−1] + Ki·Ts·e[k];
///  - the derivative through a first-order filter Kd·s/(Tf·s + 1), Tf = 1/(2π·f_c), by
///    backward Euler: D[k] = (Tf·D[k−1] + Kd·(e[k] − e[k−1]))/(Tf + Ts), with e[−1] = e[0]
///    (no derivative kick at the first sample);
///  - anti-windup by conditional integration: the integral is frozen while the output is at
///    an actuator limit of the nominal model and e pushes it further (`anti_windup`, on by
///    default);
///  - optional feedforward, the nominal model's inverse u_ff = (r̈ + a1·ṙ + a0·r)/b.
/// Discrete transfer function without limits: C(z) = Kp + Ki·Ts/(1 − z⁻¹)
/// + Kd·(1 − z⁻¹)/((Tf + Ts) − Tf·z⁻¹).

#include "core/voltage_limits.hpp"
#include "framework/controller.hpp"

namespace ctrlbench {

/// Defaults for li2014 by pole placement: with the plant b/(s² + a1·s + a0), the loop's
/// characteristic polynomial s³ + (a1 + b·Kd)·s² + (a0 + b·Kp)·s + b·Ki is set to (s + ω)³,
/// ω = 5e4 rad/s, the ω at which a 1 µm step settles into 1 % in the same ≈ 0.18 ms as
/// TSM+SMDO. (The PID's zeros then give ≈ 24 % overshoot; cancelling the plant's poles
/// instead gives none, but leaves the hysteresis to decay at the slow pole, −100 1/s, and the
/// loop does not settle within 5 ms.)
struct PidParams {
  double kp = 3.5377e9;          ///< V/m, (3ω² − a0)/b
  double ki = 5.8971e13;         ///< V/(m·s), ω³/b
  double kd = 6.4955e4;          ///< V·s/m, (3ω − a1)/b
  double derivative_filter_hz = 1e6;
  bool feedforward = false;
  bool anti_windup = true;       ///< false: the integral always integrates (to show windup)
};

class Pid final : public Controller {
 public:
  explicit Pid(const PidParams& p);
  void reset(const NominalModel& model, double Ts) override;
  double step(const Sample& s) noexcept override;
  std::vector<std::string> probe_names() const override { return {"integral_v", "derivative_v"}; }
  void probes(std::span<double> out) const noexcept override {
    out[0] = i_;
    out[1] = d_;
  }

 private:
  PidParams p_;
  double ki_ts_ = 0, d_decay_ = 0, d_gain_ = 0;
  double a1_ = 0, a0_ = 0, b_inv_ = 0;
  VoltageLimits limits_;
  // d_ and e_prev_ are kept apart: stored side by side, the compiler merges them into one
  // 16-byte store, and the next step's 8-byte load of its upper half cannot be forwarded
  // from it (a store-forwarding stall on the loop-carried path: 5.8 ns a step instead of 3).
  double d_ = 0, i_ = 0, e_prev_ = 0;
  bool first_ = true;
};

// Inline: the closed loop instantiated for Pid (sim/closed_loop.hpp) inlines it.
inline double Pid::step(const Sample& x) noexcept {
  const double e = x.r - x.y;
  if (first_) {
    e_prev_ = e;
    first_ = false;
  }
  d_ = d_decay_ * d_ + d_gain_ * (e - e_prev_);
  e_prev_ = e;
  const double ff = (x.rddot + a1_ * x.rdot + a0_ * x.r) * b_inv_;  // 0 without feedforward
  const double i_next = i_ + ki_ts_ * e;
  const double u_free = p_.kp * e + i_next + d_ + ff;
  // Conditional integration: integrate unless that drives a saturated output further.
  const bool winding =
      p_.anti_windup && ((u_free > limits_.hi() && e > 0) || (u_free < limits_.lo() && e < 0));
  if (!winding) i_ = i_next;
  return limits_.apply(p_.kp * e + i_ + d_ + ff);
}

}  // namespace ctrlbench
