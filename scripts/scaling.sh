#!/usr/bin/env bash
# How evaluation time and memory grow with map size, number of nodes, sensor rays and horizon (2D),
# and with camera rays (3D): one factor at a time around a base setting, three or more sizes each.
# Prints Markdown tables (wall seconds and peak resident memory from /usr/bin/time); none is kept, and
# docs/PERFORMANCE.md ("Scaling with problem size") says what they showed. Usage: scripts/scaling.sh [THREADS] (default 2).
set -euo pipefail
cd "$(dirname "$0")/.."
bin=./build/explore
threads=${1:-2}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
[[ -x /usr/bin/time ]] || { echo "scaling: /usr/bin/time is needed (Debian package time)" >&2; exit 1; }

# Base 2D setting: block_world, 200 x 200 cells of 1 m, |A| = 150, 64 rays x 50 m, T = 20, B = 1000,
# 4 worlds x 5 node sets, a heuristic and the oracle.
base=(--set world.generator=block_world --set world.width=200 --set world.height=200 --set nodes=150
      --set sensor.rays=64 --set horizon=20 --set budget=1000 --set eval.worlds=4 --set eval.node_sets=5
      --set "policies=[average_entropy,oracle]" --set "eval.snapshot_steps=[1]")
base3d=(--set world.generator=office_desk --set nodes=50 --set horizon=10 --set budget=12 --set eval.worlds=1
        --set eval.node_sets=4 --set "policies=[average_entropy,oracle]" --set "eval.snapshot_steps=[1]")

measure() {  # label args...: prints "| label | seconds | MB |"
  local label=$1
  shift
  /usr/bin/time -f "%e %M" -o "$out/time" "$bin" eval --out "$out/run" --threads "$threads" "$@" >/dev/null 2>&1
  read -r secs kb < "$out/time"
  printf '| %s | %.2f | %.0f |\n' "$label" "$secs" "$((kb / 1024))"
}

table() {  # title
  printf '\n**%s** (%s threads)\n\n| size | wall (s) | peak memory (MB) |\n|---|---|---|\n' "$1" "$threads"
}

table "map size (cells per side, 1 m cells; world and budget scale with it)"
for n in 100 200 400 800; do measure "$n x $n" "${base[@]}" --set world.width=$n --set world.height=$n --set budget=$((n * 5)); done
table "nodes |A|"
for n in 75 150 300 600; do measure "$n" "${base[@]}" --set nodes=$n; done
table "laser rays"
for n in 32 64 128 256; do measure "$n" "${base[@]}" --set sensor.rays=$n; done
table "horizon T (budget unbounded so that it binds)"
for n in 10 20 40; do measure "$n" "${base[@]}" --set horizon=$n --set budget=inf; done
table "3D: camera ray stride (office_desk, |A| = 50, T = 10; rays = 4800 at stride 8)"
for s in 16 8 4; do measure "stride $s ($(( (640 / s) * (480 / s) )) rays)" "${base3d[@]}" --set sensor.camera.stride=$s; done
