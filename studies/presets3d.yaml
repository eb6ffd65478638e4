about: >
  Do the 3D presets tell policies apart? (docs/STUDY3D.md, "Presets that tell policies apart"). For each
  preset, on the dev split (where every choice is made): random, the six heuristics, greedy and the
  clairvoyant oracle within the preset's budget B, then random, the heuristics and the oracle with
  B = inf on the same instances. Also the paper's office desks, for contrast. About 10 minutes on 2 cores.
out: out/presets3d
vars:
  presets: room3d_office room3d_construction_site object3d_ladder paper3d_office_desk
runs:
  - name: "{preset}/budget"
    for: {preset: "{presets}"}
    eval: {config: "configs/{preset}.yaml", policies: "random,{heuristics},greedy,oracle"}
  - name: "{preset}/unbounded"
    for: {preset: "{presets}"}
    eval: {config: "configs/{preset}.yaml", policies: "random,{heuristics},oracle", set: {budget: inf}}
tables:
  - script: studies/tables/presets3d_table.py
    args: ["{out}", "*{presets}"]
    to: docs/study3d/presets.md
