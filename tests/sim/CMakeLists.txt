ctrlbench_test(sim_tests simulate_test.cpp closed_loop_test.cpp hysteresis_loop_test.cpp timing_test.cpp)
