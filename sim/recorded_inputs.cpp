#include "sim/recorded_inputs.hpp"

namespace ctrlbench {

std::vector<Sample> record_inputs(SampledPlant& plant, Controller& controller, const Reference& reference,
                                  const SimConfig& config, std::size_t max_samples) {
  SimConfig quiet = config;
  quiet.input_samples = max_samples;
  quiet.decimation = 1'000'000'000;  // no trace rows needed
  return simulate(plant, controller, reference, quiet).inputs;
}

}  // namespace ctrlbench
