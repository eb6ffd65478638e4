#!/usr/bin/env bash
# Do the 3D presets tell policies apart? (docs/STUDY3D.md, "Presets that tell policies apart"). For each
# preset, on the dev split (where every choice is made): random, the six heuristics, greedy and the
# clairvoyant oracle within the preset's budget B, then random, the best heuristics and the oracle with
# B = inf on the same instances. Also the paper's office desks, for contrast. Writes
# docs/study3d/presets.md (scripts/presets3d_table.py). Finished runs are kept (delete OUT to redo).
# Usage: scripts/presets3d.sh [OUT_DIR] (default out/presets3d; about 10 minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/presets3d}
bin=${EXPLORE_BIN:-./build/explore}
[[ -x $bin ]] || scripts/build.sh
mkdir -p "$out"
# The commit the binary was built from (explore --version names it), for the table (a run older than
# this file is "unrecorded").
[[ -f $out/commit ]] || "$bin" --version | sed -n 's/.*(commit \(.*\))$/\1/p' > "$out/commit"
heuristics=$($bin policies --kind heuristic --comma)  # the registry's (explore policies)
run() {  # preset out_dir policies [--set ...]: skipped when finished (results.json is written last)
  local cfg=$1 dir=$2 pols=$3
  shift 3
  [[ -f $dir/results.json ]] && return 0
  $bin eval --config "configs/$cfg.yaml" --out "$dir" --no-html --set "policies=[$pols]" "$@"
}
for preset in room3d_office room3d_construction_site object3d_ladder paper3d_office_desk; do
  run $preset "$out/$preset/budget" "random,$heuristics,greedy,oracle"
  run $preset "$out/$preset/unbounded" "random,$heuristics,oracle" --set budget=inf
done
mkdir -p docs/study3d
python3 scripts/presets3d_table.py "$out" room3d_office room3d_construction_site object3d_ladder paper3d_office_desk > docs/study3d/presets.md
echo "presets3d: wrote docs/study3d/presets.md"
