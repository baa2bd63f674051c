#include "framework/actuator.hpp"

#include <algorithm>
#include <cmath>

namespace ctrlbench {

Actuator::Actuator(const ActuatorConfig& c) : c_(c), limits_(c.u_min, c.u_max) {
  if (!(c.u_min < c.u_max)) {
    throw ConfigError("plant.u_min_v = " + format_value(c.u_min) + " must be below u_max_v = " +
                      format_value(c.u_max));
  }
  if (!(c.slew_v_per_s > 0)) {  // inf (no limit) is allowed here, unlike in require_in
    throw ConfigError("plant.slew_v_per_s = " + format_value(c.slew_v_per_s) +
                      " is outside the allowed range (0, inf]");
  }
}

void Actuator::reset(double Ts) noexcept {
  max_step_ = c_.slew_v_per_s * Ts;
  last_ = 0.0;
  saturated_ = false;
}

double Actuator::apply(double u) noexcept {
  double v = u;
  if (std::isfinite(max_step_)) v = std::clamp(v, last_ - max_step_, last_ + max_step_);
  v = limits_.apply(v);
  saturated_ = v != u && !std::isnan(u);
  last_ = v;
  return v;
}

ParamSpecs actuator_specs() {
  const double inf = std::numeric_limits<double>::infinity();
  return {
      ParamSpec::number("u_min_v", -inf, "V", Range::any(), "lower amplifier limit (-inf: none)"),
      ParamSpec::number("u_max_v", inf, "V", Range::any(), "upper amplifier limit (inf: none)"),
      ParamSpec::number("slew_v_per_s", inf, "V/s", Range::positive(),
                        "amplifier slew-rate limit (inf: none)"),
  };
}

ActuatorConfig actuator_config(const ParamValues& p) {
  return {p.number("u_min_v"), p.number("u_max_v"), p.number("slew_v_per_s")};
}

}  // namespace ctrlbench
