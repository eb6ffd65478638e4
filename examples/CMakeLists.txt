# Builds the examples against an installed explore package:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=/path/to/prefix && cmake --build build-examples
cmake_minimum_required(VERSION 3.18)
project(explore_examples LANGUAGES CXX)
find_package(explore 0.2 REQUIRED)
add_executable(planner_scan_loop planner_scan_loop.cpp)
target_link_libraries(planner_scan_loop PRIVATE explore::explore)
target_compile_features(planner_scan_loop PRIVATE cxx_std_17)
