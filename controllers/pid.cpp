#include "controllers/pid.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "framework/params.hpp"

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
  limits_ = VoltageLimits(m.u_min, m.u_max);
  i_ = d_ = e_prev_ = 0.0;
  first_ = true;
}

}  // namespace ctrlbench
