#!/usr/bin/env bash
# Which labels the real-map learner should imitate, now that the oracle is a ceiling (issue 29): the
# preset configs/real2d_train.yaml with the learner's own roll-outs (train.rollout: learner, ExpLOre-API)
# against the same preset with the oracle's roll-outs (train.rollout: oracle, the paper's ExpLOre, the
# preset's choice since this study), both trained on the
# train stream and compared on the **dev** split only: the generated buildings of the preset and the
# shared SLAM maps with geodesic travel (routes planned on the true floor plan, and on the robot's
# belief), beside every heuristic at the preset's tuned λ.
#   scripts/real2d-label-source.sh [OUT_DIR=out/real2d-label-source]
# Writes OUT_DIR/{learner,oracle}/ (the runs), OUT_DIR/dev_{buildings,maps,maps_belief}/results.json and
# docs/learning/label_source.md (scripts/label_source_table.py). Finished runs are kept. THREADS
# (default: all cores), EXPLORE_BIN. Without ../shared/data/maps2d the maps row is left out.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/real2d-label-source}
bin=${EXPLORE_BIN:-./build/explore}
threads=${THREADS:-0}
[[ -x $bin ]] || scripts/build.sh
for source in learner oracle; do
  dir=$out/$source
  if [[ -f $dir/config.json ]]; then
    "$bin" train --resume "$dir" --threads "$threads"
  else
    "$bin" train --config configs/real2d_train.yaml --out "$dir" --threads "$threads" --set train.rollout="$source"
  fi
done
heuristics=$($bin policies --kind heuristic --comma)  # the registry's (explore policies)
policies="$heuristics,random,oracle,explore:$out/learner/model.bin,explore:$out/oracle/model.bin"
runs=(dev_buildings)
[[ -f $out/dev_buildings/results.json ]] ||
  "$bin" eval --config configs/real2d_train.yaml --out "$out/dev_buildings" --threads "$threads" --no-html --set "policies=[$policies]"
if [[ -f ../shared/data/maps2d/intel.pgm ]]; then
  runs+=(dev_maps)
  [[ -f $out/dev_maps/results.json ]] ||
    "$bin" eval --config configs/real2d_maps.yaml --out "$out/dev_maps" --threads "$threads" --no-html \
      --set travel.cost=geodesic --set travel.known=truth --set "policies=[$policies]"
  # And as a robot drives there: routes planned on its own belief (travel.known: belief).
  runs+=(dev_maps_belief)
  [[ -f $out/dev_maps_belief/results.json ]] ||
    "$bin" eval --config configs/real2d_maps.yaml --out "$out/dev_maps_belief" --threads "$threads" --no-html \
      --set travel.cost=geodesic --set travel.known=belief --set "policies=[$policies]"
else
  echo "real2d-label-source: ../shared/data/maps2d is absent: the maps row is left out" >&2
fi
mkdir -p docs/learning
python3 scripts/label_source_table.py "$out" "${runs[@]}" > docs/learning/label_source.md
echo "real2d-label-source: wrote docs/learning/label_source.md"
