target_sources(ctrlbench_framework PRIVATE elf_check.cpp loader.cpp)
target_link_libraries(ctrlbench_framework PRIVATE ${CMAKE_DL_LIBS})
