#!/usr/bin/env bash
# A/B of two commits in one run, the way every speed claim is measured (the machine drifts by up to
# 1.5x between runs): builds each commit's benchmarks in its own worktree (Release, the project's
# flags; kept in .cache/bench-compare/SHA, so a commit is configured once), then alternates the two builds
# for ROUNDS rounds per binary (scripts/bench-ab.sh) and prints the median real time of each side and
# the ratio B / A per benchmark.
#   scripts/bench-compare.sh A B [FILTER=.] [ROUNDS=6] [BINARIES="explore_bench explore_bench_3d"]
# A and B are anything git rev-parse takes (a commit, a branch, HEAD~3); "WORKTREE" as B measures the
# current working tree's build/ against A. e.g.
#   scripts/bench-compare.sh HEAD~5 HEAD 'BM_HeuristicDecision' 10 explore_bench
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
a=${1:?usage: scripts/bench-compare.sh A B [FILTER] [ROUNDS] [BINARIES]}
b=${2:?usage: scripts/bench-compare.sh A B [FILTER] [ROUNDS] [BINARIES]}
filter=${3:-.}
rounds=${4:-6}
binaries=${5:-explore_bench explore_bench_3d}
cache=$repo/.cache/bench-compare
mkdir -p "$cache"

build_commit() {  # prints the build folder of commit $1 (building it if needed)
  local rev=$1 sha dir
  if [[ $rev == WORKTREE ]]; then
    cmake --build build -j"$(nproc)" >&2
    echo "$repo/build"
    return
  fi
  sha=$(git rev-parse --verify "$rev^{commit}") || { echo "bench-compare: '$rev' is not a commit" >&2; exit 2; }
  dir=$cache/$sha
  if [[ ! -f $dir/configured ]]; then
    rm -rf "$dir"
    git worktree prune  # a half-made worktree of an interrupted call
    git worktree add --detach "$dir/src" "$sha" >&2
    echo "bench-compare: building $rev ($sha) in $dir/build" >&2
    cmake -S "$dir/src" -B "$dir/build" -DCMAKE_BUILD_TYPE=Release -DEXPLORE_BUILD_TESTS=OFF \
      -DEXPLORE_BUILD_BENCH=ON -DEXPLORE_PYTHON=OFF -DEXPLORE_ROS=OFF -DEXPLORE_WEB=OFF >/dev/null
    touch "$dir/configured"
  fi
  # Only the benchmark binaries asked for (and what they link); up to date ones cost nothing, so a
  # later call asking for another binary of a cached commit builds it.
  for bin in $binaries; do cmake --build "$dir/build" -j"$(nproc)" --target "$bin" >&2; done
  echo "$dir/build"
}

build_a=$(build_commit "$a")
build_b=$(build_commit "$b")
echo "bench-compare: A = $a ($build_a), B = $b ($build_b); $rounds alternating rounds per binary, filter '$filter'"
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
for bin in $binaries; do
  [[ -x $build_a/$bin && -x $build_b/$bin ]] || { echo "bench-compare: $bin is missing in one build (older commit?)" >&2; continue; }
  echo
  echo "### $bin"
  scripts/bench-ab.sh "$build_a/$bin" "$build_b/$bin" "$filter" "$rounds" | tail -n +4
done
