#!/usr/bin/env bash
# The 2D reproduction study (docs/REPRODUCTION.md): for each dataset, train ExpLOre with the paper's
# settings (configs/paper2d_*.yaml) and evaluate it against every heuristic, random, greedy and the
# oracle on 10 unseen worlds x 10 node sets and on 1 unseen world x 100 node sets; then train on
# synthetic block worlds at SLAM-map scale and test on the real maps. Interrupted runs resume.
# Usage: scripts/reproduce2d.sh [OUT_DIR]   (default out/reproduction; about 70 minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/reproduction}
bin=./build/explore
[[ -x $bin ]] || scripts/build.sh
heuristics="average_entropy,occlusion_aware,unobserved_voxel,rear_side_voxel,rear_side_entropy,proximity_count"

train() {  # config dir: a fresh run, or resume (a finished run resumes to a no-op)
  if [[ -f $2/config.json ]]; then $bin train --resume "$2"; else $bin train --config "$1" --out "$2"; fi
}

for ds in periphery_blocks parallel_lines poisson_disks block_world; do
  cfg=configs/paper2d_$ds.yaml
  dir=$out/$ds
  train "$cfg" "$dir/train"
  policies="[$heuristics,random,greedy,oracle,explore:$dir/train/model.bin]"
  $bin eval --config "$cfg" --out "$dir/test_10x10" --set "policies=$policies"
  $bin eval --config "$cfg" --out "$dir/test_1x100" --set "policies=$policies" --set eval.worlds=1 --set eval.node_sets=100
done

dir=$out/real_maps
train configs/real2d_train.yaml "$dir/train"
policies="[$heuristics,random,greedy,oracle,explore:$dir/train/model.bin]"
if [[ -d ../shared/data/maps2d ]]; then
  $bin eval --config configs/real2d_maps.yaml --out "$dir/test_maps" --set "policies=$policies"
else
  echo "reproduce2d: ../shared/data/maps2d is absent; skipping the real-map test" >&2
fi
$bin eval --config configs/real2d_train.yaml --out "$dir/test_10x10" --set "policies=$policies" --set eval.worlds=10 --set eval.node_sets=10

python3 scripts/reproduction_table.py "$out" > "$out/results.md"
mkdir -p docs/reproduction
for ds in parallel_lines periphery_blocks poisson_disks block_world real_maps; do
  for sub in test_10x10 test_1x100 test_maps; do
    [[ -f $out/$ds/$sub/curves.png ]] && cp "$out/$ds/$sub/curves.png" "docs/reproduction/${ds}_${sub}_curves.png"
  done
  for p in average_entropy rear_side_voxel; do
    [[ -f $out/$ds/test_1x100/snapshots_$p.png ]] && cp "$out/$ds/test_1x100/snapshots_$p.png" "docs/reproduction/${ds}_snapshots_$p.png"
  done
  snap=$(ls "$out/$ds"/test_1x100/snapshots_explore_*.png 2>/dev/null | head -1 || true)
  [[ -n $snap ]] && cp "$snap" "docs/reproduction/${ds}_snapshots_explore.png"
done
cp "$out/results.md" docs/reproduction/results.md
echo "reproduce2d: wrote $out/results.md and docs/reproduction/"
