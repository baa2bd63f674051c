target_sources(ctrlbench_framework PRIVATE builtins.cpp hysteresis_loop.cpp metrics.cpp recorded_inputs.cpp
  simulate.cpp trace.cpp)

add_executable(ctrlbench main.cpp)
target_link_libraries(ctrlbench PRIVATE ctrlbench_framework CLI11::CLI11 ctrlbench_options)

if(CTRLBENCH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(ctrlbench_microbench microbench/plant_bench.cpp microbench/controller_bench.cpp)
  target_link_libraries(ctrlbench_microbench PRIVATE ctrlbench_framework benchmark::benchmark
                        ctrlbench_options)
endif()
