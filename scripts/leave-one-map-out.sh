#!/usr/bin/env bash
# Leave-one-map-out on the three real SLAM maps of ../shared/data/maps2d (docs/LEARNING.md, "Real maps
# it has never seen"): ExpLOre is trained once, on generated buildings only (configs/real2d_train.yaml;
# no real map is in its training set, so every fold holds out its map, and the other two maps as well),
# then each map is one fold: the model and every heuristic on that map's **test** node sets
# (eval.node_sets per map, geodesic travel, the problem of configs/real2d_maps.yaml), paired per instance.
#   scripts/leave-one-map-out.sh [OUT_DIR=out/leave-one-map-out]
# Then the same three folds at 0.1 m per cell as map_server maps (OUT_DIR/MAP_0.1m), with travel planned
# on the robot's belief (OUT_DIR/MAP_belief), and the dev split of configs/real2d_train.yaml itself
# (generated buildings), OUT_DIR/dev_buildings.
# Writes OUT_DIR/train (unless MODEL names the models to use instead, comma-separated, all evaluated on
# the same instances of each fold: e.g. MODEL=models/real2d.bin,models/real2d_learner_rollouts.bin),
# OUT_DIR/FOLD/results.json and
# docs/learning/leave_one_map_out.md (scripts/lomo_table.py). Finished steps are kept. EXPLORE_BIN runs a
# fixed copy of the binary; NODE_SETS (default 30) sets the node sets per map; THREADS (default: all
# cores) is passed to train and eval.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/leave-one-map-out}
bin=${EXPLORE_BIN:-./build/explore}
threads=${THREADS:-0}
node_sets=${NODE_SETS:-30}
maps=../shared/data/maps2d
[[ -f $maps/intel.pgm ]] || { echo "leave-one-map-out: $maps is absent (the shared real maps); nothing to do" >&2; exit 1; }
[[ -x $bin ]] || scripts/build.sh
mkdir -p "$out"
# The commit the binary was built from (explore --version names it), for the dev run's line in the
# table (a test look records its own).
[[ -f $out/commit ]] || "$bin" --version | sed -n 's/.*(commit \(.*\))$/\1/p' > "$out/commit"
model=${MODEL:-}
if [[ -z $model ]]; then
  model=$out/train/model.bin
  if [[ -f $out/train/training.json && ! -f $out/train/dataset.bin ]]; then
    "$bin" train --resume "$out/train" --threads "$threads"
  elif [[ ! -f $out/train/dataset.bin ]]; then
    "$bin" train --config configs/real2d_train.yaml --out "$out/train" --threads "$threads"
  fi
fi
policies=$($bin policies --kind heuristic --comma)  # the registry's heuristics (explore policies)
policies+=",frontier_nearest,frontier_cost,random,explore:${model//,/,explore:}"
folds=()
for map in intel aces csail; do
  folds+=("$map")
  [[ -f $out/$map/results.json ]] && continue
  "$bin" eval --split test --config configs/real2d_maps.yaml --out "$out/$map" --threads "$threads" --no-html \
    --set "world.maps=[$maps/$map.pgm]" --set travel.cost=geodesic --set travel.known=truth --set eval.node_sets="$node_sets" \
    --set "policies=[$policies]"
done
# The same folds at 0.1 m per cell, as ROS map_server maps (YAML + PGM, unknown areas marked): each map
# coarsened 2 x 2 by scripts/coarsen_map.py (a cell is occupied if any of its four is), a resolution the
# real maps here do not have.
mkdir -p "$out/maps_0.1"
for map in intel aces csail; do
  folds+=("${map}_0.1m")
  [[ -f $out/${map}_0.1m/results.json ]] && continue
  python3 scripts/coarsen_map.py "$maps/$map.pgm" 0.05 2 "$out/maps_0.1/$map.yaml"
  "$bin" eval --split test --config configs/real2d_maps.yaml --out "$out/${map}_0.1m" --threads "$threads" --no-html \
    --set "world.maps=[$out/maps_0.1/$map.yaml]" --set travel.cost=geodesic --set travel.known=truth --set eval.node_sets="$node_sets" \
    --set "policies=[$policies]"
done
# The same three folds with travel planned on the robot's belief (travel.known: belief: occupied cells
# blocked, free and unknown ones open, replanning at each contact with a wall not seen yet), the setting
# a robot in a building it does not know is in.
for map in intel aces csail; do
  folds+=("${map}_belief")
  [[ -f $out/${map}_belief/results.json ]] && continue
  "$bin" eval --split test --config configs/real2d_maps.yaml --out "$out/${map}_belief" --threads "$threads" --no-html \
    --set "world.maps=[$maps/$map.pgm]" --set travel.cost=geodesic --set travel.known=belief \
    --set eval.node_sets="$node_sets" --set "policies=[$policies]"
done
# The same model and heuristics on the dev stream of its own training distribution (generated
# buildings at 0.05-0.1 m): where the preset's choices were checked, for comparison with the maps.
if [[ ! -f $out/dev_buildings/results.json ]]; then
  "$bin" eval --config configs/real2d_train.yaml --out "$out/dev_buildings" --threads "$threads" --no-html \
    --set "policies=[$policies]"
fi
mkdir -p docs/learning
# Pictures: the first test instance of the first fold, ExpLOre and that fold's best heuristic, with the
# paths as the robot drives them (geodesic routes through corridors and doors).
best=$(python3 - "$out/${folds[0]}/results.json" <<'PY'
import json, sys
pol = json.load(open(sys.argv[1]))["policies"]
print(max((p for p in pol if not p.startswith("explore:") and p != "random"), key=lambda p: pol[p]["final"]["mean"]))
PY
)
first=${model%%,*}  # the first model's pictures; the file name as the report makes it (report.cpp, file_safe)
cp "$out/${folds[0]}/snapshots_$(printf '%s' "explore:$first" | tr -c 'A-Za-z0-9_-' '_').png" \
  "docs/learning/lomo_${folds[0]}_explore.png"
cp "$out/${folds[0]}/snapshots_$best.png" "docs/learning/lomo_${folds[0]}_best_heuristic.png"
# With belief travel: the model beside frontier_cost (ROS explore_lite's rule), the routes as driven.
cp "$out/intel_belief/snapshots_$(printf '%s' "explore:$first" | tr -c 'A-Za-z0-9_-' '_').png" \
  docs/learning/lomo_intel_belief_explore.png
cp "$out/intel_belief/snapshots_frontier_cost.png" docs/learning/lomo_intel_belief_frontier_cost.png
python3 scripts/lomo_table.py "$out" "$model" "${folds[@]}" > docs/learning/leave_one_map_out.md
echo "leave-one-map-out: wrote docs/learning/leave_one_map_out.md"
