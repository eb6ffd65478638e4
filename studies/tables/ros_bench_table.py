#!/usr/bin/env python3
"""The table of docs/PERFORMANCE.md, "ROS: map to goal", from docs/perf/ros_map_to_goal.jsonl (written by
studies/bench-ros.yaml). Usage: ros_bench_table.py [JSONL]"""
import json
import sys

path = sys.argv[1] if len(sys.argv) > 1 else "docs/perf/ros_map_to_goal.jsonl"
print("| run | rounds | median (ms) | slowest (ms) | first map (ms) |")
print("|---|---|---|---|---|")
for k, line in enumerate(open(path), 1):
    r = json.loads(line)
    print("| %d | %d | %.1f | %.1f | %.1f |" % (k, r["rounds"], r["median_ms"], r["max_ms"], r["first_ms"]))
