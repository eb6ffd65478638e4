about: >
  The Python Env's overhead over the C++ episode step (docs/PERFORMANCE.md, "The Python Env"), on the 2D
  paper preset (block_world, 500 x 500, |A| = 300, T = 30), with and without the feature matrix: one
  summary line per variant into docs/perf/python_env.jsonl, then the table of docs/PERFORMANCE.md.
  Needs the build's Python module (build/python). Timings: made again every time; run on an idle machine.
out: out/bench-python-env
vars:
  instances: 6
  repeats: 7
runs:
  - name: "features_{features}"
    for: {features: [1, 0]}
    command:
      argv: [/usr/bin/python3, bench/python/env_overhead.py, configs/paper2d_block_world.yaml, --instances, "{instances}",
             --repeats, "{repeats}", --features, "{features}"]
      env: {PYTHONPATH: build/python}
      stdout: {to: docs/perf/python_env.jsonl, last: true}   # its summary line
tables:
  - script: scripts/bench_table.py
    args: [--update, docs/PERFORMANCE.md]
