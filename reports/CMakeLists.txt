target_sources(ctrlbench_framework PRIVATE compare.cpp context.cpp html_report.cpp merge.cpp metric_table.cpp monte_carlo.cpp monte_carlo_figures.cpp stats/statistics.cpp stats/shift.cpp export_csv.cpp report.cpp reproduction.cpp
  run_table.cpp summary.cpp timing_cdf.cpp tuning_figure.cpp)
target_sources(ctrlbench_framework PRIVATE figure.cpp)
