#!/usr/bin/env bash
# ctest Web.ReportInChromium: explore eval --episodes on a small 2D and a small 3D run, then the page of
# each opened in headless Chromium (web/test/e2e.mjs): no console error, the table equals results.json,
# the slider shows k path segments, a covered cell has the covered colour, the 3D canvas is drawn, and
# truncated or doctored data files give a visible error. Exit 77 (ctest: skipped) without Chromium.
# Usage: tests/web/report_in_chromium.sh EXPLORE_BINARY [SCREENSHOT_DIR]
set -euo pipefail
explore=$1
shots=${2:-}
root="$(cd "$(dirname "$0")/../.." && pwd)"
if [[ ! -x /usr/bin/chromium ]]; then
  echo "SKIPPED: /usr/bin/chromium is not installed (scripts/install-deps.sh installs Debian's chromium)"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# 2D: the paper's periphery_blocks setting (500 x 500 cells, |A| = 300, T = 30) on two instances.
"$explore" eval --config "$root/configs/paper2d_periphery_blocks.yaml" --out "$work/2d" --episodes --threads 2 \
  --set eval.worlds=1 --set eval.node_sets=2 --set "policies=[average_entropy,unobserved_voxel,random,oracle]" >"$work/2d.log"
grep -q "report.html" "$work/2d.log" || { cat "$work/2d.log"; echo "FAIL: explore eval wrote no report.html"; exit 1; }
grep "largest episode file" "$work/2d.log"
# 3D: one office desk, fewer views and steps than the paper's preset.
"$explore" eval --config "$root/configs/paper3d_office_desk.yaml" --out "$work/3d" --episodes --threads 2 \
  --set eval.worlds=1 --set eval.node_sets=1 --set nodes=25 --set horizon=5 --set "eval.snapshot_steps=[5]" \
  --set "policies=[average_entropy,random]" >"$work/3d.log"

args2d=() args3d=()
if [[ -n $shots ]]; then
  args2d=(--screenshot-2d "$shots/report_2d.png")
  args3d=(--screenshot-3d "$shots/report_3d.png")
fi
node "$root/web/test/e2e.mjs" "$work/2d" "${args2d[@]}"
node "$root/web/test/e2e.mjs" "$work/3d" "${args3d[@]}"
