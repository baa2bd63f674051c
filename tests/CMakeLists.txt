find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per folder, mirroring the source tree.
function(ctrlbench_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ctrlbench_framework GTest::gtest GTest::gtest_main
                        GTest::gmock ctrlbench_options)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)
add_subdirectory(plants)
add_subdirectory(references)
add_subdirectory(controllers)
add_subdirectory(reports)
add_subdirectory(cli)
add_subdirectory(plugins)
add_subdirectory(bench)
add_subdirectory(tune)
add_subdirectory(slurm)
