about: >
  The clairvoyant oracle's studies (docs/ORACLE.md), all on dev: 1. the gap to the exact optimum:
  `explore oracle-gap` on 200 small instances (|A| = 30, T = 6) of each paper 2D generator, with the
  preset's budget and with B = 400 (where the budget binds), and of the three shared SLAM maps (|A| = 30,
  T = 6, geodesic travel); 2. the planner sweep: the `oracle` policy with each planner variant on every
  preset (what chose oracle.exponents and oracle.local_search); 3. the ceiling: the oracle with the
  default planner against every other policy on every preset (the default policies, oracle_open_loop
  and the preset's shipped model where there is one), the shared maps also with travel planned on the
  robot's belief. Without ../shared/data/maps2d the map rows are left out, with a message. To redo the
  ceiling alone after a retraining, delete OUT/ceiling.
out: out/oracle-study
vars:
  maps: ../shared/data/maps2d
  real2d_models: ",explore:models/real2d.bin,explore:models/real2d_learner_rollouts.bin"
  ceiling_policies: "{heuristics},frontier_nearest,frontier_cost,random,greedy,oracle,oracle_open_loop"
lists:
  presets: &presets
    - {name: paper2d_parallel_lines, config: configs/paper2d_parallel_lines.yaml, learned: ",explore:models/paper2d_parallel_lines.bin"}
    - {name: paper2d_periphery_blocks, config: configs/paper2d_periphery_blocks.yaml, learned: ",explore:models/paper2d_periphery_blocks.bin"}
    - {name: paper2d_poisson_disks, config: configs/paper2d_poisson_disks.yaml, learned: ",explore:models/paper2d_poisson_disks.bin"}
    - {name: paper2d_block_world, config: configs/paper2d_block_world.yaml, learned: ",explore:models/paper2d_block_world.bin"}
    - {name: real2d_train, config: configs/real2d_train.yaml, learned: "{real2d_models}"}
    - {name: paper3d_office_desk, config: configs/paper3d_office_desk.yaml, learned: ",explore:models/paper3d_office_desk.bin"}
    - {name: room3d_office, config: configs/room3d_office.yaml, learned: ""}
    - {name: room3d_construction_site, config: configs/room3d_construction_site.yaml, learned: ""}
  map_runs: &map_runs   # the shared maps with geodesic travel, planned on the floor plan or on the belief
    - {map_run: real2d_maps_geodesic, known: truth}
    - {map_run: real2d_maps_belief, known: belief}
  variants: &variants
    - {variant: gcb, exponents: "[1]", ls: none}
    - {variant: family, exponents: "[1,0.5,0]", ls: none}
    - {variant: family_best, exponents: "[1,0.5,0]", ls: best}
    - {variant: family_each, exponents: "[1,0.5,0]", ls: each}
    - {variant: pair_best, exponents: "[1,0]", ls: best}
runs:
  # 1. The gap to the exact optimum.
  - name: "gap/{g}_B{b}"
    for: {g: parallel_lines periphery_blocks poisson_disks block_world,
          budget: [{b: 2500, budget: ""}, {b: 400, budget: 400}]}   # 2500: the presets' own budget
    oracle_gap: {config: "configs/paper2d_{g}.yaml",
                 set: {nodes: 30, horizon: 6, eval.snapshot_steps: [6], eval.worlds: 20, eval.node_sets: 10,
                       budget: "{budget}"}}
  - name: gap/real2d_maps_geodesic
    needs: "{maps}/intel.pgm"
    oracle_gap: {config: configs/real2d_maps.yaml,
                 set: {nodes: 30, horizon: 6, eval.snapshot_steps: [6], travel.cost: geodesic, travel.known: truth,
                       eval.node_sets: 67}}
  # 2. The planner sweep.
  - name: "sweep/{name}/{variant}"
    for: {p: *presets, v: *variants}
    eval: {config: "{config}", policies: "greedy,oracle,oracle_open_loop",
           set: {oracle.exponents: "{exponents}", oracle.local_search: "{ls}"}}
  - name: "sweep/{map_run}/{variant}"
    for: {m: *map_runs, v: *variants}
    needs: "{maps}/intel.pgm"
    eval: {config: configs/real2d_maps.yaml, policies: "greedy,oracle,oracle_open_loop",
           set: {travel.cost: geodesic, travel.known: "{known}", oracle.exponents: "{exponents}", oracle.local_search: "{ls}"}}
  # 3. The ceiling, with the default planner.
  - name: "ceiling/{name}"
    for: {p: *presets}
    eval: {config: "{config}", policies: "{ceiling_policies}{learned}"}
  - name: "ceiling/{map_run}"
    for: {m: *map_runs}
    needs: "{maps}/intel.pgm"
    eval: {config: configs/real2d_maps.yaml, policies: "{ceiling_policies}{real2d_models}",
           set: {travel.cost: geodesic, travel.known: "{known}"}}
tables:
  - {script: studies/tables/oracle_table.py, args: [gap, "{out}/gap"], to: docs/oracle/gap.md}
  - {script: studies/tables/oracle_table.py, args: [sweep, "{out}/sweep"], to: docs/oracle/planner_sweep.md}
  - {script: studies/tables/oracle_table.py, args: [ceiling, "{out}/ceiling"], to: docs/oracle/ceiling.md}
