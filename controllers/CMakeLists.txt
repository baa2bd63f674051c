target_sources(ctrlbench_framework PRIVATE adrc.cpp bl_smc.cpp builtin_controllers.cpp fixed_power.cpp pid.cpp tsm_smdo.cpp)
