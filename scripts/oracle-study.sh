#!/usr/bin/env bash
# The clairvoyant oracle's studies (docs/ORACLE.md), all on dev:
#   1. the gap to the exact optimum: `explore oracle-gap` on 200 small instances (|A| = 30, T = 6) of
#      each paper 2D generator, with the preset's budget and with B = 400 (where the budget binds), and
#      of the three shared SLAM maps (|A| = 30, T = 6, geodesic travel);
#   2. the planner sweep: the `oracle` policy with each planner variant on every preset (what chose
#      oracle.exponents and oracle.local_search);
#   3. the ceiling: the oracle with the default planner against every other policy on every preset
#      (the default policies, oracle_open_loop and the preset's shipped model where there is one),
#      the shared maps also with travel planned on the robot's belief (travel.known: belief).
#   scripts/oracle-study.sh [OUT_DIR=out/oracle-study]   (STEPS: default "1 2 3"; e.g. STEPS=3 redoes the
#   ceiling alone after a retraining: delete OUT_DIR/ceiling first)
# Writes OUT_DIR/..., then docs/oracle/gap.md, docs/oracle/planner_sweep.md and docs/oracle/ceiling.md
# (scripts/oracle_table.py). Finished runs are kept (delete OUT_DIR to redo). THREADS (default: all
# cores), EXPLORE_BIN. Without ../shared/data/maps2d the map rows are left out, with a message.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/oracle-study}
bin=${EXPLORE_BIN:-./build/explore}
threads=${THREADS:-0}
maps=../shared/data/maps2d
[[ -x $bin ]] || scripts/build.sh
mkdir -p "$out"
git rev-parse --short=12 HEAD > "$out/commit" 2>/dev/null || echo unknown > "$out/commit"
if [[ -n $(git status --porcelain -- src 2>/dev/null) ]]; then echo "$(cat "$out/commit") with uncommitted src changes" > "$out/commit"; fi
have_maps=1
[[ -f $maps/intel.pgm ]] || { have_maps=0; echo "oracle-study: $maps is absent (the shared real maps): map rows left out" >&2; }

# name|config|--set overrides (space separated)|models (comma-separated) or -
presets=(
  "paper2d_parallel_lines|configs/paper2d_parallel_lines.yaml||models/paper2d_parallel_lines.bin"
  "paper2d_periphery_blocks|configs/paper2d_periphery_blocks.yaml||models/paper2d_periphery_blocks.bin"
  "paper2d_poisson_disks|configs/paper2d_poisson_disks.yaml||models/paper2d_poisson_disks.bin"
  "paper2d_block_world|configs/paper2d_block_world.yaml||models/paper2d_block_world.bin"
  "real2d_train|configs/real2d_train.yaml||models/real2d.bin,models/real2d_learner_rollouts.bin"
  "paper3d_office_desk|configs/paper3d_office_desk.yaml||models/paper3d_office_desk.bin"
  "room3d_office|configs/room3d_office.yaml||-"
  "room3d_construction_site|configs/room3d_construction_site.yaml||-"
)
if [[ $have_maps == 1 ]]; then
  presets+=("real2d_maps_geodesic|configs/real2d_maps.yaml|travel.cost=geodesic travel.known=truth|models/real2d.bin,models/real2d_learner_rollouts.bin"
            "real2d_maps_belief|configs/real2d_maps.yaml|travel.cost=geodesic travel.known=belief|models/real2d.bin,models/real2d_learner_rollouts.bin")
fi

sets_of() {  # the --set arguments of a space-separated override list
  local s
  for s in $1; do printf -- '--set\n%s\n' "$s"; done
}

steps=" ${STEPS:-1 2 3} "
# 1. The gap to the exact optimum.
gap() {  # name config extra-overrides...
  local name=$1 config=$2
  shift 2
  [[ -f $out/gap/$name/oracle_gap.json ]] && return
  "$bin" oracle-gap --config "$config" --out "$out/gap/$name" --threads "$threads" \
    --set nodes=30 --set horizon=6 --set "eval.snapshot_steps=[6]" "$@"
}
for g in parallel_lines periphery_blocks poisson_disks block_world; do
  [[ $steps == *" 1 "* ]] || break
  gap "${g}_B2500" "configs/paper2d_$g.yaml" --set eval.worlds=20 --set eval.node_sets=10
  gap "${g}_B400" "configs/paper2d_$g.yaml" --set eval.worlds=20 --set eval.node_sets=10 --set budget=400
done
if [[ $have_maps == 1 && $steps == *" 1 "* ]]; then
  gap real2d_maps_geodesic configs/real2d_maps.yaml --set travel.cost=geodesic --set travel.known=truth \
    --set eval.node_sets=67
fi

# 2. The planner sweep: name|oracle.exponents|oracle.local_search
variants=("gcb|[1]|none" "family|[1,0.5,0]|none" "family_best|[1,0.5,0]|best" "family_each|[1,0.5,0]|each"
          "pair_best|[1,0]|best")
for p in "${presets[@]}"; do
  [[ $steps == *" 2 "* ]] || break
  IFS='|' read -r name config extra model <<<"$p"
  mapfile -t extra_sets < <(sets_of "$extra")
  for v in "${variants[@]}"; do
    IFS='|' read -r vname exps ls <<<"$v"
    dir=$out/sweep/$name/$vname
    [[ -f $dir/results.json ]] && continue
    "$bin" eval --config "$config" --out "$dir" --threads "$threads" --no-html "${extra_sets[@]}" \
      --set "policies=[greedy,oracle,oracle_open_loop]" --set "oracle.exponents=$exps" --set "oracle.local_search=$ls"
  done
done

# 3. The ceiling, with the default planner.
for p in "${presets[@]}"; do
  [[ $steps == *" 3 "* ]] || break
  IFS='|' read -r name config extra model <<<"$p"
  mapfile -t extra_sets < <(sets_of "$extra")
  dir=$out/ceiling/$name
  [[ -f $dir/results.json ]] && continue
  policies=$($bin policies --kind heuristic --comma)  # the registry's heuristics (explore policies)
  policies+=",frontier_nearest,frontier_cost,random,greedy,oracle,oracle_open_loop"
  [[ $model != - ]] && policies+=",explore:${model//,/,explore:}"
  "$bin" eval --config "$config" --out "$dir" --threads "$threads" --no-html "${extra_sets[@]}" --set "policies=[$policies]"
done

[[ $steps == *" 1 "* ]] && python3 scripts/oracle_table.py gap "$out/gap" > docs/oracle/gap.md
[[ $steps == *" 2 "* ]] && python3 scripts/oracle_table.py sweep "$out/sweep" > docs/oracle/planner_sweep.md
[[ $steps == *" 3 "* ]] && python3 scripts/oracle_table.py ceiling "$out/ceiling" > docs/oracle/ceiling.md
echo "oracle-study: wrote the tables of steps${steps% } in docs/oracle/"
