ctrlbench_test(architecture_tests layering_test.cpp)
target_compile_definitions(architecture_tests PRIVATE CTRLBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
