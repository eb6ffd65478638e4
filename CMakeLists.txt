cmake_minimum_required(VERSION 3.18)
project(explore VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(EXPLORE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(EXPLORE_BUILD_BENCH "Build the Google Benchmark binaries" ON)

find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(dlib REQUIRED)                # random forest regression (the paper's learner)
find_package(xgboost REQUIRED)             # xgboost_forest / xgboost_boosted regressors (C API)
find_package(Boost 1.71 REQUIRED)          # header-only Boost.Math (Student-t quantiles)
find_package(Open3D REQUIRED)              # 3D: mesh / point-cloud / image I/O, voxelisation helpers
find_package(octomap REQUIRED)             # 3D: OctoMap .bt import and export
# Optional: MPI spreads eval and training work units over processes (mpirun -np K explore ...).
option(EXPLORE_WITH_MPI "Build with MPI support when an MPI library is found" ON)
if(EXPLORE_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

add_compile_options(-Wall -Wextra -Wpedantic)

file(GLOB_RECURSE EXPLORE_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/explore/*.cpp)
add_library(explore_core STATIC ${EXPLORE_LIB_SOURCES})
target_include_directories(explore_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(explore_core PUBLIC Threads::Threads yaml-cpp nlohmann_json::nlohmann_json
                      Boost::boost PkgConfig::CAIRO dlib::dlib xgboost::xgboost Open3D::Open3D
                      ${OCTOMAP_LIBRARIES})
target_include_directories(explore_core SYSTEM PUBLIC ${OCTOMAP_INCLUDE_DIRS})
target_compile_definitions(explore_core PUBLIC EXPLORE_VERSION="${PROJECT_VERSION}")
if(MPI_CXX_FOUND)
  target_link_libraries(explore_core PUBLIC MPI::MPI_CXX)
  target_compile_definitions(explore_core PUBLIC EXPLORE_WITH_MPI=1)
  message(STATUS "explore: MPI support on (MPI ${MPI_CXX_VERSION})")
else()
  message(STATUS "explore: MPI not found; building without it (one process)")
endif()

add_executable(explore src/cli/main.cpp)
target_link_libraries(explore PRIVATE explore_core CLI11::CLI11)

if(EXPLORE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB EXPLORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*.cpp)
  add_executable(explore_tests ${EXPLORE_TEST_SOURCES})
  target_link_libraries(explore_tests PRIVATE explore_core GTest::gtest GTest::gtest_main)
  target_compile_definitions(explore_tests PRIVATE
      EXPLORE_BINARY="$<TARGET_FILE:explore>"
      EXPLORE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
      EXPLORE_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared"
      EXPLORE_DATA_CACHE="${CMAKE_SOURCE_DIR}/.cache/data")
  add_dependencies(explore_tests explore)
  include(GoogleTest)
  gtest_discover_tests(explore_tests DISCOVERY_TIMEOUT 60)
endif()

if(EXPLORE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(explore_bench bench/bench_gain.cpp)
  target_link_libraries(explore_bench PRIVATE explore_core benchmark::benchmark)
  # Our information gain against an OctoMap castRay / computeRayKeys reference (docs/PERFORMANCE.md).
  add_executable(explore_bench_octomap_reference bench/bench_octomap_reference.cpp)
  target_link_libraries(explore_bench_octomap_reference PRIVATE explore_core)
  add_executable(explore_bench_3d bench/bench_3d.cpp)
  target_link_libraries(explore_bench_3d PRIVATE explore_core benchmark::benchmark)
  # Held-out comparison of the regressor kinds on a dataset.bin (docs/LEARNING-REGRESSORS.md).
  add_executable(explore_bench_regressors bench/bench_regressors.cpp)
  target_link_libraries(explore_bench_regressors PRIVATE explore_core)
endif()
