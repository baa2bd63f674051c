#include "controllers/pid.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/params.hpp"

namespace ctrlbench {

Pid::Pid(const PidParams& p) : p_(p) {
  require_in("pid.kp", p.kp, Range::non_negative(), "V/m");
  require_in("pid.ki", p.ki, Range::non_negative(), "V/(m s)");
  require_in("pid.kd", p.kd, Range::non_negative(), "V s/m");
  require_in("pid.derivative_filter_hz", p.derivative_filter_hz, Range::positive(), "Hz");
}

void Pid::reset(const NominalModel& m, double Ts) {
  require_in("pid.Ts", Ts, Range::positive(), "s");
  if (p_.feedforward) require_in("pid.model.b", std::abs(m.b), Range::positive(), "m/(V s^2)");
  const double tf = 1.0 / (2.0 * std::numbers::pi * p_.derivative_filter_hz);
  ki_ts_ = p_.ki * Ts;
  d_decay_ = tf / (tf + Ts);
  d_gain_ = p_.kd / (tf + Ts);
  a1_ = m.a1;
  a0_ = m.a0;
  b_inv_ = p_.feedforward ? 1.0 / m.b : 0.0;
  u_min_ = m.u_min;
  u_max_ = m.u_max;
  i_ = d_ = e_prev_ = 0.0;
  first_ = true;
}

double Pid::step(const Sample& x) noexcept {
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
  const bool winding = p_.anti_windup && ((u_free > u_max_ && e > 0) || (u_free < u_min_ && e < 0));
  if (!winding) i_ = i_next;
  return std::clamp(p_.kp * e + i_ + d_ + ff, u_min_, u_max_);
}

}  // namespace ctrlbench
