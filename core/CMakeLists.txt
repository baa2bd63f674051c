# Units, errors, JSON reading, safe files, small numerics and statistics: nothing of ctrlbench
# above the level of a value.
ctrlbench_layer_library(core atomic_file.cpp csv_cell.cpp exception_text.cpp interrupts.cpp
  json_field.cpp json_file.cpp memory_budget.cpp run_guard.cpp same_file.cpp scratch.cpp stats/exact_tests.cpp stats/multiplicity.cpp stats/shift.cpp stats/statistics.cpp step_histogram.cpp text_checks.cpp)
