target_sources(ctrlbench_framework PRIVATE context.cpp report.cpp reproduction.cpp summary.cpp)
