#pragma once
/// @file
/// The inputs a controller saw in a closed-loop run, for replaying through a fresh instance:
/// timing measures Controller::step alone, on realistic values (design.md §8).

#include <cstddef>
#include <vector>

#include "sim/simulate.hpp"

namespace ctrlbench {

/// Runs the loop and keeps up to `max_samples` of the samples the controller saw, spread
/// evenly over the run.
std::vector<Sample> record_inputs(SampledPlant& plant, Controller& controller, const Reference& reference,
                                  const SimConfig& config, std::size_t max_samples);

}  // namespace ctrlbench
