#pragma once
/// @file
/// What the loop drives: actuator stage → plant → sensor stage, one control period at a time.

#include <cstdint>
#include <memory>

#include "framework/actuator.hpp"
#include "framework/plant.hpp"
#include "framework/sensor.hpp"

namespace ctrlbench {

class SampledPlant {
 public:
  SampledPlant(std::unique_ptr<Plant> plant, const ActuatorConfig& actuator,
               const SensorConfig& sensor);

  /// Starts a run at period `Ts` (s); `seed` seeds the sensor noise.
  void reset(double Ts, std::uint64_t seed);
  /// The sensor's reading at the current instant.
  Measurement measure() noexcept { return sensor_.measure(plant_->position(), plant_->velocity()); }
  /// Applies the command `u` (V) through the actuator for one period; returns the applied voltage.
  double apply(double u) noexcept {
    const double v = actuator_.apply(u);
    plant_->advance(v);
    return v;
  }
  bool saturated() const noexcept { return actuator_.saturated(); }
  /// measure() and apply() with `plant` standing for plant(), as its concrete type `P` (or
  /// Plant): a loop that knows the type calls it directly (sim/closed_loop.hpp).
  template <class P>
  Measurement measure_with(const P& plant) noexcept {
    return sensor_.measure(plant.position(), plant.velocity());
  }
  template <class P>
  double apply_with(P& plant, double u) noexcept {
    const double v = actuator_.apply(u);
    plant.advance(v);
    return v;
  }

  /// The plant's nominal model with the actuator's limits.
  NominalModel nominal() const;
  const Plant& plant() const noexcept { return *plant_; }
  Plant& plant() noexcept { return *plant_; }

 private:
  std::unique_ptr<Plant> plant_;
  Actuator actuator_;
  Sensor sensor_;
};

}  // namespace ctrlbench
