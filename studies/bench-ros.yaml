about: >
  ROS: from a new map message to the published goal (docs/PERFORMANCE.md, "ROS: map to goal"): the
  disabled benchmark of tests/ros/ros_test.cpp, with its own roscore, on the 2D paper preset (a 500 x 500
  map, 300 candidates, average_entropy), `runs` times: one line per run into
  docs/perf/ros_map_to_goal.jsonl, then the table of docs/PERFORMANCE.md. Needs the ROS build
  (build/explore_ros_tests). Timings: made again every time; run on an idle machine.
out: out/bench-ros
vars:
  runs: "1 2 3"
runs:
  - name: "run_{run}"
    for: {run: "{runs}"}
    needs: build/explore_ros_tests
    command:
      argv: [build/explore_ros_tests, --gtest_filter=*BenchmarkMapToGoal, --gtest_also_run_disabled_tests]
      stdout: {to: docs/perf/ros_map_to_goal.jsonl, lines: '"median_ms"'}   # its result line
tables:
  - script: scripts/bench_table.py
    args: [--update, docs/PERFORMANCE.md]
