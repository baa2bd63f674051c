ctrlbench_test(metrics_tests metrics_test.cpp metric_names_test.cpp frequency_response_test.cpp loop_health_test.cpp
               stability_measures_test.cpp)
