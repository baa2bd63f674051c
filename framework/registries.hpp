#pragma once
/// @file
/// The three registries a run looks names up in, and that built-ins and plugins fill.

#include "framework/controller.hpp"
#include "framework/reference.hpp"
#include "framework/registry.hpp"
#include "framework/sampled_plant.hpp"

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
