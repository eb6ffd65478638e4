about: >
  Tunes frontier_cost's gain_scale and goal (explore_lite's frontier cost, docs/CONFIG.md, "Frontier
  baselines") per preset on the dev split, like the heuristics' λ: frontier_cost at every gain_scale of
  the grid with each goal (the frontier's centroid, or its cell closest to the robot), the setting of
  highest mean final reward chosen. Writes docs/baselines/frontier_PRESET.md and the `frontier:` block at
  the end of configs/PRESET.yaml; real2d_train's also into configs/real2d_maps.yaml (the real maps take
  the choice of the buildings the real-map model was trained on). Another grid: --var "grid=...".
out: out/tune-frontier
vars:
  grid: "0.1 0.3 1 3 10 30"
lists:
  presets: &presets
    - {preset: paper2d_parallel_lines, targets: configs/paper2d_parallel_lines.yaml}
    - {preset: paper2d_periphery_blocks, targets: configs/paper2d_periphery_blocks.yaml}
    - {preset: paper2d_poisson_disks, targets: configs/paper2d_poisson_disks.yaml}
    - {preset: paper2d_block_world, targets: configs/paper2d_block_world.yaml}
    - {preset: real2d_train, targets: "configs/real2d_train.yaml,configs/real2d_maps.yaml"}
    - {preset: paper3d_office_desk, targets: configs/paper3d_office_desk.yaml}
    - {preset: room3d_office, targets: configs/room3d_office.yaml}
    - {preset: room3d_construction_site, targets: configs/room3d_construction_site.yaml}
runs:
  - name: "{preset}/gain_{g}_goal_{goal}"
    for: {p: *presets, g: "{grid}", goal: [centroid, closest]}
    eval: {config: "configs/{preset}.yaml", policies: frontier_cost,
           set: {frontier.gain_scale: "{g}", frontier.goal: "{goal}"}}
tables:
  - for: {p: *presets}
    each: {g: "{grid}", goal: [centroid, closest]}
    script: studies/tables/frontier_table.py
    args: ["{preset}", "configs/{preset}.yaml", "{out}/{preset}/gain_{g}_goal_{goal}"]
    to: "docs/baselines/frontier_{preset}.md"
  - for: {p: *presets}
    each: {g: "{grid}", goal: [centroid, closest]}
    script: studies/tables/frontier_table.py
    args: [--write, "{targets}", "{preset}", "configs/{preset}.yaml", "{out}/{preset}/gain_{g}_goal_{goal}"]
