#!/usr/bin/env bash
# The 2D reproduction study (docs/REPRODUCTION.md): for each dataset, train ExpLOre with the paper's
# settings (configs/paper2d_*.yaml) and evaluate it against every heuristic, random, greedy and the
# oracle on 10 unseen worlds x 10 node sets and on 1 unseen world x 100 node sets; then train on
# synthetic block worlds at SLAM-map scale and test on the real maps. Every evaluation is on the test
# split (explore eval --split test) and includes the hallucinating oracle. Beside each dataset's
# ExpLOre (the presets' learner: every feasible action's advantage, boosted trees) it trains the
# paper's Algorithm 1 as printed (one action per sampled state, its raw Q from the re-planning
# oracle's roll-out, a random forest; its iteration chosen on the validation stream like every model)
# and evaluates both in the same test look. Interrupted runs resume (a training from its checkpoint, an
# evaluation from the instances it finished: explore eval keeps them in OUT/eval_checkpoint).
# Usage: scripts/reproduce2d.sh [OUT_DIR]   (default out/reproduction; about 15 minutes per dataset
# on 2 cores at the paper's N = 100). REPRO_ITERATIONS=K trains new runs with N = K instead (a shorter
# study; the tables then say so through training.json). Finished trainings and evaluations are kept.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/reproduction}
bin=${EXPLORE_BIN:-./build/explore}  # EXPLORE_BIN: a fixed copy of the binary, for a study that runs while you build
[[ -x $bin ]] || scripts/build.sh
heuristics=$($bin policies --kind heuristic --comma)  # the registry's (explore policies)

train() {  # config dir [--set ...]: a fresh run, or resume (a finished run resumes to a no-op)
  local cfg=$1 dir=$2
  shift 2
  if [[ -f $dir/config.json ]]; then
    $bin train --resume "$dir"
  else
    $bin train --config "$cfg" --out "$dir" ${REPRO_ITERATIONS:+--set train.iterations=$REPRO_ITERATIONS} "$@"
  fi
}

# The paper's Algorithm 1 as printed (Choudhury et al. 2017): m sampled states per iteration, one random
# feasible action each, labelled with Q of the oracle's roll-out (re-planning, its Q^{π_OR}), regressed
# raw by a random forest.
algorithm1=(--set train.regressor=random_forest --set train.query_all_actions=false --set train.actions_per_state=1
            --set train.label=q --set train.rollout=oracle --set train.oracle_replan=true --set train.max_train_points=0)

evaluate() {  # config out_dir model model2 [--set ...]: a test look, made once: skipped whenever results.json exists
  local cfg=$1 dir=$2 model=$3 model2=$4
  shift 4
  if [[ -f $dir/results.json ]]; then
    [[ $dir/results.json -ot $model ]] && echo "reproduce2d: $dir is older than $model; not re-run (a test look is made once: delete $dir to make another)" >&2
    return 0
  fi
  $bin eval --config "$cfg" --split test --out "$dir" \
    --set "policies=[$heuristics,random,greedy,hallucinating_oracle,oracle,explore:$model,explore:$model2]" "$@"
}

for ds in periphery_blocks parallel_lines poisson_disks block_world; do
  cfg=configs/paper2d_$ds.yaml
  dir=$out/$ds
  train "$cfg" "$dir/train"
  train "$cfg" "$dir/train_algorithm1" "${algorithm1[@]}"
  models=("$dir/train/model.bin" "$dir/train_algorithm1/model.bin")
  evaluate "$cfg" "$dir/test_10x10" "${models[@]}"
  evaluate "$cfg" "$dir/test_1x100" "${models[@]}" --set eval.worlds=1 --set eval.node_sets=100
done

dir=$out/real_maps
train configs/real2d_blocks_train.yaml "$dir/train"
train configs/real2d_blocks_train.yaml "$dir/train_algorithm1" "${algorithm1[@]}"
models=("$dir/train/model.bin" "$dir/train_algorithm1/model.bin")
if [[ -d ../shared/data/maps2d ]]; then
  evaluate configs/real2d_maps.yaml "$dir/test_maps" "${models[@]}" --set hallucinating_oracle.prior=real2d_blocks_train.yaml
else
  echo "reproduce2d: ../shared/data/maps2d is absent; skipping the real-map test" >&2
fi
evaluate configs/real2d_blocks_train.yaml "$dir/test_10x10" "${models[@]}" --set eval.worlds=10 --set eval.node_sets=10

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
