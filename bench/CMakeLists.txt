# suites/*.json compiled in as string literals (one source of truth: the files).
file(GLOB _suite_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/suites/*.json)
list(SORT _suite_files)
# An edited suite file re-runs the configure step that embeds it (the glob alone notices only
# added or removed files).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_suite_files})
set(CTRLBENCH_SUITE_TEXTS "")
foreach(_f IN LISTS _suite_files)
  file(READ ${_f} _text)
  string(APPEND CTRLBENCH_SUITE_TEXTS "    R\"ctrlbench_suite(${_text})ctrlbench_suite\",\n")
endforeach()
configure_file(builtin_suites_data.hpp.in ${PROJECT_BINARY_DIR}/generated/bench/builtin_suites_data.hpp @ONLY)

target_sources(ctrlbench_framework PRIVATE builtin_suites.cpp builtins.cpp hysteresis_loop.cpp metric_names.cpp metrics.cpp recorded_inputs.cpp timing.cpp
  child_process.cpp cost/cost.cpp html_job.cpp preflight.cpp progress.cpp run_estimate.cpp runner.cpp shard.cpp simulate.cpp suite.cpp trace.cpp
  montecarlo/uncertainty.cpp)
# SHA-256 of a suite, for the identity of its shards.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
target_link_libraries(ctrlbench_framework PRIVATE OpenSSL::Crypto)

# The command line: one file a subcommand (bench/cli/subcommands.cpp lists them); the engine
# above knows nothing of it.
add_executable(ctrlbench cli/main.cpp cli/subcommands.cpp cli/inputs.cpp cli/demo.cpp cli/run.cpp cli/merge.cpp
  cli/reproduce.cpp cli/compare.cpp cli/cost.cpp cli/report.cpp cli/list.cpp cli/tune.cpp cli/export.cpp)
target_link_libraries(ctrlbench PRIVATE ctrlbench_framework ctrlbench_tune CLI11::CLI11 ctrlbench_options)

if(CTRLBENCH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(ctrlbench_microbench microbench/main.cpp microbench/plant_bench.cpp microbench/controller_bench.cpp)
  target_link_libraries(ctrlbench_microbench PRIVATE ctrlbench_framework benchmark::benchmark
                        ctrlbench_options)
endif()
