#!/usr/bin/env bash
# Alternates already-built benchmark binaries (variants of one benchmark program, e.g. copies of
# build/explore_bench made from different working trees) for ROUNDS rounds of 5 repetitions each, and
# prints, per benchmark and binary, the fastest and the median repetition time (ms). The fastest is the
# figure to compare when this VM's speed moves during the run: a neighbour's load only adds time.
# For two commits use scripts/bench-compare.sh, which also builds them.
#   scripts/bench-binaries.sh FILTER ROUNDS BINARY BINARY [BINARY ...]
set -euo pipefail
if [ $# -lt 4 ] || [ "${1:-}" = "-h" ] || [ "${1:-}" = "--help" ]; then
  sed -n '2,7p' "$0" | sed 's/^# \{0,1\}//'
  [ $# -ge 4 ] && exit 0 || exit 2
fi
filter=$1 rounds=$2
shift 2
[[ "$rounds" =~ ^[1-9][0-9]*$ ]] || { echo "bench-binaries: ROUNDS must be a positive integer, not '$rounds'" >&2; exit 2; }
for b in "$@"; do
  [ -x "$b" ] || { echo "bench-binaries: $b is not an executable file" >&2; exit 2; }
  "$b" --benchmark_list_tests --benchmark_filter="$filter" 2>/dev/null | grep -q . ||
    { echo "bench-binaries: $b has no benchmark matching '$filter'" >&2; exit 2; }
done
raw=$(mktemp)
trap 'rm -f "$raw"' EXIT
for _ in $(seq "$rounds"); do
  for b in "$@"; do
    "$b" --benchmark_filter="$filter" --benchmark_repetitions=5 --benchmark_format=json 2>/dev/null |
      /usr/bin/python3 -c '
import json, sys
for x in json.load(sys.stdin)["benchmarks"]:
    if x.get("run_type") == "iteration":
        scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[x["time_unit"]]
        print(sys.argv[1], x["run_name"], x["real_time"] * scale, sep="\t")' "$b" >> "$raw"
  done
done
/usr/bin/python3 - "$raw" "$@" <<'PY'
import collections, statistics, sys
times = collections.defaultdict(list)
for line in open(sys.argv[1]):
    binary, name, ms = line.rstrip("\n").split("\t")
    times[(name, binary)].append(float(ms))
binaries = sys.argv[2:]
print("| benchmark | " + " | ".join(f"{b}: fastest / median (ms)" for b in binaries) + " | fastest / first's |")
print("|---|" + "---|" * (len(binaries) + 1))
for name in sorted({n for n, _ in times}):
    cells, fastest = [], []
    for b in binaries:
        t = times.get((name, b))
        cells.append(f"{min(t):.3f} / {statistics.median(t):.3f}" if t else "–")
        fastest.append(min(t) if t else None)
    ratios = " ".join(f"{f / fastest[0]:.3f}" for f in fastest[1:] if f and fastest[0])
    print(f"| {name} | " + " | ".join(cells) + f" | {ratios} |")
PY
