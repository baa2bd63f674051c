#pragma once
/// @file
/// The built-in controllers: tsm_smdo (the paper's TSM+SMDO), tsm (without observer),
/// bl_smc (boundary-layer SMC) and pid. Added by this explicit function, not by static
/// initialisers; plugins add theirs to the same registry.

#include "framework/registries.hpp"

namespace ctrlbench {

void register_builtin_controllers(ControllerRegistry& registry);

}  // namespace ctrlbench
