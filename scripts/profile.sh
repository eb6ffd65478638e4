#!/usr/bin/env bash
# End-to-end profile of ExpLOre training (issue 5): where the time goes, by stage.
#   scripts/profile.sh perf 2d|3d       sampled self time of a short paper-scale run (perf record)
#   scripts/profile.sh callgrind 2d|3d  exact instruction counts of a smaller run (valgrind callgrind)
# The paper-scale presets are configs/paper2d_periphery_blocks.yaml and configs/paper3d_office_desk.yaml;
# the runs here keep their world, sensor, T, B and |A| and shorten N (and, under callgrind, the number of
# instances and points) so that they finish in minutes. Prints a Markdown table (studies/tables/profile_table.py);
# the raw profiles stay in .cache/profile/. The tables are not kept; docs/PERFORMANCE.md ("End-to-end
# profile of training") says what they showed.
set -euo pipefail
cd "$(dirname "$0")/.."
tool=${1:?usage: scripts/profile.sh perf|callgrind 2d|3d}
dim=${2:?usage: scripts/profile.sh perf|callgrind 2d|3d}
bin=./build/explore
[[ -x $bin ]] || { echo "profile: $bin not found; run scripts/build.sh first" >&2; exit 1; }
out=.cache/profile/$tool-$dim
rm -rf "$out" && mkdir -p "$out"
case $dim in
  2d) config=configs/paper2d_periphery_blocks.yaml
      if [[ $tool == perf ]]; then sets=(--set train.iterations=6)
      else sets=(--set train.iterations=3 --set train.points_per_iteration=10 --set train.worlds=2
                 --set train.node_sets=2 --set train.validation_worlds=2 --set train.validation_node_sets=2); fi ;;
  3d) config=configs/paper3d_office_desk.yaml
      if [[ $tool == perf ]]; then sets=(--set train.iterations=3)
      else sets=(--set train.iterations=2 --set train.points_per_iteration=5 --set train.worlds=2
                 --set train.node_sets=1 --set train.validation_worlds=1 --set train.validation_node_sets=2); fi ;;
  *) echo "profile: dimension must be 2d or 3d, not '$dim'" >&2; exit 2 ;;
esac
run=("$bin" train --config "$config" --out "$out/run" --threads 1 "${sets[@]}")
echo "profile: ${run[*]}" >&2
case $tool in
  perf)
    command -v perf >/dev/null || { echo "profile: perf not found (Debian package linux-perf)" >&2; exit 1; }
    perf record -F 999 -g -o "$out/perf.data" "${run[@]}" >/dev/null
    perf report -i "$out/perf.data" --stdio --no-children --sort symbol 2>/dev/null | grep -E '^ +[0-9.]+%' > "$out/report.txt" ;;
  callgrind)
    command -v valgrind >/dev/null || { echo "profile: valgrind not found (Debian package valgrind)" >&2; exit 1; }
    valgrind --tool=callgrind --callgrind-out-file="$out/callgrind.out" "${run[@]}" >/dev/null 2>"$out/valgrind.log"
    callgrind_annotate --inclusive=no --threshold=99.9 "$out/callgrind.out" > "$out/report.txt"
    grep -m1 -E "^[ ]*[0-9,]+ .*PROGRAM TOTALS" "$out/report.txt" >&2 || true ;;
  *) echo "profile: tool must be perf or callgrind, not '$tool'" >&2; exit 2 ;;
esac
python3 studies/tables/profile_table.py "$out/report.txt" 12
