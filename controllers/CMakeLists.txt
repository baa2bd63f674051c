# The built-in controllers; register_builtin_controllers adds them to a registry.
ctrlbench_layer_library(controllers adrc.cpp bl_smc.cpp builtin_controllers.cpp fixed_power.cpp
  lti_controller.cpp pid.cpp tsm_smdo.cpp)
target_link_libraries(ctrlbench_controllers PUBLIC ctrlbench_core ctrlbench_framework ctrlbench_lti)
