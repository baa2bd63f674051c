ctrlbench_test(core_tests params_test.cpp text_checks_test.cpp)
