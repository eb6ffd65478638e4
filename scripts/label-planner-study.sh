#!/usr/bin/env bash
# Which oracle planner the training labels should use (issue 29, items 4 and 5): each preset trained
# twice from the same train stream, once with the labels' oracle as evaluated (train.oracle.local_search:
# best, the family [1, 0] with local search on its best plan) and once without local search (none, which
# meets the training-time target), then both models compared on the **dev** split beside every heuristic
# at the preset's tuned λ. Each training keeps /usr/bin/time -v's record (PRESET/LS.time) and the commit it
# ran at (PRESET/LS.commit), as scripts/train-models.sh does, so that the chosen run can be shipped as is.
#   scripts/label-planner-study.sh [OUT_DIR=out/label-planner] (PRESETS: default block_world poisson_disks)
# Writes OUT_DIR/PRESET/{none,best}/ (the runs), OUT_DIR/PRESET/dev/results.json and
# docs/learning/label_planner.md (scripts/label_planner_table.py). Finished runs are kept. THREADS
# (default: all cores), EXPLORE_BIN.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/label-planner}
bin=${EXPLORE_BIN:-./build/explore}
threads=${THREADS:-0}
read -r -a presets <<< "${PRESETS:-paper2d_block_world paper2d_poisson_disks}"
[[ -x $bin ]] || scripts/build.sh
heuristics=$($bin policies --kind heuristic --comma)  # the registry's (explore policies)
for preset in "${presets[@]}"; do
  config=configs/$preset.yaml
  for ls in none best; do
    dir=$out/$preset/$ls
    [[ -f $out/$preset/$ls.time ]] && continue  # written when the training has finished
    rm -rf "$dir"
    mkdir -p "$out/$preset"
    echo "label-planner-study: $preset, labels with oracle.local_search=$ls"
    c=$(git rev-parse --short=12 HEAD)
    git diff --quiet HEAD -- src configs || c="$c+changes"
    echo "$c" > "$out/$preset/$ls.commit"
    /usr/bin/time -v -o "$out/$preset/$ls.time.tmp" "$bin" train --config "$config" --out "$dir" \
      --threads "$threads" --set train.oracle.local_search="$ls"
    mv "$out/$preset/$ls.time.tmp" "$out/$preset/$ls.time"
  done
  [[ -f $out/$preset/dev/results.json ]] ||
    "$bin" eval --config "$config" --out "$out/$preset/dev" --threads "$threads" --no-html \
      --set "policies=[$heuristics,random,explore:$out/$preset/none/model.bin,explore:$out/$preset/best/model.bin]"
done
mkdir -p docs/learning
python3 scripts/label_planner_table.py "$out" "${presets[@]}" > docs/learning/label_planner.md
echo "label-planner-study: wrote docs/learning/label_planner.md"
