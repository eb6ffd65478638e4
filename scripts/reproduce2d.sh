#!/usr/bin/env bash
# The 2D reproduction study (docs/REPRODUCTION.md): for each dataset, train ExpLOre with the paper's
# settings (configs/paper2d_*.yaml) and evaluate it against every heuristic, random, greedy and the
# oracle on 10 unseen worlds x 10 node sets and on 1 unseen world x 100 node sets; then train on
# synthetic block worlds at SLAM-map scale and test on the real maps. Every evaluation is on the test
# split (explore eval --split test) and includes the hallucinating oracle. Interrupted runs resume.
# Usage: scripts/reproduce2d.sh [OUT_DIR]   (default out/reproduction; about 15 minutes per dataset
# on 2 cores at the paper's N = 100). REPRO_ITERATIONS=K trains new runs with N = K instead (a shorter
# study; the tables then say so through training.json). Finished trainings and evaluations are kept.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/reproduction}
bin=${EXPLORE_BIN:-./build/explore}  # EXPLORE_BIN: a fixed copy of the binary, for a study that runs while you build
[[ -x $bin ]] || scripts/build.sh
heuristics="average_entropy,occlusion_aware,unobserved_voxel,rear_side_voxel,rear_side_entropy,proximity_count"

train() {  # config dir: a fresh run, or resume (a finished run resumes to a no-op)
  if [[ -f $2/config.json ]]; then
    $bin train --resume "$2"
  else
    $bin train --config "$1" --out "$2" ${REPRO_ITERATIONS:+--set train.iterations=$REPRO_ITERATIONS}
  fi
}

evaluate() {  # config out_dir model [--set ...]: a test look, made once: skipped whenever results.json exists
  local cfg=$1 dir=$2 model=$3
  shift 3
  if [[ -f $dir/results.json ]]; then
    [[ $dir/results.json -ot $model ]] && echo "reproduce2d: $dir is older than $model; not re-run (a test look is made once: delete $dir to make another)" >&2
    return 0
  fi
  $bin eval --config "$cfg" --split test --out "$dir" \
    --set "policies=[$heuristics,random,greedy,hallucinating_oracle,oracle,explore:$model]" "$@"
}

for ds in periphery_blocks parallel_lines poisson_disks block_world; do
  cfg=configs/paper2d_$ds.yaml
  dir=$out/$ds
  train "$cfg" "$dir/train"
  evaluate "$cfg" "$dir/test_10x10" "$dir/train/model.bin"
  evaluate "$cfg" "$dir/test_1x100" "$dir/train/model.bin" --set eval.worlds=1 --set eval.node_sets=100
done

dir=$out/real_maps
train configs/real2d_blocks_train.yaml "$dir/train"
if [[ -d ../shared/data/maps2d ]]; then
  evaluate configs/real2d_maps.yaml "$dir/test_maps" "$dir/train/model.bin" --set hallucinating_oracle.prior=real2d_blocks_train.yaml
else
  echo "reproduce2d: ../shared/data/maps2d is absent; skipping the real-map test" >&2
fi
evaluate configs/real2d_blocks_train.yaml "$dir/test_10x10" "$dir/train/model.bin" --set eval.worlds=10 --set eval.node_sets=10

python3 scripts/reproduction_table.py "$out" > "$out/results.md"
mkdir -p docs/reproduction
for ds in parallel_lines periphery_blocks poisson_disks block_world real_maps; do
  for sub in test_10x10 test_1x100 test_maps; do
    [[ -f $out/$ds/$sub/curves.png ]] && cp "$out/$ds/$sub/curves.png" "docs/reproduction/${ds}_${sub}_curves.png"
  done
  for p in average_entropy rear_side_voxel hallucinating_oracle; do
    [[ -f $out/$ds/test_1x100/snapshots_$p.png ]] && cp "$out/$ds/test_1x100/snapshots_$p.png" "docs/reproduction/${ds}_snapshots_$p.png"
  done
  snap=$(ls "$out/$ds"/test_1x100/snapshots_explore_*.png 2>/dev/null | head -1 || true)
  [[ -n $snap ]] && cp "$snap" "docs/reproduction/${ds}_snapshots_explore.png"
done
cp "$out/results.md" docs/reproduction/results.md
echo "reproduce2d: wrote $out/results.md and docs/reproduction/"
