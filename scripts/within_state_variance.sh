#!/usr/bin/env bash
# The within-state variance analysis of docs/LEARNING.md: a short training run that labels 10 random
# actions per sampled state with the raw oracle Q (the setting of Algorithm 1 as printed, but several
# actions per state so that states can be compared), then scripts/within_state_variance.py on its data.
# Usage: scripts/within_state_variance.sh [OUT_DIR]  (default out/variance; EXPLORE_BIN as in reproduce2d.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/variance}
bin=${EXPLORE_BIN:-./build/explore}
[[ -x $bin ]] || scripts/build.sh
if [[ ! -f $out/dataset.bin ]]; then
  [[ -f $out/config.json ]] && $bin train --resume "$out" || \
    $bin train --config configs/paper2d_periphery_blocks.yaml --out "$out" --set train.iterations=15 \
      --set train.query_all_actions=false --set train.actions_per_state=10 --set train.label=q \
      --set train.oracle_replan=true --set train.regressor=random_forest --set train.max_train_points=0 \
      --set train.validation_worlds=2
fi
python3 scripts/within_state_variance.py "$out/dataset.bin"
