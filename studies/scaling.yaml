about: >
  How evaluation time and memory grow with map size, number of nodes, sensor rays and horizon (2D), and
  with camera rays (3D): one factor at a time around a base setting, three or more sizes each, each
  `explore eval` timed by /usr/bin/time -v. Prints Markdown tables (wall seconds, peak resident memory);
  none is kept, and docs/PERFORMANCE.md ("Scaling with problem size") says what they showed. Timings:
  made again every time, on `threads` threads (default 2).
out: out/scaling
vars:
  threads: 2
  base: "world.generator=block_world world.width=200 world.height=200 nodes=150 sensor.rays=64 horizon=20 budget=1000 eval.worlds=4 eval.node_sets=5 policies=[average_entropy,oracle] eval.snapshot_steps=[1]"
  base3d: "world.generator=office_desk nodes=50 horizon=10 budget=12 eval.worlds=1 eval.node_sets=4 policies=[average_entropy,oracle] eval.snapshot_steps=[1]"
runs:
  - name: "map/{n}"
    for: {m: [{n: 100, b: 500}, {n: 200, b: 1000}, {n: 400, b: 2000}, {n: 800, b: 4000}]}
    fresh: true
    timed: "{out}/map/{n}.time"
    eval: {config: "", threads: "{threads}", html: true, set: "{base} world.width={n} world.height={n} budget={b}"}
  - name: "nodes/{n}"
    for: {n: [75, 150, 300, 600]}
    fresh: true
    timed: "{out}/nodes/{n}.time"
    eval: {config: "", threads: "{threads}", html: true, set: "{base} nodes={n}"}
  - name: "rays/{n}"
    for: {n: [32, 64, 128, 256]}
    fresh: true
    timed: "{out}/rays/{n}.time"
    eval: {config: "", threads: "{threads}", html: true, set: "{base} sensor.rays={n}"}
  - name: "horizon/{n}"
    for: {n: [10, 20, 40]}
    fresh: true
    timed: "{out}/horizon/{n}.time"
    eval: {config: "", threads: "{threads}", html: true, set: "{base} horizon={n} budget=inf"}
  - name: "stride/{n}"
    for: {n: [16, 8, 4]}
    fresh: true
    timed: "{out}/stride/{n}.time"
    eval: {config: "", threads: "{threads}", html: true, set: "{base3d} sensor.camera.stride={n}"}
tables:
  - script: studies/tables/scaling_table.py
    args: ["{out}", "{threads}"]
    to: "-"
