# The metric table and the per-step accumulators that compute the metrics.
ctrlbench_layer_library(metrics metric_table.cpp metrics.cpp loop_health.cpp)
target_link_libraries(ctrlbench_metrics PUBLIC ctrlbench_core ctrlbench_framework)
