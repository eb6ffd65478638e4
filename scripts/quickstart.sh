#!/usr/bin/env bash
# The README's main job: install what is missing, build, train ExpLOre on a small default
# (configs/quickstart.yaml) and compare it with the six heuristics, random, greedy and the oracle.
# Writes out/quickstart/train (model, data set, training.json) and out/quickstart/eval (results.json,
# curves.png, snapshots, report.md). A second run resumes or reuses the finished training.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
out=out/quickstart
if [[ -f $out/train/config.json ]]; then
  ./build/explore train --resume $out/train
else
  ./build/explore train --config configs/quickstart.yaml --out $out/train
fi
./build/explore eval --config configs/quickstart.yaml --out $out/eval --set \
  "policies=[average_entropy,occlusion_aware,unobserved_voxel,rear_side_voxel,rear_side_entropy,proximity_count,random,greedy,hallucinating_oracle,oracle,explore:$out/train/model.bin]"
echo "quickstart: open $out/eval/report.md"
