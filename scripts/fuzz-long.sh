#!/usr/bin/env bash
# The recorded long fuzz runs (docs/FUZZING.md): every target for SECONDS (default 600) on LANES
# parallel lanes (default 2), each lane running its share of the targets one after another through
# scripts/fuzz.sh. Logs: .cache/fuzz-long/lane_K.log; summary lines at the end of each.
#   scripts/fuzz-long.sh [SECONDS=600] [LANES=2]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
lanes=${2:-2}
targets=()
for f in fuzz/fuzz_*.cpp; do t=${f#fuzz/fuzz_}; targets+=("${t%.cpp}"); done
scripts/fuzz.sh 1 "${targets[@]}" >/dev/null  # installs, configures and builds once (1 s per target)
mkdir -p .cache/fuzz-long
pids=()
for ((k = 0; k < lanes; k++)); do
  mine=()
  for ((i = k; i < ${#targets[@]}; i += lanes)); do mine+=("${targets[i]}"); done
  FUZZ_SKIP_DEPS=1 FUZZ_SKIP_BUILD=1 FUZZ_PARALLEL=1 scripts/fuzz.sh "$seconds" "${mine[@]}" > ".cache/fuzz-long/lane_$k.log" 2>&1 &
  pids+=($!)
done
status=0
for p in "${pids[@]}"; do wait "$p" || status=1; done
cat .cache/fuzz-long/lane_*.log | grep -vE '^target ' | sort
exit $status
