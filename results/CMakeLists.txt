# The report model and its JSON form: what a run produced, read and written.
ctrlbench_layer_library(results context.cpp monte_carlo.cpp report.cpp)
target_link_libraries(ctrlbench_results PUBLIC ctrlbench_core ctrlbench_metrics ctrlbench_sim)
