#!/usr/bin/env bash
# Travel planned on the robot's belief against travel planned on the true floor plan, on the three real
# SLAM maps of ../shared/data/maps2d (docs/LEARNING.md, "Travel on the belief"): the shipped real-map
# model, every heuristic and both frontier baselines, dev node sets, the problem of configs/real2d_maps.yaml with geodesic travel,
# once with travel.known: truth and once with travel.known: belief (docs/CONFIG.md, "Travel").
#   scripts/belief-travel.sh [OUT_DIR=out/belief-travel]
# Then the dev split of configs/real2d_train.yaml (generated buildings) with belief travel,
# OUT_DIR/buildings_belief. Writes OUT_DIR/MAP_KNOWN/results.json, docs/learning/belief_travel.md
# (scripts/belief_travel_table.py)
# and docs/learning/belief_travel_intel_explore.png (the first model's). Finished runs are kept. MODEL
# (default models/real2d.bin; several, comma-separated, are evaluated on the same instances, e.g. the
# shipped model beside one trained with travel.known: belief), NODE_SETS (default 10) per map, THREADS
# (default: all cores), EXPLORE_BIN.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/belief-travel}
bin=${EXPLORE_BIN:-./build/explore}
threads=${THREADS:-0}
node_sets=${NODE_SETS:-10}
model=${MODEL:-models/real2d.bin}
maps=../shared/data/maps2d
[[ -f $maps/intel.pgm ]] || { echo "belief-travel: $maps is absent (the shared real maps); nothing to do" >&2; exit 1; }
[[ -x $bin ]] || scripts/build.sh
mkdir -p "$out"
# The commit the binary was built from (explore --version names it), for the table.
[[ -f $out/commit ]] || "$bin" --version | sed -n 's/.*(commit \(.*\))$/\1/p' > "$out/commit"
policies=$($bin policies --kind heuristic --comma)  # the registry's heuristics (explore policies)
policies+=",frontier_nearest,frontier_cost,random,explore:${model//,/,explore:}"
runs=()
for map in intel aces csail; do
  for known in truth belief; do
    runs+=("${map}_$known")
    [[ -f $out/${map}_$known/results.json ]] && continue
    "$bin" eval --config configs/real2d_maps.yaml --out "$out/${map}_$known" --threads "$threads" --no-html \
      --set "world.maps=[$maps/$map.pgm]" --set travel.cost=geodesic --set travel.known="$known" \
      --set eval.node_sets="$node_sets" --set "policies=[$policies]"
  done
done
# The same policies on the dev split of the models' own distribution (configs/real2d_train.yaml's
# generated buildings) with belief travel.
runs+=(buildings_belief)
if [[ ! -f $out/buildings_belief/results.json ]]; then
  "$bin" eval --config configs/real2d_train.yaml --out "$out/buildings_belief" --threads "$threads" --no-html \
    --set travel.known=belief --set "policies=[$policies]"
fi
mkdir -p docs/learning
first=${model%%,*}  # its file name as the report makes it (report.cpp, file_safe)
cp "$out/intel_belief/snapshots_$(printf '%s' "explore:$first" | tr -c 'A-Za-z0-9_-' '_').png" \
  docs/learning/belief_travel_intel_explore.png
python3 scripts/belief_travel_table.py "$out" "$model" "${runs[@]}" > docs/learning/belief_travel.md
echo "belief-travel: wrote docs/learning/belief_travel.md"
