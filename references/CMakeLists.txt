target_sources(ctrlbench_framework PRIVATE approach.cpp builtin_references.cpp waveforms.cpp)
