ctrlbench_test(core_tests params_test.cpp)
