#pragma once
/// @file
/// Every built-in registry, filled.

#include "controllers/builtin_controllers.hpp"
#include "framework/registries.hpp"
#include "plants/builtin_plants.hpp"
#include "references/builtin_references.hpp"

namespace ctrlbench {

/// Registries holding all built-ins.
Registries builtin_registries();

}  // namespace ctrlbench
