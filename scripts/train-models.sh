#!/usr/bin/env bash
# Trains the pretrained models shipped in models/ from their committed presets, evaluates each once on
# its preset's **test** split (the model, every heuristic and random), and writes models/README.md
# (studies/tables/models_table.py) with each model's config, command, commit and test score, then
# models/subset_scores.json (scripts/models-subset.sh: the score on a few of those test instances,
# which the test suite checks exactly).
#   scripts/train-models.sh [NAME...]   (default: every model below; OUT=out/models holds the runs)
# Finished trainings and evaluations are kept (delete OUT/NAME to redo one); an interrupted training
# resumes. The commit recorded is the HEAD the training ran at, marked "+changes" when the working tree
# differed from it. EXPLORE_BIN runs a fixed copy of the binary; THREADS (default: all cores).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${OUT:-out/models}
bin=${EXPLORE_BIN:-./build/explore}
threads=${THREADS:-0}
[[ -x $bin ]] || scripts/build.sh
source scripts/shipped-models.inc.sh  # shipped_presets: name -> "train config | test config | eval --set | train --set"
order=("${shipped_order[@]}")
names=("$@")
[[ ${#names[@]} -gt 0 ]] || names=("${order[@]}")
heuristics=$($bin policies --kind heuristic --comma)  # the registry's (explore policies)
commit() {
  local c
  c=$(git rev-parse --short=12 HEAD)
  git diff --quiet HEAD -- src configs || c="$c+changes"
  echo "$c"
}
mkdir -p models
for name in "${names[@]}"; do
  [[ -n ${shipped_presets[$name]:-} ]] || { echo "train-models: unknown model '$name' (known: ${order[*]})" >&2; exit 2; }
  IFS='|' read -r train_config test_config eval_set train_set <<< "${shipped_presets[$name]}"
  dir=$out/$name
  train_sets=()
  for s in $train_set; do train_sets+=(--set "$s"); done
  if [[ ! -f $dir/train/dataset.bin ]]; then
    if [[ -f $dir/train/training.json ]]; then
      "$bin" train --resume "$dir/train" --threads "$threads"
    else
      mkdir -p "$dir"
      commit > "$dir/commit"
      echo "explore train --config $train_config${train_sets[*]:+ ${train_sets[*]}}" > "$dir/command"  # for models/README.md
      echo "train-models: $name from $train_config ${train_set}"
      /usr/bin/time -v -o "$dir/time.txt" "$bin" train --config "$train_config" --out "$dir/train" --threads "$threads" \
        "${train_sets[@]}"
    fi
  fi
  cp "$dir/train/model.bin" "models/$name.bin"
  if [[ ! -f $dir/test/results.json ]]; then
    sets=(--set "policies=[$heuristics,random,explore:models/$name.bin]")
    [[ -n $eval_set ]] && sets+=(--set "$eval_set")
    "$bin" eval --split test --config "$test_config" --out "$dir/test" --threads "$threads" --no-html "${sets[@]}"
  fi
done
python3 studies/tables/models_table.py "$out" "${order[@]}" > models/README.md
OUT=$out EXPLORE_BIN=$bin scripts/models-subset.sh  # models/subset_scores.json, which the test suite reproduces
echo "train-models: wrote models/README.md"
