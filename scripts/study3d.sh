#!/usr/bin/env bash
# The 3D study (docs/STUDY3D.md): train ExpLOre on generated office desks with the paper's 3D setting
# (configs/paper3d_office_desk.yaml: T = 10, B = 12 m, |A| = 50, N = 10, 100 training desks) and
# evaluate it against every heuristic, random, greedy and the oracle on unseen desks and on real
# tabletop scans (configs/real3d_scans.yaml); with a TUM fr1/desk download in
# data/rgbd_dataset_freiburg1_desk also on that recording. Interrupted runs resume; finished steps are
# kept. Every evaluation is on the test split. Usage: scripts/study3d.sh [OUT_DIR] (default out/study3d; its training's
# peak memory is in models/README.md, paper3d_office_desk, and docs/PERFORMANCE.md).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/study3d}
bin=${EXPLORE_BIN:-./build/explore}  # EXPLORE_BIN: a fixed copy of the binary, for a study that runs while you build
[[ -x $bin ]] || scripts/build.sh
scripts/fetch-test-data.sh
policies="$($bin policies --kind heuristic --comma),random,greedy,oracle"
dir=$out/office_desk
model=$dir/train/model.bin

if [[ -f $dir/train/config.json ]]; then
  $bin train --resume "$dir/train"
else
  $bin train --config configs/paper3d_office_desk.yaml --out "$dir/train"
fi

evaluate() {  # config out_dir policies [--set ...]: a test look, made once: skipped whenever its report exists
  local cfg=$1 sub=$2 pols=$3
  shift 3
  if [[ -f $sub/report.md ]]; then  # report.md is written last
    [[ $sub/report.md -ot $model ]] && echo "study3d: $sub is older than $model; not re-run (a test look is made once: delete $sub to make another)" >&2
    return 0
  fi
  $bin eval --config "$cfg" --split test --out "$sub" --set "policies=[$pols,explore:$model]" "$@"
}

# The hallucinating oracle's prior is the training distribution: the desks generator (for the scans,
# laid in each scan's grid). A TUM recording cannot host it (its nodes are recorded frames).
evaluate configs/paper3d_office_desk.yaml "$dir/test_desks" "$policies,hallucinating_oracle"
if [[ -f .cache/data/pcl/table_scene_lms400.pcd ]]; then
  evaluate configs/real3d_scans.yaml "$dir/test_scans" "$policies,hallucinating_oracle" \
    --set hallucinating_oracle.prior=paper3d_office_desk.yaml
else
  echo "study3d: the real scans are missing (scripts/fetch-test-data.sh could not fetch them); skipping" >&2
fi
if [[ -d data/rgbd_dataset_freiburg1_desk ]]; then
  evaluate configs/real3d_tum_fr1_desk.yaml "$dir/test_tum" "$policies"
fi

python3 scripts/reproduction_table.py "$out" > "$out/results.md"
mkdir -p docs/study3d
cp "$out/results.md" docs/study3d/results.md
for sub in test_desks test_scans test_tum; do
  [[ -f $dir/$sub/curves.png ]] || continue
  cp "$dir/$sub/curves.png" "docs/study3d/${sub}_curves.png"
  for p in occlusion_aware average_entropy oracle; do
    cp "$dir/$sub/snapshots_$p.png" "docs/study3d/${sub}_snapshots_$p.png"
  done
  snap=$(ls "$dir/$sub"/snapshots_explore_*.png | head -1)
  cp "$snap" "docs/study3d/${sub}_snapshots_explore.png"
done
echo "study3d: wrote $out/results.md and docs/study3d/"
