#!/usr/bin/env bash
# The test suite under sanitizers (docs/ROBUSTNESS.md, section "Sanitizers"). Any finding fails the run.
#
#   build-asan  AddressSanitizer + UndefinedBehaviorSanitizer (+ LeakSanitizer): the whole ctest suite,
#               the explore CLI included (the CLI tests run it as a subprocess, built the same way).
#   build-tsan  ThreadSanitizer: the tests that run our parallel parts (see TSAN_TESTS below).
#
# Usage: scripts/test-sanitizers.sh [asan|tsan|all]   (default: all)
# Both builds are RelWithDebInfo at -O1, without the benchmarks, and reuse their build folder.
# SANITIZER_DEBUG_FLAGS (default -g1: line tables only, so every report still names file:line and the
# inlined frames, and faster to compile than -g)
# takes -g for full debug information when a finding is to be debugged.
# Both are unity builds (SANITIZER_UNITY, default 1; 0 compiles file by file): CMake compiles the
# sources in batches of SANITIZER_UNITY_BATCH (default 8) files, so the shared headers (Eigen, Open3D,
# nlohmann::json, gtest) are parsed once per batch, which made the ASan build much faster than file by
# file (docs/ROBUSTNESS.md, "CI time"). What it costs: ASan's initialization-order check cannot see an
# order dependency between two files of one batch (their globals are initialised in one unit, in order).
set -euo pipefail
cd "$(dirname "$0")/.."
repo="$(pwd)"
what="${1:-all}"
case "$what" in
  asan | tsan | all) ;;
  *) echo "usage: $0 [asan|tsan|all]" >&2; exit 2 ;;
esac
jobs="${EXPLORE_SANITIZER_JOBS:-$(nproc)}"
supp="$repo/tests/sanitizers"

scripts/install-deps.sh
scripts/fetch-test-data.sh  # real 3D scans for the import tests (skipped with a message if unavailable)

say() { echo "test-sanitizers: $*"; }
t_start=$SECONDS
since() { echo "$((SECONDS - $1)) s"; }

# The build runs the test binary (gtest_discover_tests lists the tests), so the sanitizer options
# are set before building too.
build() {  # build <dir> <EXPLORE_SANITIZE> [extra cmake arguments...]
  local t=$SECONDS dir=$1 sanitize=$2
  shift 2
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 ${SANITIZER_DEBUG_FLAGS:--g1} -DNDEBUG" \
    -DEXPLORE_SANITIZE="$sanitize" -DEXPLORE_BUILD_TESTS=ON -DEXPLORE_BUILD_BENCH=OFF \
    -DCMAKE_UNITY_BUILD="$( [[ ${SANITIZER_UNITY:-1} != 0 ]] && echo ON || echo OFF)" \
    -DCMAKE_UNITY_BUILD_BATCH_SIZE="${SANITIZER_UNITY_BATCH:-8}" "$@" >/dev/null
  cmake --build "$dir" -j"$jobs"
  say "$dir built in $(since "$t")"
}

# The ASan + UBSan build is made with clang when clang and its libFuzzer runtime are installed
# (scripts/install-deps.sh installs both), and then also builds the libFuzzer targets: the library is
# compiled once for the suite and for scripts/fuzz.sh (FUZZ_BUILD_DIR=build-asan, as .ci/run does),
# instead of once more in build-fuzz. Without clang it is a gcc build, as before, without the targets.
asan_args=()
if command -v clang++ >/dev/null && clang++ -print-file-name=libclang_rt.fuzzer-x86_64.a | grep -q /; then
  asan_args=(-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DEXPLORE_BUILD_FUZZERS=ON)
fi
# A build folder configured with the other compiler cannot be switched in place.
if [[ -f build-asan/CMakeCache.txt ]]; then
  had_clang=0
  grep -q '^CMAKE_CXX_COMPILER:.*clang' build-asan/CMakeCache.txt && had_clang=1
  want_clang=$(( ${#asan_args[@]} > 0 ? 1 : 0 ))
  [[ $had_clang == "$want_clang" ]] || rm -rf build-asan
fi

# Generous: the slowest test takes about 160 s under ASan on two cores (27 s in the normal build).
ctest_args=(--output-on-failure -j"$jobs" --timeout 1800)

if [[ "$what" != tsan ]]; then
  # exitcode=86: a sanitizer abort in a subprocess can never pass for explore's own exit statuses
  # (0, 1 = replay mismatch or internal error, 2 = bad input) that the CLI tests check.
  # detect_stack_use_after_return / check_initialization_order: the checks ASan leaves off by default.
  export ASAN_OPTIONS="halt_on_error=1:exitcode=86:detect_leaks=1:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1"
  export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:exitcode=86"
  build build-asan "address,undefined" "${asan_args[@]}"
  t=$SECONDS
  say "ASan+UBSan: the whole suite except Mpi.* (those follow, without leak checking)"
  ctest --test-dir build-asan "${ctest_args[@]}" -E '^Mpi\.'
  # Open MPI's dlopen'ed components (mca_*.so) leak about 120 KB per rank at MPI_Finalize and are
  # unloaded before LeakSanitizer runs, so the leaks come from "<unknown module>" and cannot be
  # suppressed by library name. The MPI tests therefore run with memory-error and UB checks in every
  # rank, and leak checking off; the same code runs with leak checking in the one-process tests.
  say "ASan+UBSan: Mpi.* with detect_leaks=0 (Open MPI's unloaded components leak; see docs/ROBUSTNESS.md)"
  ASAN_OPTIONS="${ASAN_OPTIONS/detect_leaks=1/detect_leaks=0}" \
    ctest --test-dir build-asan "${ctest_args[@]}" -R '^Mpi\.'
  say "ASan+UBSan tests passed in $(since "$t")"
  unset ASAN_OPTIONS LSAN_OPTIONS UBSAN_OPTIONS
fi

if [[ "$what" != asan ]]; then
  # The tests that run our thread pool (src/explore/core/parallel.cpp) on more than one thread:
  #   Training.*, TrainingCli.*   instance building, data collection and validation (Cluster::map_all),
  #                               dlib forest training, kill -9 / resume; 1 vs 2 threads
  #   Kinds/XGBoostKinds.*        XGBoost training with nthread 1 and 2, concurrent prediction from 4
  #                               std::threads on one booster
  #   Cli.*, Replay.*             explore eval / replay in a subprocess (parallel evaluation), 1 vs 2
  #                               threads, 2D, 3D and TUM worlds
  #   TumSequence.*               parallel decoding and fusion of depth images
  #   Geodesic.*                  geodesic travel tables, one search per node, 1 vs 2 threads
  #   HtmlReport.*                report.html's episode traces, one instance per unit, 1 vs 2 threads
  #   BeliefTravel.*              belief-planned travel in a 2-thread evaluation, 1 vs 2 threads; the
  #                               online planner's views and gains cast side by side on 1, 2 and 5 threads
  # The other tests run on one thread (nothing for TSan to check). Mpi.* is left out: its ranks run
  # with --threads 1, so TSan would only look at Open MPI's own progress threads and shared-memory
  # transport, which synchronise in uninstrumented code.
  TSAN_TESTS='^(Training\.|TrainingCli\.|Kinds/XGBoostKinds\.|Cli\.|Replay\.|TumSequence\.|Geodesic\.|HtmlReport\.|BeliefTravel\.)'
  # The files that define those suites: the TSan build compiles only them (EXPLORE_TEST_FILES), not the
  # whole suite, which it would never run. Found by their TEST lines, so a new file of these suites joins.
  TSAN_SUITES='Training|TrainingCli|XGBoostKinds|Cli|Replay|TumSequence|Geodesic|HtmlReport|BeliefTravel'
  TSAN_TEST_FILES=$(grep -lE "^TEST(_F|_P)?\((${TSAN_SUITES}), " tests/*.cpp | xargs -n1 basename | sed 's/\.cpp$//' | paste -sd';')
  say "TSan build: tests/{${TSAN_TEST_FILES//;/,}}.cpp"
  export TSAN_OPTIONS="halt_on_error=0:exitcode=66:second_deadlock_stack=1"
  # XGBoost (and Open3D) parallelise with OpenMP, i.e. libgomp, which is not built with TSan: its
  # barriers are invisible to TSan, so every OpenMP team reports false races inside libxgboost
  # (memmove in CommonRowPartitioner::UpdatePosition, ParallelGHistBuilder, ...). OpenMP's own
  # thread-limit ICV caps every team at one thread. That hides nothing TSan could see (libxgboost is
  # not instrumented either), and our std::thread pool is not affected by it.
  export OMP_THREAD_LIMIT=1
  build build-tsan thread -DEXPLORE_TEST_FILES="$TSAN_TEST_FILES"
  t=$SECONDS
  say "TSan: $TSAN_TESTS (OMP_THREAD_LIMIT=1; Mpi.* not run under TSan, see above)"
  ctest --test-dir build-tsan "${ctest_args[@]}" -R "$TSAN_TESTS"
  say "TSan tests passed in $(since "$t")"
  unset TSAN_OPTIONS OMP_THREAD_LIMIT
fi

say "all clean ($what) in $(since "$t_start")"
