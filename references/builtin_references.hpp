#pragma once
/// @file
/// Built-in references (step, sine, staircase, triangle, chirp) and the paper's set as
/// presets: step_1um … step_4um (5 ms), sine_5hz … sine_100hz (4 µm peak-to-peak, two
/// periods), stair_100x10nm and stair_1000x1nm (10 ms a stair), Section 4.

#include "framework/registries.hpp"

namespace ctrlbench {

void register_builtin_references(ReferenceRegistry& registry);

}  // namespace ctrlbench
