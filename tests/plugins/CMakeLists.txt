# Test plugins, built as the example is (MODULE libraries linked to ctrlbench::sdk).
foreach(name good no_entry abi_mismatch duplicate misbehaving hostile throwing_register slash_name bad_default
             failing_loop)
  add_library(test_${name}_plugin MODULE ${name}_plugin.cpp)
  target_link_libraries(test_${name}_plugin PRIVATE ctrlbench::sdk ctrlbench_options)
  list(APPEND test_plugin_defs "PLUGIN_${name}=\"$<TARGET_FILE:test_${name}_plugin>\"")
endforeach()
# The good plugin again, compiled without optimisation as a plugin project without a build type
# is: its timing is marked unoptimised.
add_library(test_unoptimized_plugin MODULE good_plugin.cpp)
target_link_libraries(test_unoptimized_plugin PRIVATE ctrlbench::sdk ctrlbench_options)
target_compile_options(test_unoptimized_plugin PRIVATE -O0)
list(APPEND test_plugin_defs "PLUGIN_unoptimized=\"$<TARGET_FILE:test_unoptimized_plugin>\"")

ctrlbench_test(plugins_tests plugin_loading_test.cpp)
target_compile_definitions(plugins_tests PRIVATE ${test_plugin_defs} CTRLBENCH_EXE="$<TARGET_FILE:ctrlbench>")
add_dependencies(plugins_tests ctrlbench test_good_plugin test_no_entry_plugin test_abi_mismatch_plugin
                 test_duplicate_plugin test_misbehaving_plugin test_hostile_plugin test_throwing_register_plugin
                 test_slash_name_plugin test_bad_default_plugin test_unoptimized_plugin)

# The microbenchmarks with failing plugins (where they are built).
if(CTRLBENCH_BUILD_BENCHMARKS)
  ctrlbench_test(microbench_tests microbench_test.cpp)
  target_compile_definitions(microbench_tests PRIVATE ${test_plugin_defs}
                             CTRLBENCH_MICROBENCH="$<TARGET_FILE:ctrlbench_microbench>")
  add_dependencies(microbench_tests ctrlbench_microbench test_hostile_plugin test_failing_loop_plugin)
endif()

# The whole user story: install ctrlbench, build examples/plugin against the installed
# package as a separate project, run a suite with it.
add_test(NAME InstalledPackage.ExamplePluginBuildsAndRuns
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_and_run_example.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(InstalledPackage.ExamplePluginBuildsAndRuns PROPERTIES TIMEOUT 600)
