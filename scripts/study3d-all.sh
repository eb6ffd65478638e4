#!/usr/bin/env bash
# Everything docs/STUDY3D.md cites, in one command: the paper's desks and the real scans
# (scripts/study3d.sh -> docs/study3d/results.md), whether the room presets tell policies apart on the
# dev split (scripts/study.py studies/presets3d.yaml -> docs/study3d/presets.md; the sweep that chose T and B,
# scripts/presets3d_sweep.sh -> docs/study3d/presets_sweep.md) and the study on those presets
# (scripts/study3d_rooms.sh -> docs/study3d/rooms.md and the side-by-side snapshots). Each step keeps
# what it finished, so an interrupted run continues where it stopped.
#   scripts/study3d-all.sh   (OUT=out: the steps write OUT/study3d, OUT/presets3d, OUT/presets3d_sweep,
#                             OUT/study3d_rooms; about 2 hours on 2 cores from nothing)
# EXPLORE_BIN, as in each step, runs a fixed copy of the binary.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${OUT:-out}
scripts/study3d.sh "$out/study3d"
scripts/presets3d_sweep.sh "$out/presets3d_sweep"
scripts/study.py studies/presets3d.yaml --out "$out/presets3d"
scripts/study3d_rooms.sh "$out/study3d_rooms"
echo "study3d-all: docs/study3d/{results,presets_sweep,presets,rooms}.md are up to date"
