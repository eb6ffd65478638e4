#!/usr/bin/env bash
# Why the hallucinating oracle scores what it does (docs/REPRODUCTION.md, "The hallucinating oracle"):
# on the dev split (5 worlds x 4 node sets of two 2D presets), the yardstick for pool sizes K = 16, 64,
# 256 and per-cell errors eps = 0.05, 0.2, 0.45, next to oracle_argmax_q (the same decision rule with a
# perfect posterior), the oracle, the heuristics and ExpLOre (when reproduce2d.sh has trained it).
# No choice for the test numbers is made from this: the yardstick keeps its defaults (K = 64, eps = 0.05).
# Then scripts/hallucination_table.py writes docs/reproduction/hallucination.md.
# Usage: scripts/hallucination_sensitivity.sh [OUT_DIR]  (default out/hallucination; EXPLORE_BIN as in reproduce2d.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/hallucination}
bin=${EXPLORE_BIN:-./build/explore}
[[ -x $bin ]] || scripts/build.sh
heuristics="average_entropy,occlusion_aware,unobserved_voxel,rear_side_voxel,rear_side_entropy,proximity_count"
small="--set eval.worlds=5 --set eval.node_sets=4"

once() {  # out_dir, then the eval arguments: skipped when out_dir/results.json exists
  local dir=$1
  shift
  [[ -f $dir/results.json ]] && return 0
  # shellcheck disable=SC2086
  $bin eval --split dev --out "$dir" $small "$@"
}

for ds in periphery_blocks block_world; do
  cfg=configs/paper2d_$ds.yaml
  model=out/reproduction/$ds/train/model.bin
  learned=""
  [[ -f $model ]] && learned=",explore:$model"
  once "$out/$ds/references" --config "$cfg" --set "policies=[$heuristics,oracle_argmax_q,oracle$learned]"
  for k in 16 64 256; do
    once "$out/$ds/K${k}_eps0.05" --config "$cfg" --set "policies=[hallucinating_oracle]" --set hallucinating_oracle.pool_size=$k
  done
  for eps in 0.2 0.45; do
    once "$out/$ds/K64_eps$eps" --config "$cfg" --set "policies=[hallucinating_oracle]" --set hallucinating_oracle.epsilon=$eps
  done
done
python3 scripts/hallucination_table.py "$out" > docs/reproduction/hallucination.md
echo "hallucination_sensitivity: wrote docs/reproduction/hallucination.md"
