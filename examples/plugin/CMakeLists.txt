# An out-of-tree ctrlbench plugin: a super-twisting sliding mode controller.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<where ctrlbench is installed>
#   cmake --build build
#   ctrlbench run suite.json --plugin build/libsuper_twisting.so
cmake_minimum_required(VERSION 3.25)
project(super_twisting_plugin LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(ctrlbench 0.1 CONFIG REQUIRED)

add_library(super_twisting MODULE super_twisting.cpp)
target_link_libraries(super_twisting PRIVATE ctrlbench::sdk)
target_compile_options(super_twisting PRIVATE -Wall -Wextra -Wpedantic)
