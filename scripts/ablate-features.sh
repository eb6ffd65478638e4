#!/usr/bin/env bash
# The feature ablation of docs/LEARNING.md ("Features that look beyond the fan"): the real-map preset
# configs/real2d_train.yaml (generated buildings, geodesic travel on the true floor plan, its tuned
# baselines) trained with each feature set below, then every model, every heuristic and both frontier
# baselines evaluated together on the preset's dev stream (10 worlds x 4 node sets), so that all
# differences are paired on the same instances. Training validates on its own stream, disjoint from
# dev; the real maps are never used here.
#   scripts/ablate-features.sh [OUT_DIR=out/ablate-features]
# Writes OUT_DIR/VARIANT/train (model, training.json), OUT_DIR/dev/results.json and
# docs/learning/features.md (scripts/ablation_table.py). A finished training is reused; EXPLORE_BIN
# runs a fixed copy of the binary (OUT_DIR/commit records the commit it was built from); THREADS
# (default: all cores) is passed to train and eval.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/ablate-features}
bin=${EXPLORE_BIN:-./build/explore}
threads=${THREADS:-0}
config=configs/real2d_train.yaml
common=(--threads "$threads")
legacy="ig_average_entropy,ig_occlusion_aware,ig_unobserved_voxel,ig_rear_side_voxel,ig_rear_side_entropy,ig_proximity_count,distance_rel_max,distance_rel_budget,bearing_cos,bearing_sin,heading_change_cos,heading_change_sin,travelled,remaining_budget,time"
declare -A variants=(
  [legacy16]="$legacy,unknown_visible_abs"
  [resolution_free]="$legacy,unknown_visible_frac"  # the preset's own set
  [nearby]="$legacy,unknown_visible_frac,nearby_gain_share,nearby_count_share"
  [rate]="$legacy,unknown_visible_frac,gain_rate_rel"
  [beyond_fan]="$legacy,unknown_visible_frac,nearby_gain_share,nearby_count_share,gain_rate_rel"
)
order=(resolution_free legacy16 nearby rate beyond_fan)
mkdir -p "$out"
# The commit the binary was built from (explore --version names it), written when the study starts.
[[ -f $out/commit ]] || "$bin" --version | sed -n 's/.*(commit \(.*\))$/\1/p' > "$out/commit"
policies="$($bin policies --kind heuristic --comma),frontier_nearest,frontier_cost,random"
# The preset's own feature set is the learner ablation's `preset` run (the same config and seed, so the
# same model): reused when LEARNER_OUT (default out/ablate-learner) holds it.
learner_out=${LEARNER_OUT:-out/ablate-learner}
if [[ ! -f $out/resolution_free/train/model.bin && -f $learner_out/preset/train/model.bin ]]; then
  mkdir -p "$out/resolution_free" && cp -r "$learner_out/preset/train" "$out/resolution_free/train"
fi
for v in "${order[@]}"; do
  if [[ ! -f $out/$v/train/model.bin ]]; then
    rm -rf "$out/$v/train"
    "$bin" train --config $config --out "$out/$v/train" "${common[@]}" --set "train.features=[${variants[$v]}]"
  fi
  policies="$policies,explore:$out/$v/train/model.bin"
done
"$bin" eval --config $config --out "$out/dev" "${common[@]}" --set eval.worlds=10 --set "policies=[$policies]"
mkdir -p docs/learning
python3 scripts/ablation_table.py "$out" "${order[@]}" > docs/learning/features.md
echo "ablate-features: wrote docs/learning/features.md"
