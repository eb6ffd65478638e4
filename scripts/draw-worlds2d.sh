#!/usr/bin/env bash
# Draws the pictures of docs/CONFIG.md ("floor_plan"): four generated floor plans at their default
# 45 m x 45 m, 0.05 m grid, the same with SLAM-map artefacts, and the three shared SLAM maps (../shared/data/maps2d), at one scale each.
#   scripts/draw-worlds2d.sh [OUT_DIR=docs/worlds2d]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-docs/worlds2d}
mkdir -p "$out"
./build/explore world draw --set world.generator=floor_plan --count 4 --out "$out/floor_plans.png"
# The same four plans with the SLAM-map artefacts switched on (docs/CONFIG.md, "floor_plan").
./build/explore world draw --set world.generator=floor_plan --count 4 --set world.floor_plan.wall_gap_probability=0.2 \
  --set world.floor_plan.wall_roughness_probability=0.1 --set world.floor_plan.door_streaks_max=8 \
  --set world.floor_plan.window_probability=0.3 --out "$out/floor_plans_slam.png"
if [[ -f ../shared/data/maps2d/intel.pgm ]]; then
  ./build/explore world draw --config configs/real2d_maps.yaml --out "$out/shared_maps.png"
else
  echo "draw-worlds2d: ../shared/data/maps2d is absent; the shared maps are not drawn" >&2
fi
