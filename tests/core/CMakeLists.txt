ctrlbench_test(core_tests csv_cell_test.cpp text_checks_test.cpp)
target_sources(core_tests PRIVATE atomic_file_test.cpp interrupts_test.cpp json_file_test.cpp step_histogram_test.cpp
               voltage_limits_test.cpp worker_pool_test.cpp exact_tests_test.cpp multiplicity_test.cpp)
