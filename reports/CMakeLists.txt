target_sources(ctrlbench_framework PRIVATE compare.cpp context.cpp html_report.cpp merge.cpp report.cpp reproduction.cpp
  summary.cpp)
