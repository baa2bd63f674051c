target_sources(ctrlbench_framework PRIVATE params.cpp)
