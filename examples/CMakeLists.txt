# Builds the examples against an installed explore package:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=/path/to/prefix && cmake --build build-examples
cmake_minimum_required(VERSION 3.18)
project(explore_examples LANGUAGES CXX)
find_package(explore 0.4 REQUIRED COMPONENTS core)
# The full library: a Planner configured from the CLI's YAML (explore::explore).
add_executable(planner_scan_loop planner_scan_loop.cpp)
target_link_libraries(planner_scan_loop PRIVATE explore::explore)
target_compile_features(planner_scan_loop PRIVATE cxx_std_17)
# The core component alone: a Planner configured in code (explore::core).
add_executable(planner_core_only planner_core_only.cpp)
target_link_libraries(planner_core_only PRIVATE explore::core)
target_compile_features(planner_core_only PRIVATE cxx_std_17)
