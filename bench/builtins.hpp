#pragma once
/// @file
/// Every built-in registry, filled.

#include "plugins/registries.hpp"

namespace ctrlbench {

/// Registries holding all built-ins.
Registries builtin_registries();

}  // namespace ctrlbench
