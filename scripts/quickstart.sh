#!/usr/bin/env bash
# The README's main job: install what is missing, build, and evaluate every policy on a small default
# experiment (configs/quickstart.yaml), writing results.json, pictures and report.md to out/quickstart.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
./build/explore eval --config configs/quickstart.yaml --out out/quickstart
echo "quickstart: open out/quickstart/report.md"
