target_sources(ctrlbench_framework PRIVATE params.cpp scratch.cpp text_checks.cpp)
target_sources(ctrlbench_framework PRIVATE atomic_file.cpp json_file.cpp)
