target_sources(ctrlbench_framework PRIVATE compare.cpp context.cpp report.cpp reproduction.cpp summary.cpp)
