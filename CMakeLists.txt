cmake_minimum_required(VERSION 3.18)
# The version is written once, in include/explore/version.h (its EXPLORE_VERSION_* macros).
foreach(part MAJOR MINOR PATCH)
  file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/include/explore/version.h line REGEX "^#define EXPLORE_VERSION_${part} [0-9]+$")
  string(REGEX REPLACE "^#define EXPLORE_VERSION_${part} " "" explore_version_${part} "${line}")
endforeach()
project(explore VERSION ${explore_version_MAJOR}.${explore_version_MINOR}.${explore_version_PATCH} LANGUAGES CXX)
file(STRINGS ${CMAKE_SOURCE_DIR}/include/explore/version.h explore_version_string REGEX "^#define EXPLORE_VERSION_STRING ")
if(NOT explore_version_string STREQUAL "#define EXPLORE_VERSION_STRING \"${PROJECT_VERSION}\"")
  message(FATAL_ERROR "include/explore/version.h: EXPLORE_VERSION_STRING does not match the MAJOR.MINOR.PATCH macros (${PROJECT_VERSION})")
endif()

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
find_package(ZLIB REQUIRED)                # gzip of the HTML report's data files
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

add_compile_options(-Wall -Wextra -Wpedantic)

# Sanitizer builds (scripts/test-sanitizers.sh, docs/ROBUSTNESS.md "Sanitizers"): every target below is
# compiled and linked with -fsanitize=<EXPLORE_SANITIZE>; any finding, UBSan's included, fails the test.
set(EXPLORE_SANITIZE "" CACHE STRING "Sanitizers for every target: \"address,undefined\", \"thread\" or empty")
if(EXPLORE_SANITIZE)
  if(NOT EXPLORE_SANITIZE MATCHES "^(address,undefined|undefined,address|address|undefined|thread)$")
    message(FATAL_ERROR "EXPLORE_SANITIZE=${EXPLORE_SANITIZE}: use address,undefined or thread")
  endif()
  set(explore_sanitize_flags -fsanitize=${EXPLORE_SANITIZE})
  if(EXPLORE_SANITIZE MATCHES "undefined" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    list(APPEND explore_sanitize_flags -fsanitize=float-cast-overflow)  # in clang's "undefined", not gcc's
  endif()
  if(EXPLORE_SANITIZE MATCHES "address")
    add_compile_definitions(_GLIBCXX_ASSERTIONS)  # bounds checks in std::vector::operator[] and friends
  endif()
  add_compile_options(${explore_sanitize_flags} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(${explore_sanitize_flags})
  message(STATUS "explore: sanitizers on (${EXPLORE_SANITIZE})")
endif()

# --- The library, in components along the layers (docs/ARCHITECTURE.md, "Components") --------------
# Each component is an object library compiled once, made into a static archive for the binaries built
# here (the CLI, the tests, Python, ROS) and into a shared library for the install. The folders of
# src/explore/ each belong to one component, in the levels of scripts/check_layers.py:
#   core    grids, sensors, belief, gain, episodes, the oracle, the heuristics and the online Planner
#   io      map, mesh, point-cloud, OctoMap and TUM import and export (Open3D, OctoMap)
#   learn   features, regressors, training, the learned policy, MPI work units (dlib, XGBoost, MPI)
#   report  the Cairo pictures (Cairo)
#   full    configurations, evaluation, the HTML report, the rest of the public API (libexplore.so)
# io, learn and report are each built on core alone, full on all four. A shared component is linked with
# --no-undefined, so a folder that calls into a component it does not depend on fails the build.
set(EXPLORE_COMPONENTS core io learn report full)
set(EXPLORE_FOLDERS_core core world sensor belief gain episode oracle policy online)
set(EXPLORE_FOLDERS_io io)
set(EXPLORE_FOLDERS_learn learn)
set(EXPLORE_FOLDERS_report report)
set(EXPLORE_FOLDERS_full experiment eval api)
set(EXPLORE_DEPENDS_core "")
set(EXPLORE_DEPENDS_io core)
set(EXPLORE_DEPENDS_learn core)
set(EXPLORE_DEPENDS_report core)
set(EXPLORE_DEPENDS_full report learn io core)  # in link order: a static archive before what it needs

# What every component's sources compile with (the in-tree include paths, header-only libraries).
add_library(explore_build_flags INTERFACE)
target_include_directories(explore_build_flags INTERFACE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(explore_build_flags INTERFACE Threads::Threads nlohmann_json::nlohmann_json Boost::boost ZLIB::ZLIB)
target_compile_definitions(explore_build_flags INTERFACE EXPLORE_VERSION="${PROJECT_VERSION}")

set(explore_assigned_folders "")
foreach(component ${EXPLORE_COMPONENTS})
  set(sources "")
  foreach(folder ${EXPLORE_FOLDERS_${component}})
    if(NOT IS_DIRECTORY ${CMAKE_SOURCE_DIR}/src/explore/${folder})
      message(FATAL_ERROR "EXPLORE_FOLDERS_${component}: src/explore/${folder} does not exist")
    endif()
    file(GLOB_RECURSE folder_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/explore/${folder}/*.cpp)
    list(APPEND sources ${folder_sources})
    list(APPEND explore_assigned_folders ${folder})
  endforeach()
  add_library(explore_${component}_objects OBJECT ${sources})
  set_target_properties(explore_${component}_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(explore_${component}_objects PUBLIC explore_build_flags)
  add_library(explore_${component}_static STATIC $<TARGET_OBJECTS:explore_${component}_objects>)
  target_link_libraries(explore_${component}_static PUBLIC explore_build_flags)
  foreach(dependency ${EXPLORE_DEPENDS_${component}})
    target_link_libraries(explore_${component}_static PUBLIC explore_${dependency}_static)
  endforeach()
endforeach()
# Every folder of src/explore/ is in a component (a new folder needs its line above and in check_layers.py).
file(GLOB explore_folders LIST_DIRECTORIES true RELATIVE ${CMAKE_SOURCE_DIR}/src/explore ${CMAKE_SOURCE_DIR}/src/explore/*)
foreach(folder ${explore_folders})
  if(IS_DIRECTORY ${CMAKE_SOURCE_DIR}/src/explore/${folder} AND NOT folder IN_LIST explore_assigned_folders)
    message(FATAL_ERROR "src/explore/${folder} is in no component: add it to an EXPLORE_FOLDERS_* list in CMakeLists.txt")
  endif()
endforeach()

# Each component's own third-party libraries: on its objects (to compile) and on its archive (to link).
function(explore_component_uses component visibility)
  target_link_libraries(explore_${component}_objects PUBLIC ${ARGN})
  target_link_libraries(explore_${component}_static ${visibility} ${ARGN})
endfunction()
explore_component_uses(io PUBLIC Open3D::Open3D ${OCTOMAP_LIBRARIES} yaml-cpp)  # yaml-cpp: a SLAM map's .yaml
target_include_directories(explore_io_objects SYSTEM PUBLIC ${OCTOMAP_INCLUDE_DIRS})
target_include_directories(explore_io_static SYSTEM PUBLIC ${OCTOMAP_INCLUDE_DIRS})
explore_component_uses(learn PUBLIC dlib::dlib xgboost::xgboost)
explore_component_uses(report PUBLIC PkgConfig::CAIRO)
explore_component_uses(full PUBLIC yaml-cpp)
if(MPI_CXX_FOUND)
  explore_component_uses(learn PUBLIC MPI::MPI_CXX)
  target_compile_definitions(explore_learn_objects PUBLIC EXPLORE_WITH_MPI=1)
  target_compile_definitions(explore_learn_static PUBLIC EXPLORE_WITH_MPI=1)
  message(STATUS "explore: MPI support on (MPI ${MPI_CXX_VERSION})")
else()
  message(STATUS "explore: MPI not found; building without it (one process)")
endif()
# The full library's sources include the other components' headers.
target_link_libraries(explore_full_objects PUBLIC explore_io_objects explore_learn_objects explore_report_objects)
# The commit of the build, for the record of test-split evaluations (eval/test_looks.h).
add_custom_target(explore_git_commit
                  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/explore_git_commit.h
                          -P ${CMAKE_SOURCE_DIR}/cmake/git_commit.cmake
                  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/explore_git_commit.h)
add_dependencies(explore_full_objects explore_git_commit)
target_include_directories(explore_full_objects PRIVATE ${CMAKE_BINARY_DIR}/generated)
# What the binaries built here link: every component, statically.
add_library(explore_all INTERFACE)
target_link_libraries(explore_all INTERFACE explore_full_static)

# --- The HTML report's page (web/, docs/REPORT.md) --------------------------------------------------
# web/build.mjs bundles the page with esbuild (from `npm ci` in web/, which scripts/install-deps.sh
# runs) into one template that the library embeds. Without node or web/node_modules the library embeds
# no page and explore eval writes the PNG report only, saying so in one line.
option(EXPLORE_WEB "Build the HTML report's page (needs node and npm ci in web/)" ON)
set(explore_page_cpp ${CMAKE_BINARY_DIR}/web/report_page.cpp)
find_program(EXPLORE_NODE node)
if(EXPLORE_WEB AND EXPLORE_NODE AND EXISTS ${CMAKE_SOURCE_DIR}/web/node_modules/esbuild)
  file(GLOB explore_web_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/web/src/*)
  add_custom_command(
    OUTPUT ${explore_page_cpp}
    COMMAND ${EXPLORE_NODE} ${CMAKE_SOURCE_DIR}/web/build.mjs --outdir ${CMAKE_BINARY_DIR}/web
    COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_BINARY_DIR}/web/report.template.html -DOUT=${explore_page_cpp}
            -P ${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake
    DEPENDS ${explore_web_sources} ${CMAKE_SOURCE_DIR}/web/build.mjs ${CMAKE_SOURCE_DIR}/web/package-lock.json
            ${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake
    COMMENT "Bundling the HTML report's page (web/)")
  message(STATUS "explore: HTML report page on (node ${EXPLORE_NODE})")
else()
  if(NOT EXPLORE_WEB)
    set(explore_page_reason "the build was configured with EXPLORE_WEB=OFF")
  elseif(NOT EXPLORE_NODE)
    set(explore_page_reason "node was not found when explore was built")
  else()
    set(explore_page_reason "web/node_modules is missing (run npm ci in web/, as scripts/install-deps.sh does)")
  endif()
  set(explore_page_cpp ${CMAKE_BINARY_DIR}/web/report_page_none.cpp)  # another name: never mistaken for a built page
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/web)
  execute_process(COMMAND ${CMAKE_COMMAND} -DOUT=${explore_page_cpp} "-DREASON=${explore_page_reason}"
                  -P ${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake)
  message(STATUS "explore: HTML report page off: ${explore_page_reason}")
endif()
# The page is one long string literal: longer than the 65,536 characters ISO C++ promises, fine for GCC and clang.
set_source_files_properties(${explore_page_cpp} PROPERTIES COMPILE_OPTIONS "-Wno-overlength-strings")
target_sources(explore_full_objects PRIVATE ${explore_page_cpp})

# The information-gain walks' loops start on a 64-byte boundary, so their speed does not depend on
# where the linker places them: the same walk measured 1.8 and 2.9 ms in two binaries whose only
# difference was another benchmark's code (docs/PERFORMANCE.md, "The class as a mask").
set_source_files_properties(src/explore/gain/info_gain.cpp PROPERTIES COMPILE_OPTIONS "-falign-functions=64;-falign-loops=64")
# The walks' AVX2 form, picked at load time where the processor has AVX2 and BMI1 (gain/info_gain.cpp).
# OFF builds the baseline form only: the same values, for comparing the two forms' speed.
option(EXPLORE_AVX2_WALK "compile the information-gain walks' AVX2 form too (chosen at load time)" ON)
if(NOT EXPLORE_AVX2_WALK)
  set_property(SOURCE src/explore/gain/info_gain.cpp APPEND PROPERTY COMPILE_DEFINITIONS EXPLORE_NO_AVX2_WALK)
endif()

add_executable(explore src/cli/main.cpp)
target_link_libraries(explore PRIVATE explore_all CLI11::CLI11)

if(EXPLORE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB EXPLORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*.cpp)
  # A build that runs only some of the tests (the ThreadSanitizer build, scripts/test-sanitizers.sh)
  # compiles only their files: the names of tests/*.cpp without ".cpp", empty for all.
  set(EXPLORE_TEST_FILES "" CACHE STRING "only these tests/NAME.cpp files (a list of NAMEs; empty: every file)")
  if(EXPLORE_TEST_FILES)
    set(explore_test_subset "")
    foreach(name ${EXPLORE_TEST_FILES})
      if(NOT EXISTS ${CMAKE_SOURCE_DIR}/tests/${name}.cpp)
        message(FATAL_ERROR "EXPLORE_TEST_FILES: tests/${name}.cpp does not exist")
      endif()
      list(APPEND explore_test_subset ${CMAKE_SOURCE_DIR}/tests/${name}.cpp)
    endforeach()
    set(EXPLORE_TEST_SOURCES ${explore_test_subset})
  endif()
  add_executable(explore_tests ${EXPLORE_TEST_SOURCES})
  target_link_libraries(explore_tests PRIVATE explore_all GTest::gtest GTest::gtest_main)
  target_compile_definitions(explore_tests PRIVATE
      EXPLORE_BINARY="$<TARGET_FILE:explore>"
      EXPLORE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
      EXPLORE_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared"
      EXPLORE_DATA_CACHE="${CMAKE_SOURCE_DIR}/.cache/data")
  add_dependencies(explore_tests explore)
  include(GoogleTest)
  gtest_discover_tests(explore_tests DISCOVERY_TIMEOUT 60)
  # The HTML report's page: its loader and decoders under node's test runner, and the page of a real
  # 2D and 3D run in headless Chromium (docs/REPORT.md). Reported as skipped where the page is not built.
  # Not in sanitizer builds: the browser is not instrumented, and HtmlReport.* runs the C++ side there.
  if(EXPLORE_SANITIZE OR EXPLORE_BUILD_FUZZERS)
  elseif(explore_page_cpp MATCHES "report_page.cpp$")
    file(GLOB explore_web_unit_tests CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/web/test/*.test.mjs)
    add_test(NAME Web.DecodersUnderNode COMMAND ${EXPLORE_NODE} --test ${explore_web_unit_tests})
    add_test(NAME Web.ReportInChromium COMMAND ${CMAKE_SOURCE_DIR}/tests/web/report_in_chromium.sh $<TARGET_FILE:explore>)
    set_tests_properties(Web.ReportInChromium PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  else()
    add_test(NAME Web.PageNotBuilt COMMAND sh -c "echo 'SKIPPED: the HTML report page is not built: ${explore_page_reason}'; exit 77")
    set_tests_properties(Web.PageNotBuilt PROPERTIES SKIP_RETURN_CODE 77)
  endif()
  # Every tracked C++ file as .clang-format says (scripts/format.sh fixes them).
  add_test(NAME Format.TheTreeIsClangFormatted COMMAND ${CMAKE_SOURCE_DIR}/scripts/format.sh --check)
  # cmake --install into a temporary prefix, then examples/ built against it (docs/API.md). Not in
  # sanitizer builds: a sanitized libexplore.so cannot be loaded by the example, which is not.
  if(NOT EXPLORE_SANITIZE AND NOT EXPLORE_BUILD_FUZZERS)
    add_test(NAME Install.ExampleBuildsAgainstTheInstalledPackage
             COMMAND ${CMAKE_SOURCE_DIR}/scripts/test-install.sh ${CMAKE_BINARY_DIR})
  endif()
endif()

if(EXPLORE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(explore_bench bench/bench_gain.cpp)
  target_link_libraries(explore_bench PRIVATE explore_all benchmark::benchmark)
  # Our information gain against an OctoMap castRay / computeRayKeys reference (docs/PERFORMANCE.md).
  add_executable(explore_bench_octomap_reference bench/bench_octomap_reference.cpp)
  target_link_libraries(explore_bench_octomap_reference PRIVATE explore_all)
  add_executable(explore_bench_hallucinating_oracle bench/bench_hallucinating_oracle.cpp)
  target_link_libraries(explore_bench_hallucinating_oracle PRIVATE explore_all benchmark::benchmark)
  target_compile_definitions(explore_bench_hallucinating_oracle PRIVATE EXPLORE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_executable(explore_bench_3d bench/bench_3d.cpp)
  target_link_libraries(explore_bench_3d PRIVATE explore_all benchmark::benchmark)
  # Held-out comparison of the regressor kinds on a dataset.bin (docs/LEARNING-REGRESSORS.md).
  add_executable(explore_bench_regressors bench/bench_regressors.cpp)
  target_link_libraries(explore_bench_regressors PRIVATE explore_all)
endif()

# libFuzzer targets, one per input parser (fuzz/fuzz_*.cpp; docs/FUZZING.md, scripts/fuzz.sh). clang
# only: every component is instrumented for coverage (fuzzer-no-link) and built with ASan + UBSan, so
# every target that links them (the CLI included) links the sanitizer runtimes.
option(EXPLORE_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
if(EXPLORE_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "EXPLORE_BUILD_FUZZERS=ON needs clang (libFuzzer), but the C++ compiler is "
                        "${CMAKE_CXX_COMPILER_ID} (${CMAKE_CXX_COMPILER}); configure a fresh build directory with "
                        "CC=clang CXX=clang++ (Debian: apt-get install clang libclang-rt-14-dev)")
  endif()
  set(EXPLORE_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  foreach(component ${EXPLORE_COMPONENTS})
    target_compile_options(explore_${component}_objects PRIVATE -fsanitize=fuzzer-no-link ${EXPLORE_FUZZ_SANITIZERS})
  endforeach()
  target_link_options(explore_all INTERFACE -fsanitize=address,undefined)
  file(GLOB EXPLORE_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/fuzz/fuzz_*.cpp)
  foreach(fuzz_source ${EXPLORE_FUZZ_SOURCES})
    get_filename_component(fuzz_name ${fuzz_source} NAME_WE)
    add_executable(${fuzz_name} ${fuzz_source})
    target_compile_options(${fuzz_name} PRIVATE -fsanitize=fuzzer ${EXPLORE_FUZZ_SANITIZERS})
    target_link_options(${fuzz_name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${fuzz_name} PRIVATE explore_all)
  endforeach()
  # Writes the binary seeds of fuzz/corpus with the project's own writers (docs/FUZZING.md).
  add_executable(explore_fuzz_seeds fuzz/make_seeds.cpp)
  target_link_libraries(explore_fuzz_seeds PRIVATE explore_all)
  target_compile_definitions(explore_fuzz_seeds PRIVATE EXPLORE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  list(LENGTH EXPLORE_FUZZ_SOURCES fuzz_count)
  message(STATUS "explore: libFuzzer targets on (${fuzz_count} in fuzz/; scripts/fuzz.sh runs them)")
endif()

# --- The installable package (docs/API.md) ---------------------------------------------------------
# One shared library per component, each on the ones below it: libexplore_core.so (explore::core),
# libexplore_io.so (explore::io), libexplore_learn.so (explore::learn), libexplore_report.so
# (explore::report) and libexplore.so (explore::explore, the full library, on all four). Third-party
# libraries are linked privately, so a program on explore::core alone loads none of Open3D, XGBoost,
# dlib, Cairo or MPI. The installed headers are the public ones, include/explore/*.h, which include
# each other and the standard library only (scripts/test-install.sh checks the install, check_layers.py
# the includes).
include(GNUInstallDirs)  # before the first CMAKE_INSTALL_* below (a fresh configure has no cached ones)
# The ABI rule of docs/API.md: before 1.0 any MINOR may break it (SOVERSION 0.MINOR), from 1.0 on only a
# MAJOR does (SOVERSION MAJOR).
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(explore_soversion 0.${PROJECT_VERSION_MINOR})
else()
  set(explore_soversion ${PROJECT_VERSION_MAJOR})
endif()
# Symbol versions (cmake/libexplore.map): the public API is EXPLORE_PUBLIC in every library. A component
# that another one builds on also exports its own code as EXPLORE_INTERNAL, which only the components
# link against (its headers are not installed, and the ABI check leaves it out); libexplore.so exports
# the public API only.
file(READ ${CMAKE_SOURCE_DIR}/cmake/libexplore.map explore_public_map)
string(REPLACE "  local: *;\n" "" explore_component_map "${explore_public_map}")
string(APPEND explore_component_map "\n/* The component's own code, for the components above it (CMakeLists.txt). */\nEXPLORE_INTERNAL {\n  global: *;\n};\n")
file(WRITE ${CMAKE_BINARY_DIR}/libexplore_component.map "${explore_component_map}")
# --no-undefined: a component that calls into one it does not depend on fails to link. Not in sanitizer
# builds, whose shared libraries leave the sanitizer runtime's symbols to the program that loads them.
set(explore_no_undefined "-Wl,--no-undefined")
if(EXPLORE_SANITIZE OR EXPLORE_BUILD_FUZZERS)
  set(explore_no_undefined "")
endif()
set(explore_installed_libraries "")
foreach(component ${EXPLORE_COMPONENTS})
  add_library(explore_${component} SHARED $<TARGET_OBJECTS:explore_${component}_objects>)
  list(APPEND explore_installed_libraries explore_${component})
  if(component STREQUAL "full")
    set_target_properties(explore_full PROPERTIES OUTPUT_NAME explore EXPORT_NAME explore)
    set(map ${CMAKE_SOURCE_DIR}/cmake/libexplore.map)
  else()
    set_target_properties(explore_${component} PROPERTIES OUTPUT_NAME explore_${component} EXPORT_NAME ${component})
    set(map ${CMAKE_BINARY_DIR}/libexplore_component.map)
  endif()
  # $ORIGIN: an installed component finds the ones it builds on beside itself, wherever the prefix is.
  set_target_properties(explore_${component} PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${explore_soversion}
                        INSTALL_RPATH "$ORIGIN")
  target_link_libraries(explore_${component} PRIVATE explore_build_flags)
  foreach(dependency ${EXPLORE_DEPENDS_${component}})
    target_link_libraries(explore_${component} PUBLIC explore_${dependency})
  endforeach()
  target_link_options(explore_${component} PRIVATE "-Wl,--version-script=${map}" ${explore_no_undefined})
  set_property(TARGET explore_${component} APPEND PROPERTY LINK_DEPENDS ${map})
  target_include_directories(explore_${component} INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  add_library(explore::${component} ALIAS explore_${component})
endforeach()
target_link_libraries(explore_io PRIVATE Open3D::Open3D ${OCTOMAP_LIBRARIES} yaml-cpp)
target_link_libraries(explore_learn PRIVATE dlib::dlib xgboost::xgboost)
if(MPI_CXX_FOUND)
  target_link_libraries(explore_learn PRIVATE MPI::MPI_CXX)
endif()
target_link_libraries(explore_report PRIVATE PkgConfig::CAIRO)
target_link_libraries(explore_full PRIVATE yaml-cpp)

file(GLOB EXPLORE_PUBLIC_HEADERS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/include/explore/*.h)
install(FILES ${EXPLORE_PUBLIC_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/explore)
install(TARGETS ${explore_installed_libraries} EXPORT exploreTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS explore RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT exploreTargets NAMESPACE explore:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/explore)
include(CMakePackageConfigHelpers)
# find_package(explore COMPONENTS core io learn report): each names its target; explore::explore is
# always there.
file(WRITE ${CMAKE_BINARY_DIR}/exploreConfig.cmake.in
     "@PACKAGE_INIT@\ninclude(\"\${CMAKE_CURRENT_LIST_DIR}/exploreTargets.cmake\")\n"
     "foreach(component core io learn report)\n  set(explore_\${component}_FOUND TRUE)\nendforeach()\n"
     "check_required_components(explore)\n")
configure_package_config_file(${CMAKE_BINARY_DIR}/exploreConfig.cmake.in ${CMAKE_BINARY_DIR}/exploreConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/explore)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/exploreConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/exploreConfig.cmake ${CMAKE_BINARY_DIR}/exploreConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/explore)
# The .pc file finds its prefix from its own place, so an install with --prefix elsewhere works too.
file(RELATIVE_PATH EXPLORE_PC_TO_PREFIX /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
# explore.pc is the full library, explore-core.pc the core component alone.
set(EXPLORE_PC_NAME explore)
set(EXPLORE_PC_LIBS "-lexplore -lexplore_report -lexplore_learn -lexplore_io -lexplore_core")
configure_file(${CMAKE_SOURCE_DIR}/cmake/explore.pc.in ${CMAKE_BINARY_DIR}/explore.pc @ONLY)
set(EXPLORE_PC_NAME explore-core)
set(EXPLORE_PC_LIBS "-lexplore_core")
configure_file(${CMAKE_SOURCE_DIR}/cmake/explore.pc.in ${CMAKE_BINARY_DIR}/explore-core.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/explore.pc ${CMAKE_BINARY_DIR}/explore-core.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# --- The Python module (docs/PYTHON.md) ------------------------------------------------------------
# explore._explore, built against Debian's Python 3.11 (/usr/bin/python3; the first python3 on PATH may
# be another build) with pybind11, on by default where both are found. The package is assembled in
# build/python/explore: put build/python on PYTHONPATH.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)  # FindPython with Python_EXECUTABLE, not the first python3 on PATH
find_package(pybind11 CONFIG QUIET)
# Off in sanitizer builds: the interpreter would have to preload the sanitizer runtime.
set(explore_python_default OFF)
if(pybind11_FOUND AND NOT EXPLORE_SANITIZE)
  set(explore_python_default ON)
endif()
option(EXPLORE_PYTHON "build the Python module (pybind11, /usr/bin/python3)" ${explore_python_default})
if(EXPLORE_PYTHON)
  find_package(pybind11 CONFIG REQUIRED)
  set(EXPLORE_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/explore)
  pybind11_add_module(explore_python MODULE NO_EXTRAS python/explore_module.cpp)  # NO_EXTRAS: no LTO (link time on 2 cores)
  set_target_properties(explore_python PROPERTIES OUTPUT_NAME _explore LIBRARY_OUTPUT_DIRECTORY ${EXPLORE_PYTHON_DIR})
  target_link_libraries(explore_python PRIVATE explore_all)
  file(GLOB EXPLORE_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/python/explore/*.py)
  foreach(src ${EXPLORE_PYTHON_SOURCES})
    get_filename_component(name ${src} NAME)
    configure_file(${src} ${EXPLORE_PYTHON_DIR}/${name} COPYONLY)
  endforeach()
  message(STATUS "explore: Python module on (${Python_EXECUTABLE}); PYTHONPATH=${CMAKE_BINARY_DIR}/python")
  install(TARGETS explore_python LIBRARY DESTINATION lib/python3/dist-packages/explore)
  install(FILES ${EXPLORE_PYTHON_SOURCES} DESTINATION lib/python3/dist-packages/explore)
  if(EXPLORE_BUILD_TESTS)
    add_test(NAME Python.pytest COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/tests/python)
    set_tests_properties(Python.pytest PROPERTIES ENVIRONMENT
                         "PYTHONPATH=${CMAKE_BINARY_DIR}/python;EXPLORE_SOURCE_DIR=${CMAKE_SOURCE_DIR};EXPLORE_BINARY=$<TARGET_FILE:explore>"
                         TIMEOUT 600)
  endif()
else()
  message(STATUS "explore: Python module off (a sanitizer build, or no pybind11-dev / python3-dev for /usr/bin/python3)")
endif()

# --- ROS 1 nodes (docs/ROS.md) ---------------------------------------------------------------------
# explore_ros (the next-best-view node) and explore_ros_sim (a simulated robot), on by default where
# Debian's roscpp is found. Without ROS the build is exactly as before.
find_package(roscpp CONFIG QUIET)
set(explore_ros_default OFF)
if(roscpp_FOUND AND NOT EXPLORE_SANITIZE)
  set(explore_ros_default ON)
endif()
option(EXPLORE_ROS "build the ROS 1 nodes (roscpp, tf2_ros and the message packages)" ${explore_ros_default})
if(EXPLORE_ROS)
  find_package(roscpp CONFIG REQUIRED)
  # tf2_ros's package config needs catkin (through its message packages), which Debian ships apart: the
  # two libraries are found directly, the headers are in /usr/include with the messages'.
  find_library(EXPLORE_TF2_ROS_LIB tf2_ros REQUIRED)
  find_library(EXPLORE_TF2_LIB tf2 REQUIRED)
  set(EXPLORE_ROS_LIBS ${roscpp_LIBRARIES} ${EXPLORE_TF2_ROS_LIB} ${EXPLORE_TF2_LIB})
  set(EXPLORE_ROS_INCLUDES ${roscpp_INCLUDE_DIRS})
  # The ROS package as roslaunch finds it: build/ros/explore holds package.xml, the nodes, the launch
  # files and the RViz config (ROS_PACKAGE_PATH=build/ros).
  set(EXPLORE_ROS_PACKAGE ${CMAKE_BINARY_DIR}/ros/explore)
  foreach(node explore_ros explore_ros_sim)
    add_executable(${node} ${CMAKE_SOURCE_DIR}/ros/src/${node}.cpp)
    set_target_properties(${node} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${EXPLORE_ROS_PACKAGE})
    target_include_directories(${node} SYSTEM PRIVATE ${EXPLORE_ROS_INCLUDES})
    target_link_libraries(${node} PRIVATE explore_all ${EXPLORE_ROS_LIBS})
    install(TARGETS ${node} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endforeach()
  file(GLOB EXPLORE_ROS_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/ros/package.xml ${CMAKE_SOURCE_DIR}/ros/launch/*.launch
       ${CMAKE_SOURCE_DIR}/ros/rviz/*.rviz)
  foreach(f ${EXPLORE_ROS_FILES})
    get_filename_component(name ${f} NAME)
    configure_file(${f} ${EXPLORE_ROS_PACKAGE}/${name} COPYONLY)
  endforeach()
  install(FILES ${EXPLORE_ROS_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/explore/ros)
  if(EXPLORE_BUILD_TESTS)
    # Its own roscore on 127.0.0.1 and a free port; the nodes as child processes (tests/ros/ros_test.cpp).
    add_executable(explore_ros_tests ${CMAKE_SOURCE_DIR}/tests/ros/ros_test.cpp)
    target_include_directories(explore_ros_tests SYSTEM PRIVATE ${EXPLORE_ROS_INCLUDES})
    target_include_directories(explore_ros_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
    target_link_libraries(explore_ros_tests PRIVATE explore_all GTest::gtest ${EXPLORE_ROS_LIBS})
    target_compile_definitions(explore_ros_tests PRIVATE EXPLORE_BINARY="$<TARGET_FILE:explore>"
                               EXPLORE_SOURCE_DIR="${CMAKE_SOURCE_DIR}" EXPLORE_ROS_BIN_DIR="${EXPLORE_ROS_PACKAGE}")
    add_dependencies(explore_ros_tests explore explore_ros explore_ros_sim)
    add_test(NAME Ros.NodesEndToEnd COMMAND explore_ros_tests)
    set_tests_properties(Ros.NodesEndToEnd PROPERTIES TIMEOUT 600)
  endif()
  message(STATUS "explore: ROS 1 nodes on (roscpp ${roscpp_VERSION})")
else()
  message(STATUS "explore: ROS 1 nodes off (a sanitizer build, or no libroscpp-dev; scripts/install-deps.sh installs it)")
endif()
