#!/usr/bin/env bash
# Finds the commit that made a benchmark slower: a binary search over the first-parent history from
# GOOD to BAD, where each tested commit is built and measured A/B against GOOD in the same run
# (scripts/bench-compare.sh), since this machine drifts by up to 1.5x between runs.
#   scripts/bench-bisect.sh GOOD BAD [FILTER=BM_HeuristicDecision] [THRESHOLD=1.07] [ROUNDS=4] [BINARY=explore_bench]
# A commit is "slow" when the median over FILTER's benchmarks of B / A (commit / GOOD) is above
# THRESHOLD, else "fast". A commit that does not build is skipped (its neighbour is tried). Prints one
# line per tested commit and the first slow commit; the log of every A/B is kept in
# .cache/bench-bisect/SHA.log. Each step costs one build of the tested commit's benchmark (about
# 4 minutes on 2 cores) plus the A/B.
set -euo pipefail
cd "$(dirname "$0")/.."
good=${1:?usage: scripts/bench-bisect.sh GOOD BAD [FILTER] [THRESHOLD] [ROUNDS] [BINARY]}
bad=${2:?usage: scripts/bench-bisect.sh GOOD BAD [FILTER] [THRESHOLD] [ROUNDS] [BINARY]}
filter=${3:-BM_HeuristicDecision}
threshold=${4:-1.07}
rounds=${5:-4}
binary=${6:-explore_bench}
logs=.cache/bench-bisect
mkdir -p "$logs"
good_sha=$(git rev-parse --verify "$good^{commit}") || { echo "bench-bisect: '$good' is not a commit" >&2; exit 2; }
bad_sha=$(git rev-parse --verify "$bad^{commit}") || { echo "bench-bisect: '$bad' is not a commit" >&2; exit 2; }
mapfile -t commits < <(git rev-list --first-parent --reverse "$good_sha..$bad_sha")
((${#commits[@]})) || { echo "bench-bisect: no commits between $good and $bad" >&2; exit 2; }

# ratio SHA: the median B / A of the FILTER rows, or "untestable" when the commit does not build.
ratio() {
  local sha=$1 log=$logs/$1.log
  if ! scripts/bench-compare.sh "$good_sha" "$sha" "$filter" "$rounds" "$binary" >"$log" 2>&1; then
    echo untestable
    return
  fi
  python3 - "$log" <<'PY'
import statistics, sys
rows = [l for l in open(sys.argv[1]) if l.startswith("| BM_")]
print(f"{statistics.median(float(l.split('|')[4]) for l in rows):.3f}")
PY
}

lo=-1                    # index of the last commit known fast (-1: GOOD itself)
hi=$((${#commits[@]} - 1))  # index of a commit known slow (BAD, measured first)
r=$(ratio "${commits[$hi]}")
echo "bench-bisect: BAD ${commits[$hi]:0:12} B/A $r (threshold $threshold, filter '$filter')"
if [[ $r == untestable ]] || ! python3 -c "import sys; sys.exit(0 if $r > $threshold else 1)"; then
  echo "bench-bisect: BAD is not slower than GOOD by more than the threshold: nothing to find"
  exit 0
fi
while ((hi - lo > 1)); do
  mid=$(((lo + hi) / 2))
  r=$(ratio "${commits[$mid]}")
  step=$mid
  while [[ $r == untestable && $step -lt $((hi - 1)) ]]; do  # a commit that does not build: try the next
    echo "bench-bisect: ${commits[$step]:0:12} does not build; trying the next commit"
    step=$((step + 1))
    r=$(ratio "${commits[$step]}")
  done
  [[ $r == untestable ]] && { echo "bench-bisect: no buildable commit left between the bounds" >&2; exit 1; }
  subject=$(git log -1 --format=%s "${commits[$step]}" | cut -c1-80)
  if python3 -c "import sys; sys.exit(0 if $r > $threshold else 1)"; then
    echo "bench-bisect: ${commits[$step]:0:12} B/A $r slow  $subject"
    hi=$step
  else
    echo "bench-bisect: ${commits[$step]:0:12} B/A $r fast  $subject"
    lo=$step
  fi
done
echo "bench-bisect: first slow commit: ${commits[$hi]:0:12} $(git log -1 --format=%s "${commits[$hi]}" | cut -c1-100)"
