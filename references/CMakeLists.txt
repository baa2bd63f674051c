# The built-in references; register_builtin_references adds them to a registry.
ctrlbench_layer_library(references approach.cpp builtin_references.cpp waveforms.cpp)
target_link_libraries(ctrlbench_references PUBLIC ctrlbench_framework)
