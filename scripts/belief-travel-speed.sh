#!/usr/bin/env bash
# A/B of whole evaluations with travel planned on the belief against travel planned on the truth (issue
# 30's speed target: a belief-travel evaluation at most 2x the truth-travel one on the same instances),
# for two or more builds of `explore`, alternated for ROUNDS rounds in one sitting so that the VM's drift
# (up to 1.5x between runs) falls on every binary alike. One evaluation: one shared SLAM map (MAP,
# default intel), NODE_SETS (default 5) dev node sets, the problem of configs/real2d_maps.yaml with
# geodesic travel, the shipped real-map model, every heuristic, both frontier baselines and random, 2
# threads. It also checks that truth travel gives the same results.json from every binary.
#   scripts/belief-travel-speed.sh ROUNDS LABEL=BINARY LABEL=BINARY [...]
# Writes OUT (default out/belief-travel-speed)/records.jsonl (one line per evaluation: binary, travel,
# round, wall seconds) and docs/perf/belief_travel_speed.md (studies/tables/belief_travel_speed_table.py).
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ $# -lt 3 || ${1:-} == -h || ${1:-} == --help ]]; then
  sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//'
  [[ $# -ge 3 ]] && exit 0 || exit 2
fi
rounds=$1
shift
[[ $rounds =~ ^[1-9][0-9]*$ ]] || { echo "belief-travel-speed: ROUNDS must be a positive integer, not '$rounds'" >&2; exit 2; }
out=${OUT:-out/belief-travel-speed}
map=${MAP:-intel}
maps=../shared/data/maps2d
[[ -f $maps/$map.pgm ]] || { echo "belief-travel-speed: $maps/$map.pgm is absent (the shared real maps)" >&2; exit 1; }
labels=() bins=()
for arg in "$@"; do
  [[ $arg == *=* ]] || { echo "belief-travel-speed: '$arg' is not LABEL=BINARY" >&2; exit 2; }
  labels+=("${arg%%=*}") bins+=("${arg#*=}")
  [[ -x ${arg#*=} ]] || { echo "belief-travel-speed: ${arg#*=} is not an executable file" >&2; exit 2; }
done
policies="$("${bins[0]}" policies --kind heuristic --comma)"  # the registry's heuristics (explore policies)
policies+=",frontier_nearest,frontier_cost,random,explore:models/real2d.bin"
rm -rf "$out"
mkdir -p "$out" docs/perf
for round in $(seq "$rounds"); do
  for k in "${!bins[@]}"; do
    for known in truth belief; do
      dir=$out/${labels[$k]}_${known}_$round
      /usr/bin/time -f %e -o "$out/wall.tmp" "${bins[$k]}" eval --config configs/real2d_maps.yaml --out "$dir" --threads 2 --no-html \
        --set "world.maps=[$maps/$map.pgm]" --set travel.cost=geodesic --set travel.known="$known" \
        --set eval.node_sets="${NODE_SETS:-5}" --set "policies=[$policies]" > /dev/null
      echo "{\"binary\": \"${labels[$k]}\", \"travel\": \"$known\", \"round\": $round, \"wall_s\": $(cat "$out/wall.tmp")}" >> "$out/records.jsonl"
      echo "belief-travel-speed: round $round, ${labels[$k]}, $known: $(tail -1 "$out/records.jsonl")"
    done
  done
done
python3 studies/tables/belief_travel_speed_table.py "$out" "$map" "${NODE_SETS:-5}" "${labels[@]}" > docs/perf/belief_travel_speed.md
echo "belief-travel-speed: wrote docs/perf/belief_travel_speed.md"
