#!/usr/bin/env bash
# Runs the libFuzzer targets (fuzz/fuzz_*.cpp, docs/FUZZING.md).
#   scripts/fuzz.sh [SECONDS_PER_TARGET=30] [TARGET...]     (TARGET: config, pgm, ply, ... ; default: all)
# Installs what is missing (scripts/install-deps.sh), configures and builds build-fuzz/ with clang
# (ASan + UBSan + libFuzzer) if needed, then runs each target for SECONDS on a copy of its seed corpus
# (fuzz/corpus/TARGET) in .cache/fuzz/TARGET/ (the repository corpus is never changed), with its
# dictionary (fuzz/dict) when there is one. Prints one line per target and exits non-zero if any target
# found a crash, leak, timeout or out-of-memory input, naming the reproducer.
# Environment: FUZZ_JOBS (build jobs, default 2), FUZZ_KEEP_CORPUS=1 (keep growing .cache/fuzz/T/corpus
# across runs instead of starting from the seeds), FUZZ_SKIP_DEPS=1 (do not run install-deps.sh),
# FUZZ_ARGS (extra libFuzzer flags), FUZZ_SKIP_BUILD=1 (the targets are built already), FUZZ_SEED,
# FUZZ_PARALLEL (targets run at once, default: the number of cores; each gets a whole core).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

seconds=30
if [[ $# -gt 0 && $1 =~ ^[0-9]+$ ]]; then
  seconds=$1
  shift
fi
all_targets=()
for f in fuzz/fuzz_*.cpp; do
  t=${f#fuzz/fuzz_}
  all_targets+=("${t%.cpp}")
done
targets=("$@")
((${#targets[@]})) || targets=("${all_targets[@]}")
for t in "${targets[@]}"; do
  [[ -f fuzz/fuzz_$t.cpp ]] || { echo "fuzz: unknown target '$t' (known: ${all_targets[*]})" >&2; exit 2; }
done

[[ ${FUZZ_SKIP_DEPS:-0} == 1 ]] || scripts/install-deps.sh
# FUZZ_BUILD_DIR: a build folder configured with EXPLORE_BUILD_FUZZERS=ON already (.ci/run passes
# build-asan, the sanitizer build of scripts/test-sanitizers.sh, which builds the targets too).
build=${FUZZ_BUILD_DIR:-build-fuzz}
if [[ $build != build-fuzz ]] && ! grep -q '^EXPLORE_BUILD_FUZZERS:BOOL=ON' "$build/CMakeCache.txt" 2>/dev/null; then
  echo "fuzz: FUZZ_BUILD_DIR=$build is not a build configured with EXPLORE_BUILD_FUZZERS=ON; using build-fuzz" >&2
  build=build-fuzz
fi
if [[ ! -f $build/CMakeCache.txt ]]; then
  CC=clang CXX=clang++ cmake -S . -B $build -DEXPLORE_BUILD_FUZZERS=ON -DEXPLORE_BUILD_TESTS=OFF \
    -DEXPLORE_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
fi
build_targets=()
for t in "${targets[@]}"; do build_targets+=(--target "fuzz_$t"); done
# FUZZ_SKIP_BUILD=1: the targets are built already (scripts/fuzz-long.sh runs several of these at once).
[[ ${FUZZ_SKIP_BUILD:-0} == 1 ]] || cmake --build $build -j"${FUZZ_JOBS:-2}" "${build_targets[@]}" >/dev/null

# The dictionary of each target (fuzz/dict/NAME.dict).
dict_for() {
  case $1 in
    config) echo yaml ;;
    results | episodes) echo json ;;
    octomap_bt | octomap_ot) echo octomap ;;
    *) echo "$1" ;;
  esac
}

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:symbolize=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/fuzz/lsan.supp:print_suppressions=0}

# One target's run: its result line goes to .cache/fuzz/T/result, its reproducers' lines after it.
run_target() {
  local t=$1
  local work=.cache/fuzz/$t
  local artifacts
  artifacts=$work/artifacts/$(date +%Y%m%d-%H%M%S)  # one folder per run: earlier findings are kept
  mkdir -p "$artifacts"
  if [[ ${FUZZ_KEEP_CORPUS:-0} != 1 ]]; then rm -rf "$work/corpus"; fi
  mkdir -p "$work/corpus"
  cp -r fuzz/corpus/"$t"/. "$work/corpus/"
  local args=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
              -artifact_prefix="$artifacts/")
  # FUZZ_SEED: libFuzzer's random seed (CI sets 1, so a short run walks the same inputs each time;
  # unset, libFuzzer picks one and prints it in the log).
  [[ -n ${FUZZ_SEED:-} ]] && args+=(-seed="$FUZZ_SEED")
  local d
  d=fuzz/dict/$(dict_for "$t").dict
  [[ -f $d ]] && args+=(-dict="$d")
  # shellcheck disable=SC2206
  args+=(${FUZZ_ARGS:-})
  local status=0 start=$SECONDS
  "$build/fuzz_$t" "${args[@]}" "$work/corpus" </dev/null >"$work/log" 2>&1 || status=$?
  local elapsed=$((SECONDS - start))  # shorter than asked when the target stopped at a finding
  local execs rate cov ft
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$work/log" | tail -1)
  # -fork mode prints no stat:: lines: take its last "#N: cov: ... exec/s R" status line instead.
  [[ -n $execs ]] || execs=$(grep -oE '^#[0-9]+' "$work/log" | tail -1 | tr -d '#' || true)
  [[ -n $rate ]] || rate=$(grep -oE 'exec/s:? [0-9]+' "$work/log" | tail -1 | grep -oE '[0-9]+$' || true)
  # A run that fails on a seed prints no cov / ft: `|| true` keeps set -e from ending the script here.
  cov=$(grep -oE 'cov: [0-9]+' "$work/log" | tail -1 | cut -d' ' -f2 || true)
  ft=$(grep -oE 'ft: [0-9]+' "$work/log" | tail -1 | cut -d' ' -f2 || true)
  local reproducers=() a
  for a in "$artifacts"/crash-* "$artifacts"/leak-* "$artifacts"/timeout-* "$artifacts"/oom-*; do
    [[ -e $a ]] && reproducers+=("$a")
  done
  local result=ok
  if ((${#reproducers[@]})) || ((status != 0)); then result="FAILED (exit $status; log $work/log)"; fi
  {
    printf '%-11s %7s %10s %8s %6s %7s %6s  %s\n' "$t" "$elapsed" "${execs:-?}" "${rate:-?}" "${cov:-?}" "${ft:-?}" \
      "${#reproducers[@]}" "$result"
    for a in "${reproducers[@]}"; do
      echo "    reproducer: $a   (rerun: $build/fuzz_$t $a)"
      grep -m1 -E '^(==[0-9]+==ERROR|SUMMARY|.*runtime error)' "$work/log" | sed 's/^/    /' || true
    done
  } >"$work/result"
}

# FUZZ_PARALLEL targets run at once (default: the number of cores). Each libFuzzer process uses one
# core, so every target still gets SECONDS of a whole core, and the smoke run takes 1/cores the time.
parallel=${FUZZ_PARALLEL:-$(nproc)}
((parallel >= 1)) || parallel=1
running=0
for t in "${targets[@]}"; do
  rm -f ".cache/fuzz/$t/result"
  run_target "$t" &
  running=$((running + 1))
  if ((running >= parallel)); then
    wait -n || true
    running=$((running - 1))
  fi
done
wait || true

failed=0
printf '%-11s %7s %10s %8s %6s %7s %6s  %s\n' target seconds executions exec/s cov ft crashes result
for t in "${targets[@]}"; do
  if [[ -f .cache/fuzz/$t/result ]]; then
    cat ".cache/fuzz/$t/result"
    grep -q ' ok$' ".cache/fuzz/$t/result" || failed=1
  else
    echo "$t: no result (the run was interrupted)"
    failed=1
  fi
done
exit $failed
