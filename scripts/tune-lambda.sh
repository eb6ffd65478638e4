#!/usr/bin/env bash
# Tunes each heuristic's λ (the distance weight of IG(v)/ΣIG − λ·d(v)/Σd) per preset on the dev split,
# as carefully as the learner is chosen (docs/CONFIG.md, "Heuristics"): every heuristic of the default
# policies is evaluated at every λ of the grid on the preset's dev instances, and the λ of highest mean
# final reward is chosen for each (ties: the smaller λ).
#   scripts/tune-lambda.sh [OUT_DIR=out/tune-lambda] [PRESET...]
# PRESET: a name of configs/ without .yaml (default: the four paper 2D presets, real2d_train and the
# three 3D presets). GRID (default "0 0.03 0.1 0.3 1 3 10"), THREADS (default: all cores), EXPLORE_BIN.
# Writes OUT_DIR/PRESET/lambda_L/results.json, docs/baselines/lambda_PRESET.md (scripts/lambda_table.py)
# and the `lambdas:` block at the end of configs/PRESET.yaml (real2d_train's also into
# configs/real2d_maps.yaml). Finished runs are kept.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/tune-lambda}
shift || true
presets=("$@")
((${#presets[@]})) || presets=(paper2d_parallel_lines paper2d_periphery_blocks paper2d_poisson_disks paper2d_block_world
                               real2d_train paper3d_office_desk room3d_office room3d_construction_site)
grid=${GRID:-"0 0.03 0.1 0.3 1 3 10"}
bin=${EXPLORE_BIN:-./build/explore}
threads=${THREADS:-0}
[[ -x $bin ]] || scripts/build.sh
heuristics=$($bin policies --kind heuristic --comma)  # the registry's (explore policies)
mkdir -p docs/baselines
for preset in "${presets[@]}"; do
  config=configs/$preset.yaml
  [[ -f $config ]] || { echo "tune-lambda: $config does not exist" >&2; exit 2; }
  runs=()
  for l in $grid; do
    dir=$out/$preset/lambda_$l
    runs+=("$dir")
    [[ -f $dir/results.json ]] && continue
    # lambdas={} : every heuristic at the grid's λ, whatever the preset has chosen already.
    "$bin" eval --config "$config" --out "$dir" --threads "$threads" --no-html \
      --set "policies=[$heuristics]" --set lambda="$l" --set "lambdas={}"
  done
  python3 scripts/lambda_table.py "$preset" "$config" "${runs[@]}" > "docs/baselines/lambda_$preset.md"
  # The chosen λs go into the preset; the real maps are evaluated with the λs of the buildings the
  # real-map model was trained on (nothing is chosen on the maps themselves).
  targets=$config
  [[ $preset == real2d_train ]] && targets+=",configs/real2d_maps.yaml"
  python3 scripts/lambda_table.py --write "$targets" "$preset" "$config" "${runs[@]}"
  echo "tune-lambda: wrote docs/baselines/lambda_$preset.md and the lambdas: of $targets"
done
