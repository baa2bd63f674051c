# cmake --install: headers under include/ctrlbench/, libctrlbench, the ctrlbench and
# ctrlbench_microbench executables, and a CMake package: find_package(ctrlbench CONFIG REQUIRED)
# gives ctrlbench::sdk.
include(CMakePackageConfigHelpers)

set(CTRLBENCH_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/ctrlbench)

install(TARGETS ctrlbench_lib ctrlbench_sdk EXPORT ctrlbench-targets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ctrlbench)
# The installed executables are linked with their install RUNPATH in the build tree too, where
# libctrlbench lies at the same place relative to them (CMakeLists.txt), and are installed
# unchanged. A build RUNPATH that install rewrites is padded by CMake to make room for the new
# one ("/x/build:"), and the dynamic loader resolves that empty element against the current
# directory: a libm.so.6 planted where someone runs build/bench/ctrlbench would run its code
# before main (tests/runpath_test.sh). INSTALL_RPATH_USE_LINK_PATH adds the absolute
# directories of dependencies outside the system's (an NLopt installed under a prefix of its
# own, say), as the build RUNPATH had them.
set(CTRLBENCH_EXE_RPATH_PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}" BUILD_WITH_INSTALL_RPATH ON
    INSTALL_RPATH_USE_LINK_PATH ON)
install(TARGETS ctrlbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set_target_properties(ctrlbench PROPERTIES ${CTRLBENCH_EXE_RPATH_PROPERTIES})
# The microbenchmarks, which docs/plugins.md tells plugin authors to run with --plugin.
if(TARGET ctrlbench_microbench)
  install(TARGETS ctrlbench_microbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  set_target_properties(ctrlbench_microbench PROPERTIES ${CTRLBENCH_EXE_RPATH_PROPERTIES})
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
