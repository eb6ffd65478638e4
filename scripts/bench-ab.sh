#!/usr/bin/env bash
# A/B of two benchmark binaries in one run: alternates A and B for ROUNDS rounds (the machine drifts
# by up to 1.5x between runs, so both are measured side by side), then prints each benchmark's median
# real time for A and B and the ratio B/A. Usage:
#   scripts/bench-ab.sh OLD_BINARY NEW_BINARY [FILTER] [ROUNDS]
# e.g. scripts/bench-ab.sh /tmp/old/build/explore_bench build/explore_bench BM_HeuristicDecision 8
set -euo pipefail
a=${1:?usage: scripts/bench-ab.sh A_BINARY B_BINARY [FILTER] [ROUNDS]}
b=${2:?usage: scripts/bench-ab.sh A_BINARY B_BINARY [FILTER] [ROUNDS]}
filter=${3:-.}
rounds=${4:-6}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for r in $(seq 1 "$rounds"); do
  for side in a b; do
    bin=$a; [ "$side" = b ] && bin=$b
    "$bin" --benchmark_filter="$filter" --benchmark_format=json --benchmark_out="$tmp/$side.$r.json" \
      --benchmark_out_format=json > /dev/null 2>&1
  done
done
/usr/bin/python3 - "$tmp" "$rounds" "$a" "$b" <<'PY'
import json, statistics, sys
tmp, rounds, a, b = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4]
times = {"a": {}, "b": {}}
for side in "ab":
    for r in range(1, rounds + 1):
        try:
            run = json.load(open(f"{tmp}/{side}.{r}.json"))
        except (OSError, ValueError):
            sys.exit(f"bench-ab: {a if side == 'a' else b} wrote no results: does the filter match a benchmark?")
        for bm in run["benchmarks"]:
            times[side].setdefault(bm["name"], []).append(bm["real_time"])
print(f"A = {a}\nB = {b}\n{rounds} alternating rounds; median real time per benchmark\n")
print(f"| benchmark | A | B | B / A |\n|---|---|---|---|")
for name in times["a"]:
    if name not in times["b"]:
        continue
    ma, mb = statistics.median(times["a"][name]), statistics.median(times["b"][name])
    print(f"| {name} | {ma:.3f} | {mb:.3f} | {mb / ma:.3f} |")
PY
