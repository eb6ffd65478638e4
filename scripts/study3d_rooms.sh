#!/usr/bin/env bash
# The 3D study on the presets that tell policies apart (docs/STUDY3D.md): for configs/room3d_office.yaml
# and configs/room3d_construction_site.yaml, train ExpLOre on the preset's train split (N = 10, 100
# worlds) and evaluate it on the test split against every heuristic, random, greedy, the hallucinating
# oracle and the clairvoyant oracle. Writes docs/study3d/rooms.md (scripts/reproduction_table.py) and,
# per preset, the snapshots of the best heuristic and ExpLOre on the same instance side by side.
# Interrupted runs resume; finished steps are kept. Usage: scripts/study3d_rooms.sh [OUT_DIR]
# (default out/study3d_rooms; about 30 minutes per preset on 2 cores).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/study3d_rooms}
bin=${EXPLORE_BIN:-./build/explore}  # EXPLORE_BIN: a fixed copy of the binary, for a study that runs while you build
[[ -x $bin ]] || scripts/build.sh
heuristics=$($bin policies --kind heuristic --comma)  # the registry's (explore policies)
mkdir -p docs/study3d
for preset in ${PRESETS:-room3d_office room3d_construction_site}; do
  dir=$out/$preset
  model=$dir/train/model.bin
  if [[ -f $dir/train/config.json ]]; then
    $bin train --resume "$dir/train"
  else
    $bin train --config "configs/$preset.yaml" --out "$dir/train"
  fi
  if [[ -f $dir/test_rooms/report.md && $dir/test_rooms/report.md -ot $model ]]; then
    echo "study3d_rooms: $dir/test_rooms is older than $model; not re-run (a test look is made once: delete it to make another)" >&2
  fi
  if [[ ! -f $dir/test_rooms/report.md ]]; then  # report.md is written last
    $bin eval --config "configs/$preset.yaml" --split test --out "$dir/test_rooms" --no-html \
      --set "policies=[$heuristics,random,greedy,hallucinating_oracle,oracle,explore:$model]"
  fi
  # The best heuristic's and ExpLOre's snapshots of the same instance, side by side.
  best=$(/usr/bin/python3 -c "import json,sys; p=json.load(open(sys.argv[1]))['policies']; \
print(max(sys.argv[2].split(','), key=lambda h: p[h]['final']['mean']))" "$dir/test_rooms/results.json" "$heuristics")
  /usr/bin/python3 - "$dir/test_rooms/snapshots_$best.png" "$(ls "$dir"/test_rooms/snapshots_explore_*.png | head -1)" \
    "docs/study3d/${preset}_${best}_vs_explore.png" <<'PY'
import sys
import matplotlib.image as mpimg
import numpy as np
a, b = mpimg.imread(sys.argv[1]), mpimg.imread(sys.argv[2])
h = max(a.shape[0], b.shape[0])
pad = lambda im: np.pad(im, ((0, h - im.shape[0]), (0, 0), (0, 0)), constant_values=1.0)
mpimg.imsave(sys.argv[3], np.concatenate([pad(a), np.ones((h, 12, a.shape[2])), pad(b)], axis=1))
PY
  cp "$dir/test_rooms/curves.png" "docs/study3d/${preset}_curves.png"
done
python3 scripts/reproduction_table.py "$out" > docs/study3d/rooms.md
echo "study3d_rooms: wrote docs/study3d/rooms.md and the pictures in docs/study3d/"
