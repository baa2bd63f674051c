target_sources(ctrlbench_framework PRIVATE bl_smc.cpp builtin_controllers.cpp pid.cpp tsm_smdo.cpp)
