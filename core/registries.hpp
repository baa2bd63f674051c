#pragma once
/// @file
/// The three registries a run looks names up in, and that built-ins and plugins fill.

#include "controllers/controller.hpp"
#include "core/registry.hpp"
#include "plants/sampled_plant.hpp"
#include "references/reference.hpp"

namespace ctrlbench {

using ControllerRegistry = Registry<Controller>;
using PlantRegistry = Registry<SampledPlant>;
using ReferenceRegistry = Registry<Reference>;

struct Registries {
  ControllerRegistry controllers{"controller"};
  PlantRegistry plants{"plant"};
  ReferenceRegistry references{"reference"};
};

}  // namespace ctrlbench
