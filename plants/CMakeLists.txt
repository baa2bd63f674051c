target_sources(ctrlbench_framework PRIVATE
  actuator.cpp bouc_wen.cpp builtin_plants.cpp dopri5_integrator.cpp rosenbrock4_integrator.cpp
  sampled_plant.cpp second_order_plant.cpp sensor.cpp zoh_discretization.cpp)
# Boost 1.74's uBLAS (under odeint's rosenbrock4) does not compile as C++20.
set_source_files_properties(rosenbrock4_integrator.cpp TARGET_DIRECTORY ctrlbench_framework PROPERTIES COMPILE_OPTIONS "-std=c++17")
