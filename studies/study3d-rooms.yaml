about: >
  The 3D study on the presets that tell policies apart (docs/STUDY3D.md): for configs/room3d_office.yaml
  and configs/room3d_construction_site.yaml, train ExpLOre on the preset's train split (N = 10, 100
  worlds) and evaluate it on the test split (a test look made once) against every heuristic, random,
  greedy, the hallucinating oracle and the clairvoyant oracle. Writes docs/study3d/rooms.md and, per
  preset, the snapshots of the best heuristic and ExpLOre on the same instance side by side, and the
  curves. About 30 minutes per preset on 2 cores.
out: out/study3d_rooms
vars:
  presets: room3d_office room3d_construction_site
runs:
  - name: "{preset}/train"
    for: {preset: "{presets}"}
    train: {config: "configs/{preset}.yaml"}
  - name: "{preset}/test_rooms"
    for: {preset: "{presets}"}
    done: report.md
    eval: {config: "configs/{preset}.yaml", split: test,
           policies: "{heuristics},random,greedy,hallucinating_oracle,oracle,explore:{out}/{preset}/train/model.bin"}
tables:
  - for: {preset: "{presets}"}
    script: studies/tables/side_by_side.py
    args: ["{out}/{preset}/test_rooms", "docs/study3d/{preset}"]
  - script: studies/tables/reproduction_table.py
    args: ["{out}"]
    to: docs/study3d/rooms.md
copies:
  - for: {preset: "{presets}"}
    from: "{out}/{preset}/test_rooms/curves.png"
    to: "docs/study3d/{preset}_curves.png"
