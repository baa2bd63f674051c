#pragma once
/// @file
/// Every built-in registry, filled.

#include "controllers/builtin_controllers.hpp"
#include "plants/builtin_plants.hpp"
#include "references/builtin_references.hpp"

namespace ctrlbench {

struct Registries {
  ControllerRegistry controllers{"controller"};
  PlantRegistry plants{"plant"};
  ReferenceRegistry references{"reference"};
};

/// Registries holding all built-ins.
Registries builtin_registries();

}  // namespace ctrlbench
