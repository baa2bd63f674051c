ctrlbench_test(bench_tests callgrind_dump_test.cpp case_test.cpp suite_test.cpp runner_test.cpp shard_test.cpp
               nanopositioner_suite_test.cpp monte_carlo_test.cpp)
