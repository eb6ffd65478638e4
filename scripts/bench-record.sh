#!/usr/bin/env bash
# Runs benchmark binaries and keeps each run as a record: Google Benchmark's JSON (its "context" has
# the host, CPU count, clock, caches and load) plus an "explore_machine" block with what that context
# lacks (as OMPL's MachineSpecs does): the CPU model, cores, memory, compiler and flags of the build,
# the commit (marked "+changes" when the working tree differs from it) and the command line.
#   scripts/bench-record.sh [-b BUILD_DIR] [-o RECORDS_DIR] [-r REPETITIONS] BINARY [FILTER] [BINARY [FILTER] ...]
# e.g. scripts/bench-record.sh explore_bench 'BM_HeuristicDecision|BM_LearnedDecision' explore_bench_3d BM_Gain3d50
# BINARY is a name in BUILD_DIR (default build) or a path; FILTER a --benchmark_filter (default: all).
# Writes RECORDS_DIR/DATE_COMMIT_BINARY.json (default bench/records), one file per binary, and prints
# their paths. scripts/bench_table.py turns records into the tables of docs/PERFORMANCE.md.
set -euo pipefail
cd "$(dirname "$0")/.."
build=build records=bench/records reps=1
while getopts "b:o:r:" opt; do
  case $opt in
    b) build=$OPTARG ;;
    o) records=$OPTARG ;;
    r) reps=$OPTARG ;;
    *) exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[[ $# -ge 1 ]] || { echo "usage: $0 [-b BUILD_DIR] [-o RECORDS_DIR] [-r REPETITIONS] BINARY [FILTER] ..." >&2; exit 2; }
mkdir -p "$records"
commit=$(git rev-parse --short=12 HEAD)
git diff --quiet HEAD -- src bench include CMakeLists.txt || commit="$commit+changes"
stamp=$(date -u +%Y%m%dT%H%M%SZ)
is_binary() { [[ -n $1 && ((-f $1 && -x $1) || (-f $build/$1 && -x $build/$1)) ]]; }  # not a folder
# Every binary is checked before the first one runs, so a typo does not cost a finished run.
args=("$@")
for ((k = 0; k < ${#args[@]}; ++k)); do
  is_binary "${args[k]}" || { echo "bench-record: no benchmark binary '${args[k]}' (looked in $build/)" >&2; exit 2; }
  if ((k + 1 < ${#args[@]})) && ! is_binary "${args[k + 1]}"; then ((++k)); fi  # its filter
done
while [[ $# -gt 0 ]]; do
  bin=$1
  shift
  filter=.
  if [[ $# -gt 0 ]] && ! is_binary "$1"; then filter=${1:-.}; shift; fi  # '' is every benchmark
  path=$bin
  [[ -f $path && -x $path ]] || path=$build/$bin  # checked above
  name=$(basename "$path")
  raw=$(mktemp)
  "$path" --benchmark_filter="$filter" --benchmark_repetitions="$reps" --benchmark_out="$raw" \
    --benchmark_out_format=json > /dev/null
  out="$records/${stamp}_${commit}_${name}.json"
  /usr/bin/python3 - "$raw" "$out" "$build" "$commit" "$path --benchmark_filter=$filter --benchmark_repetitions=$reps" <<'PY'
import json, os, platform, re, subprocess, sys
raw, out, build, commit, command = sys.argv[1:]
record = json.load(open(raw))
def cpu_model():
    for line in open("/proc/cpuinfo"):
        if line.startswith("model name"):
            return line.split(":", 1)[1].strip()
    return platform.processor() or "unknown"
def mem_kb():
    for line in open("/proc/meminfo"):
        if line.startswith("MemTotal:"):
            return int(line.split()[1])
    return 0
cache = {}
try:
    for line in open(os.path.join(build, "CMakeCache.txt")):
        m = re.match(r"(CMAKE_CXX_COMPILER|CMAKE_BUILD_TYPE|CMAKE_CXX_FLAGS|CMAKE_CXX_FLAGS_RELEASE)(?::\w+)?=(.*)", line.strip())
        if m:
            cache[m.group(1)] = m.group(2)
except OSError:
    pass
compiler = cache.get("CMAKE_CXX_COMPILER", "c++")
try:
    version = subprocess.run([compiler, "--version"], capture_output=True, text=True).stdout.splitlines()[0]
except (OSError, IndexError):
    version = compiler
record["explore_machine"] = {
    "cpu_model": cpu_model(), "cores": os.cpu_count(), "memory_kb": mem_kb(),
    "kernel": platform.release(), "compiler": version,
    "build_type": cache.get("CMAKE_BUILD_TYPE", ""),
    "flags": " ".join(f for f in (cache.get("CMAKE_CXX_FLAGS", ""), cache.get("CMAKE_CXX_FLAGS_RELEASE", "")) if f),
    "commit": commit, "command": command,
}
with open(out, "w") as f:
    json.dump(record, f, indent=1)
    f.write("\n")
PY
  rm -f "$raw"
  echo "$out"
done
