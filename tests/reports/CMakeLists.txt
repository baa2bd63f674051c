ctrlbench_test(reports_tests report_test.cpp reproduction_test.cpp compare_test.cpp)
