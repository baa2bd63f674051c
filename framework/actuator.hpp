#pragma once
/// @file
/// The actuator stage between controller and plant: slew-rate limit, then voltage limits.
/// (A finite amplifier bandwidth is a plant state: SecondOrderPlantConfig.)

#include <limits>

#include "core/voltage_limits.hpp"
#include "framework/params.hpp"

namespace ctrlbench {

struct ActuatorConfig {
  double u_min = -std::numeric_limits<double>::infinity();  ///< V
  double u_max = std::numeric_limits<double>::infinity();   ///< V
  double slew_v_per_s = std::numeric_limits<double>::infinity();
};

class Actuator {
 public:
  explicit Actuator(const ActuatorConfig& c);
  void reset(double Ts) noexcept;
  /// The voltage applied for a command `u`; NaN passes through (the run is then diverged).
  double apply(double u) noexcept;
  /// True when the last command was cut by a limit.
  bool saturated() const noexcept { return saturated_; }
  const ActuatorConfig& config() const noexcept { return c_; }

 private:
  ActuatorConfig c_;
  VoltageLimits limits_;
  double max_step_ = std::numeric_limits<double>::infinity();
  double last_ = 0.0;
  bool saturated_ = false;
};

/// Parameters u_min_v, u_max_v, slew_v_per_s (all off by default).
ParamSpecs actuator_specs();
ActuatorConfig actuator_config(const ParamValues& p);

}  // namespace ctrlbench
