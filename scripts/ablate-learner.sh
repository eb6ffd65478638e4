#!/usr/bin/env bash
# The learner ablation of docs/LEARNING.md ("What is fitted, and who rolls out"): the real-map preset
# configs/real2d_train.yaml (generated buildings, geodesic travel on the true floor plan, its tuned
# baselines) trained with each variant below, then every model, every heuristic and both frontier
# baselines evaluated together on the preset's dev stream (10 worlds x 4 node sets), so that all
# differences are paired on the same instances. Training validates on its own stream, disjoint from
# dev; the real maps are never used here.
#   scripts/ablate-learner.sh [OUT_DIR=out/ablate-learner]
# Writes OUT_DIR/VARIANT/train (model, training.json), OUT_DIR/dev/results.json and
# docs/learning/learner.md (scripts/ablation_table.py). A finished training is reused; EXPLORE_BIN
# runs a fixed copy of the binary (OUT_DIR/commit records the commit it was built from); THREADS
# (default: all cores) is passed to train and eval.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/ablate-learner}
bin=${EXPLORE_BIN:-./build/explore}
threads=${THREADS:-0}
config=configs/real2d_train.yaml
common=(--threads "$threads")
# Each variant's keys on top of the preset (oracle roll-outs, 8 random actions per state, pairwise).
declare -A variants=(
  [preset]=""
  [squared_error]="train.boost.objective=squared_error"
  [states]="train.subsample=states"
  [iterations_60]="train.iterations=60"
  [learner_rollout]="train.rollout=learner"
)
# Labelling every feasible action (train.query_all_actions: true, the paper presets' learner) is left out
# here: at |A| = 300 it labels each state with up to 300 oracle roll-outs instead of 8, too slow a run.
order=(preset squared_error states iterations_60 learner_rollout)
mkdir -p "$out"
# The commit the binary was built from (explore --version names it), written when the study starts.
[[ -f $out/commit ]] || "$bin" --version | sed -n 's/.*(commit \(.*\))$/\1/p' > "$out/commit"
policies="$($bin policies --kind heuristic --comma),frontier_nearest,frontier_cost,random"
for v in "${order[@]}"; do
  if [[ ! -f $out/$v/train/training.json ]] || ! python3 - "$out/$v/train/training.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
sys.exit(0 if j["iterations_done"] == j["iterations_planned"] else 1)
PY
  then
    sets=()
    for kv in ${variants[$v]}; do sets+=(--set "$kv"); done
    echo "ablate-learner: training $v ${variants[$v]}"
    if [[ -f $out/$v/train/training.json ]]; then  # an interrupted run continues where it stopped
      "$bin" train --resume "$out/$v/train" --threads "$threads"
    else
      "$bin" train --config $config --out "$out/$v/train" "${common[@]}" "${sets[@]}"
    fi
  fi
  policies="$policies,explore:$out/$v/train/model.bin"
done
# The models that a 3-iteration selection window would return (train.selection_window: 3), chosen from
# each run's own validation record: the same runs, another choice among their iterations.
for v in preset learner_rollout; do
  k=$(python3 - "$out/$v/train/training.json" <<'PY'
import json, sys
it = [r["validation"]["mean"] for r in json.load(open(sys.argv[1]))["iterations"]]
score = [sum(it[max(0, k - 2):k + 1]) / len(it[max(0, k - 2):k + 1]) for k in range(len(it))]
print(f"{max(range(len(it)), key=lambda k: (score[k], -k)) + 1:03d}")
PY
)
  mkdir -p "$out/${v}_window3/train"
  cp "$out/$v/train/models/iter_$k.model" "$out/${v}_window3/train/model.bin"
  policies="$policies,explore:$out/${v}_window3/train/model.bin"
done
"$bin" eval --config $config --out "$out/dev" "${common[@]}" --set eval.worlds=10 --set "policies=[$policies]"
mkdir -p docs/learning
python3 scripts/ablation_table.py --kind learner "$out" "${order[@]}" preset_window3 learner_rollout_window3 > docs/learning/learner.md
echo "ablate-learner: wrote docs/learning/learner.md"
