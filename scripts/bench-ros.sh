#!/usr/bin/env bash
# ROS: from a new map message to the published goal (docs/PERFORMANCE.md, "ROS: map to goal"): the
# disabled benchmark of tests/ros/ros_test.cpp, with its own roscore, on the 2D paper preset (a 500 x
# 500 map, 300 candidates, average_entropy). Writes docs/perf/ros_map_to_goal.jsonl, one line per run.
# Usage: scripts/bench-ros.sh [RUNS] (default 3). Needs the ROS build (build/explore_ros_tests).
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-3}
mkdir -p docs/perf
out=docs/perf/ros_map_to_goal.jsonl
: >"$out"
for ((i = 0; i < runs; ++i)); do
  build/explore_ros_tests --gtest_filter='*BenchmarkMapToGoal' --gtest_also_run_disabled_tests | grep '"median_ms"' | tee -a "$out"
done
