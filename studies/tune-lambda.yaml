about: >
  Tunes each heuristic's λ (the distance weight of IG(v)/ΣIG − λ·d(v)/Σd) per preset on the dev split,
  as carefully as the learner is chosen (docs/CONFIG.md, "Heuristics"): every heuristic is evaluated at
  every λ of the grid on the preset's dev instances (with `lambdas: {}`, so every heuristic at the
  grid's λ), and the λ of highest mean final reward is chosen for each (ties: the smaller λ). Writes
  docs/baselines/lambda_PRESET.md and the `lambdas:` block at the end of configs/PRESET.yaml; the real
  maps take the λs of the buildings the real-map model was trained on (real2d_train's block also goes
  into configs/real2d_maps.yaml), so nothing is chosen on the maps themselves. Another grid: --var
  "grid=...".
out: out/tune-lambda
vars:
  grid: "0 0.03 0.1 0.3 1 3 10"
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
  - name: "{preset}/lambda_{l}"
    for: {p: *presets, l: "{grid}"}
    eval: {config: "configs/{preset}.yaml", policies: "{heuristics}", set: {lambda: "{l}", lambdas: {}}}
tables:
  - for: {p: *presets}
    each: {l: "{grid}"}
    script: studies/tables/lambda_table.py
    args: ["{preset}", "configs/{preset}.yaml", "{out}/{preset}/lambda_{l}"]
    to: "docs/baselines/lambda_{preset}.md"
  - for: {p: *presets}
    each: {l: "{grid}"}
    script: studies/tables/lambda_table.py
    args: [--write, "{targets}", "{preset}", "configs/{preset}.yaml", "{out}/{preset}/lambda_{l}"]
