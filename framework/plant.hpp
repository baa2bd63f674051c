#pragma once
/// @file
/// The plant interface: a continuous-time system that the loop advances by one control period
/// under a held input (zero-order hold).

#include <string>

#include "framework/nominal_model.hpp"

namespace ctrlbench {

class Plant {
 public:
  virtual ~Plant() = default;

  /// Prepares a run at period `Ts` (s): discretises, sizes scratch space, puts the state at
  /// rest. May allocate and throw ConfigError.
  virtual void reset(double Ts) = 0;
  /// Advances by one period with the input `u` (V) held. Hot path: no allocation, no throw.
  virtual void advance(double u) noexcept = 0;

  virtual double position() const noexcept = 0;  ///< m
  virtual double velocity() const noexcept = 0;  ///< m/s
  /// True while every state is finite.
  virtual bool finite() const noexcept = 0;

  /// a1, a0, b of the nominal linear part (actuator limits are added by the actuator stage).
  virtual NominalModel nominal() const = 0;
  /// The integrator in use, resolved (e.g. "exact", "odeint_rosenbrock4").
  virtual std::string integrator() const = 0;
};

}  // namespace ctrlbench
