target_sources(ctrlbench_framework PRIVATE context.cpp report.cpp summary.cpp)
