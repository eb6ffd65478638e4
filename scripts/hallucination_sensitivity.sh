#!/usr/bin/env bash
# Why the hallucinating oracle scores what it does, and which posterior it uses (docs/REPRODUCTION.md,
# "The hallucinating oracle"): on the dev split (5 worlds x 4 node sets of each 2D paper preset) the
# yardstick with each posterior (hallucinating_oracle.posterior: reweight, composite) at pool sizes
# K = 16 and 64, next to oracle_argmax_q (the same decision rule with a perfect posterior), the oracle,
# the preset's tuned heuristics and its shipped ExpLOre model (models/paper2d_DATASET.bin). Composite
# at K = 64 rolls out all 64 worlds at every decision (about 85 s an instance on one core), so it runs
# on periphery_blocks only. The default posterior and K are chosen from this table (dev only).
# Then scripts/hallucination_table.py writes docs/reproduction/hallucination.md.
# Usage: scripts/hallucination_sensitivity.sh [OUT_DIR]  (default out/hallucination; EXPLORE_BIN as in reproduce2d.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/hallucination}
bin=${EXPLORE_BIN:-./build/explore}
[[ -x $bin ]] || scripts/build.sh
mkdir -p "$out"
# The commit of the binary's sources, for the table (EXPLORE_BIN: a copy built from HEAD).
git rev-parse --short=12 HEAD > "$out/commit" 2>/dev/null || echo unknown > "$out/commit"
if [[ -n $(git status --porcelain -- src 2>/dev/null) ]]; then echo "$(cat "$out/commit") with uncommitted src changes" > "$out/commit"; fi
heuristics=$($bin policies --kind heuristic --comma)  # the registry's (explore policies)
small="--set eval.worlds=5 --set eval.node_sets=4"

once() {  # out_dir, then the eval arguments: skipped when out_dir/results.json exists
  local dir=$1
  shift
  [[ -f $dir/results.json ]] && return 0
  # shellcheck disable=SC2086
  $bin eval --split dev --out "$dir" $small --no-html "$@"
}

variant() {  # dataset posterior K
  once "$out/$1/$2_K$3" --config "configs/paper2d_$1.yaml" --episodes --set "policies=[hallucinating_oracle]" \
    --set hallucinating_oracle.posterior="$2" --set hallucinating_oracle.pool_size="$3"
}

for ds in periphery_blocks block_world parallel_lines poisson_disks; do
  learned=""
  [[ -f models/paper2d_$ds.bin ]] && learned=",explore:models/paper2d_$ds.bin"
  once "$out/$ds/references" --config "configs/paper2d_$ds.yaml" --set "policies=[$heuristics,oracle_argmax_q,oracle$learned]"
  variant "$ds" reweight 16
  variant "$ds" reweight 64
  variant "$ds" composite 16
done
variant periphery_blocks composite 64
python3 scripts/hallucination_table.py "$out" > docs/reproduction/hallucination.md
echo "hallucination_sensitivity: wrote docs/reproduction/hallucination.md"
