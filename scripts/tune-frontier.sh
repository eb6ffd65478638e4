#!/usr/bin/env bash
# Tunes frontier_cost (ROS explore_lite's cost potential·d·r − gain·n·r, docs/CONFIG.md "Frontier
# exploration") per preset on the dev split, as the heuristics' λ are tuned (scripts/tune-lambda.sh):
# frontier_cost at every frontier.gain_scale of the grid with each frontier.goal, potential_scale at its
# default (only the ratio of the scales matters), and the pair of highest mean final reward is chosen.
# frontier.min_size stays at explore_lite's 0.75 m: it is shared with frontier_nearest, which has no other
# parameter, and a robot's frontier search is run with it.
#   scripts/tune-frontier.sh [OUT_DIR=out/tune-frontier] [PRESET...]
# PRESET: a name of configs/ without .yaml (default: the four paper 2D presets, real2d_train and the
# three 3D presets). GRID (default "0.1 0.3 1 3 10 30"), THREADS (default: all cores), EXPLORE_BIN.
# Writes OUT_DIR/PRESET/gain_G_goal_X/results.json, docs/baselines/frontier_PRESET.md
# (scripts/frontier_table.py) and the `frontier:` block at the end of configs/PRESET.yaml (real2d_train's
# also into configs/real2d_maps.yaml). Finished runs are kept.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/tune-frontier}
shift || true
presets=("$@")
((${#presets[@]})) || presets=(paper2d_parallel_lines paper2d_periphery_blocks paper2d_poisson_disks paper2d_block_world
                               real2d_train paper3d_office_desk room3d_office room3d_construction_site)
grid=${GRID:-"0.1 0.3 1 3 10 30"}
bin=${EXPLORE_BIN:-./build/explore}
threads=${THREADS:-0}
[[ -x $bin ]] || scripts/build.sh
mkdir -p docs/baselines
for preset in "${presets[@]}"; do
  config=configs/$preset.yaml
  [[ -f $config ]] || { echo "tune-frontier: $config does not exist" >&2; exit 2; }
  runs=()
  for g in $grid; do
    for goal in centroid closest; do
      dir=$out/$preset/gain_${g}_goal_$goal
      runs+=("$dir")
      [[ -f $dir/results.json ]] && continue
      "$bin" eval --config "$config" --out "$dir" --threads "$threads" --no-html \
        --set "policies=[frontier_cost]" --set frontier.gain_scale="$g" --set frontier.goal="$goal"
    done
  done
  python3 scripts/frontier_table.py "$preset" "$config" "${runs[@]}" > "docs/baselines/frontier_$preset.md"
  # As with λ, the real maps take the choice of the buildings the real-map model was trained on.
  targets=$config
  [[ $preset == real2d_train ]] && targets+=",configs/real2d_maps.yaml"
  python3 scripts/frontier_table.py --write "$targets" "$preset" "$config" "${runs[@]}"
  echo "tune-frontier: wrote docs/baselines/frontier_$preset.md and the frontier: block of $targets"
done
