#include "framework/sampled_plant.hpp"

namespace ctrlbench {

SampledPlant::SampledPlant(std::unique_ptr<Plant> plant, const ActuatorConfig& actuator,
                           const SensorConfig& sensor)
    : plant_(std::move(plant)), actuator_(actuator), sensor_(sensor) {}

void SampledPlant::reset(double Ts, std::uint64_t seed) {
  plant_->reset(Ts);
  actuator_.reset(Ts);
  sensor_.reset(Ts, seed);
}

NominalModel SampledPlant::nominal() const {
  NominalModel m = plant_->nominal();
  m.u_min = actuator_.config().u_min;
  m.u_max = actuator_.config().u_max;
  return m;
}

}  // namespace ctrlbench
