target_sources(ctrlbench_framework PRIVATE exception_text.cpp params.cpp scratch.cpp text_checks.cpp)
target_sources(ctrlbench_framework PRIVATE atomic_file.cpp interrupts.cpp json_file.cpp run_guard.cpp step_histogram.cpp)
