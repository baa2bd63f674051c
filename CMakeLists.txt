cmake_minimum_required(VERSION 3.25)
project(ctrlbench VERSION 0.1.0 DESCRIPTION "Benchmark and compare feedback controllers" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CTRLBENCH_WERROR "Treat warnings as errors" OFF)
option(CTRLBENCH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CTRLBENCH_BUILD_TESTS "Build the GoogleTest suites" ON)
option(CTRLBENCH_BUILD_BENCHMARKS "Build the Google Benchmark microbenchmarks" ON)
option(CTRLBENCH_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; a build directory of its own)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(CLI11 REQUIRED)
# NLopt (Debian libnlopt-cxx-dev) for ctrlbench tune. Debian ships its C and C++ builds as two
# packages with one config name, NLopt; either target serves nlopt.hpp, which is header-only
# over the C API.
find_package(NLopt 2.7 CONFIG REQUIRED)
if(TARGET NLopt::nlopt_cxx)
  set(CTRLBENCH_NLOPT NLopt::nlopt_cxx)
else()
  set(CTRLBENCH_NLOPT NLopt::nlopt)
endif()

# Warnings and sanitizers for every target of this project (not for imported ones).
add_library(ctrlbench_options INTERFACE)
# -fno-math-errno: nothing reads errno, and it lets sqrt inline without a library fallback.
target_compile_options(ctrlbench_options INTERFACE -Wall -Wextra -Wpedantic -fno-math-errno
                       $<$<BOOL:${CTRLBENCH_WERROR}>:-Werror>)
if(CTRLBENCH_SANITIZE)
  target_compile_options(ctrlbench_options INTERFACE -fsanitize=address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(ctrlbench_options INTERFACE -fsanitize=address,undefined)
endif()
if(CTRLBENCH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CTRLBENCH_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  # Everything the targets reach is instrumented for coverage and checked by ASan and UBSan.
  target_compile_options(ctrlbench_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(ctrlbench_options INTERFACE -fsanitize=address,undefined)
endif()

# What a report's context block says about the build.
execute_process(COMMAND git describe --always --dirty --abbrev=12
                WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                OUTPUT_VARIABLE CTRLBENCH_GIT_SHA OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT CTRLBENCH_GIT_SHA)
  set(CTRLBENCH_GIT_SHA "unknown")
endif()
string(TOUPPER "${CMAKE_BUILD_TYPE}" _build_type_upper)
set(CTRLBENCH_FLAGS_STRING "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_build_type_upper}} -Wall -Wextra -Wpedantic -fno-math-errno")
if(CTRLBENCH_SANITIZE)
  string(APPEND CTRLBENCH_FLAGS_STRING " -fsanitize=address,undefined")
endif()
if(CTRLBENCH_FUZZ)
  string(APPEND CTRLBENCH_FLAGS_STRING " -fsanitize=fuzzer-no-link,address,undefined")
endif()
string(STRIP "${CTRLBENCH_FLAGS_STRING}" CTRLBENCH_FLAGS_STRING)
configure_file(core/build_info.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/build_info.hpp @ONLY)

include(GNUInstallDirs)

# One library a folder, one folder a layer (cmake/layers.txt): each is an object library whose
# target_link_libraries names the folders below it that it uses. Every layer but tune/ and cli/
# goes into one shared library, libctrlbench.so (ctrlbench_lib): the ctrlbench executable and
# plugins link the same copy, so a plugin's entries live in the registries the executable reads.
add_library(ctrlbench_base INTERFACE)
target_include_directories(ctrlbench_base INTERFACE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(ctrlbench_base INTERFACE Eigen3::Eigen nlohmann_json::nlohmann_json Boost::headers)

# An object library of the layer `folder` (its CMakeLists.txt then names what it uses).
function(ctrlbench_layer_library folder)
  add_library(ctrlbench_${folder} OBJECT ${ARGN})
  target_link_libraries(ctrlbench_${folder} PUBLIC ctrlbench_base PRIVATE ctrlbench_options)
  # Calls within the library need not go through the PLT: nothing interposes its symbols.
  target_compile_options(ctrlbench_${folder} PRIVATE -fno-semantic-interposition)
  set_target_properties(ctrlbench_${folder} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# The executables stay where scripts and users find them: build/bench/.
set(CTRLBENCH_EXE_DIR ${CMAKE_CURRENT_BINARY_DIR}/bench)

set(CTRLBENCH_SHARED_LAYERS core framework lti controllers plants references plugins metrics sim results bench
    reports compare)
foreach(_layer IN LISTS CTRLBENCH_SHARED_LAYERS ITEMS tune cli)
  add_subdirectory(${_layer})
endforeach()
if(CTRLBENCH_BUILD_BENCHMARKS)
  add_subdirectory(microbench)
endif()

add_library(ctrlbench_lib SHARED)
target_include_directories(ctrlbench_lib PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/ctrlbench>)
target_link_libraries(ctrlbench_lib
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Boost::headers
  PRIVATE ctrlbench_options)
foreach(_layer IN LISTS CTRLBENCH_SHARED_LAYERS)
  target_link_libraries(ctrlbench_lib PRIVATE ctrlbench_${_layer})
endforeach()
# Built where it is installed relative to the executables (build/lib beside build/bench), so
# that they find it through the same $ORIGIN RUNPATH in both trees (cmake/install.cmake).
set_target_properties(ctrlbench_lib PROPERTIES OUTPUT_NAME ctrlbench EXPORT_NAME lib
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})

# What a plugin links: ctrlbench::sdk (it installs the headers of core/ and framework/ only).
add_library(ctrlbench_sdk INTERFACE)
target_link_libraries(ctrlbench_sdk INTERFACE ctrlbench_lib)
set_target_properties(ctrlbench_sdk PROPERTIES EXPORT_NAME sdk)
add_library(ctrlbench::sdk ALIAS ctrlbench_sdk)

include(cmake/install.cmake)

if(CTRLBENCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CTRLBENCH_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
