# The views of a report: terminal tables, CSV export, the reproduction table, the HTML page.
ctrlbench_layer_library(reports export_csv.cpp page/figure.cpp page/html_job.cpp
  page/html_report.cpp page/monte_carlo_figures.cpp page/page_traces.cpp page/timing_cdf.cpp
  page/tuning_figure.cpp reproduction.cpp run_table.cpp summary.cpp)
target_link_libraries(ctrlbench_reports PUBLIC ctrlbench_bench ctrlbench_core ctrlbench_results
                      ctrlbench_sim)
