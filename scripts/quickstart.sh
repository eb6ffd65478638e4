#!/usr/bin/env bash
# The README's main job: install what is missing, build, train ExpLOre on a small default
# (configs/quickstart.yaml) and compare it with the six heuristics, random, greedy and the oracle.
# Writes out/quickstart/train (model, data set, training.json) and out/quickstart/eval (results.json,
# curves.png, snapshots, report.md, report.html with every episode). A second run resumes or reuses the finished training; a run this
# build cannot continue (an older build's) is moved aside to out/quickstart/train.previous.DATE.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
out=out/quickstart
train_fresh() { ./build/explore train --config configs/quickstart.yaml --out $out/train; }
if [[ -f $out/train/config.json ]]; then
  if ! ./build/explore train --resume $out/train; then
    # A run this build cannot continue (made by an older build, see the error above): kept aside.
    old=$out/train.previous.$(date +%Y%m%d-%H%M%S)
    echo "quickstart: moving $out/train to $old and training afresh"
    mv $out/train "$old"
    train_fresh
  fi
else
  train_fresh
fi
heuristics=$(./build/explore policies --kind heuristic --comma)  # the registry's (explore policies)
./build/explore eval --config configs/quickstart.yaml --out $out/eval --episodes --set \
  "policies=[$heuristics,random,greedy,hallucinating_oracle,oracle,explore:$out/train/model.bin]"
echo "quickstart: open $out/eval/report.html in a browser (or read $out/eval/report.md)"
