target_sources(ctrlbench_framework PRIVATE params.cpp scratch.cpp text_checks.cpp)
