ctrlbench_test(bench_tests simulate_test.cpp closed_loop_test.cpp callgrind_dump_test.cpp hysteresis_loop_test.cpp metrics_test.cpp suite_test.cpp
               runner_test.cpp shard_test.cpp timing_test.cpp
               frequency_response_test.cpp nanopositioner_suite_test.cpp metric_names_test.cpp
               monte_carlo_test.cpp)
