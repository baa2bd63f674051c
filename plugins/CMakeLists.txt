# The plugin loader: checks a shared library's file and ELF, then calls its entry point.
ctrlbench_layer_library(plugins elf_check.cpp loader.cpp)
target_link_libraries(ctrlbench_plugins PUBLIC ctrlbench_core ctrlbench_framework)
target_link_libraries(ctrlbench_plugins PRIVATE ${CMAKE_DL_LIBS})
