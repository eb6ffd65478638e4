#!/usr/bin/env bash
# The Python Env's overhead over the C++ episode step (docs/PERFORMANCE.md, "The Python Env"), on the
# 2D paper preset (block_world, 500 x 500, |A| = 300, T = 30), with and without the feature matrix.
# Writes docs/perf/python_env.jsonl (one summary line per variant). Usage: scripts/bench-python-env.sh
# [INSTANCES] [REPEATS] (defaults 6 and 7). Needs the build's Python module (build/python).
set -euo pipefail
cd "$(dirname "$0")/.."
instances=${1:-6}
repeats=${2:-7}
mkdir -p docs/perf
out=docs/perf/python_env.jsonl
: >"$out"
for features in 1 0; do
  PYTHONPATH=build/python /usr/bin/python3 bench/python/env_overhead.py configs/paper2d_block_world.yaml \
    --instances "$instances" --repeats "$repeats" --features "$features" | tail -1 | tee -a "$out"
done
