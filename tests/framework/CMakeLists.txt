ctrlbench_test(framework_tests params_test.cpp)
