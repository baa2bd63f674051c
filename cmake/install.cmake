# cmake --install: headers under include/ctrlbench/, libctrlbench, the ctrlbench and
# ctrlbench_microbench executables, and a CMake package: find_package(ctrlbench CONFIG REQUIRED)
# gives ctrlbench::sdk.
include(CMakePackageConfigHelpers)

set(CTRLBENCH_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/ctrlbench)

install(TARGETS ctrlbench_lib ctrlbench_sdk EXPORT ctrlbench-targets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ctrlbench)
install(TARGETS ctrlbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set_target_properties(ctrlbench PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
# The microbenchmarks, which the README tells plugin authors to run with --plugin.
if(TARGET ctrlbench_microbench)
  install(TARGETS ctrlbench_microbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  set_target_properties(ctrlbench_microbench PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()

# The SDK's headers: the two layers a plugin's code may include from (cmake/layers.txt).
foreach(dir core framework)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ctrlbench/${dir}
          FILES_MATCHING PATTERN "*.hpp")
endforeach()

install(EXPORT ctrlbench-targets NAMESPACE ctrlbench:: DESTINATION ${CTRLBENCH_CMAKE_DIR}
        FILE ctrlbench-targets.cmake)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ctrlbench-config.cmake.in
                              ${PROJECT_BINARY_DIR}/ctrlbench-config.cmake
                              INSTALL_DESTINATION ${CTRLBENCH_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ctrlbench-config-version.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ctrlbench-config.cmake ${PROJECT_BINARY_DIR}/ctrlbench-config-version.cmake
        DESTINATION ${CTRLBENCH_CMAKE_DIR})
