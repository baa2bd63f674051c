#pragma once
/// @file
/// The three registries a run looks names up in, and that built-ins and plugins fill.

#include "controllers/builtin_controllers.hpp"
#include "plants/builtin_plants.hpp"
#include "references/builtin_references.hpp"

namespace ctrlbench {

struct Registries {
  ControllerRegistry controllers{"controller"};
  PlantRegistry plants{"plant"};
  ReferenceRegistry references{"reference"};
};

}  // namespace ctrlbench
