#!/usr/bin/env bash
# Part of the 2D study on the test split (docs/REPRODUCTION.md, "Transfer and sample efficiency"):
#  1. transfer: every 2D dataset's ExpLOre model (out/reproduction/DS/train, made by reproduce2d.sh) on
#     every other dataset's test instances (10 x 10, --split test), next to that dataset's heuristics;
#  2. sample efficiency on periphery_blocks: test reward of pi_i for chosen iterations i, against the
#     number of oracle labels, for ExpLOre's defaults and for Algorithm 1 as printed (one random action
#     per state, raw Q, re-planning oracle, dlib forest; docs/LEARNING.md).
# Then scripts/protocol_tables.py writes docs/reproduction/transfer.md. Finished evaluations are kept.
# Usage: scripts/transfer2d.sh [OUT_DIR]  (default out/reproduction; EXPLORE_BIN as in reproduce2d.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/reproduction}
bin=${EXPLORE_BIN:-./build/explore}
[[ -x $bin ]] || scripts/build.sh
heuristics=$($bin policies --kind heuristic --comma)  # the registry's (explore policies)
datasets="periphery_blocks parallel_lines poisson_disks block_world"

once() {  # out_dir, then the eval arguments: skipped when out_dir/results.json exists
  local dir=$1
  shift
  [[ -f $dir/results.json ]] && return 0
  $bin eval --split test --out "$dir" "$@"
}

for test in $datasets; do
  models=""
  for train in $datasets; do
    [[ -f $out/$train/train/model.bin ]] && models+=",explore:$out/$train/train/model.bin"
  done
  once "$out/transfer/to_$test" --config "configs/paper2d_$test.yaml" --set "policies=[$heuristics${models}]"
done

# Sample efficiency. The as-printed run (N = 100, m = 100: 10,000 labels) trains in a few minutes.
as_printed="--set train.query_all_actions=false --set train.actions_per_state=1 --set train.label=q \
  --set train.oracle_replan=true --set train.regressor=random_forest --set train.max_train_points=0"
dir=$out/sample_efficiency
if [[ -f $dir/as_printed/config.json ]]; then
  $bin train --resume "$dir/as_printed"
else
  # shellcheck disable=SC2086
  $bin train --config configs/paper2d_periphery_blocks.yaml --out "$dir/as_printed" $as_printed
fi
for i in 1 2 3 5 10 20 30 50 100; do
  n=$(printf "%03d" "$i")
  for run in defaults as_printed; do
    train_dir=$out/periphery_blocks/train
    [[ $run == as_printed ]] && train_dir=$dir/as_printed
    model=$train_dir/models/iter_$n.model
    [[ -f $model ]] || continue
    once "$dir/${run}_iter_$n" --config configs/paper2d_periphery_blocks.yaml --set "policies=[explore:$model]"
  done
done
python3 scripts/protocol_tables.py "$out" > docs/reproduction/transfer.md
echo "transfer2d: wrote docs/reproduction/transfer.md"
