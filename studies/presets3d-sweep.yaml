about: >
  How T and B of the 3D room and ladder presets were chosen (docs/STUDY3D.md): random, average_entropy,
  occlusion_aware and the clairvoyant oracle on 4 dev worlds x 2 node sets of each preset, for a grid of
  horizons T and budgets B. The presets keep the smallest T at which the oracle reaches 0.8 and a B
  under which random stays far below what it reaches with B = inf. About 10 minutes on 2 cores.
out: out/presets3d_sweep
runs:
  - name: "{preset}/T{t}_B{b}"
    for:
      preset: [room3d_office]
      cell: [{t: 12, b: 12}, {t: 20, b: 15}, {t: 20, b: 25}, {t: 25, b: 25}, {t: 30, b: 24}, {t: 30, b: 30}, {t: 30, b: inf}]
    eval: &cell {config: "configs/{preset}.yaml", policies: "random,average_entropy,occlusion_aware,oracle",
                 set: {eval.worlds: 4, eval.node_sets: 2, horizon: "{t}", budget: "{b}", eval.snapshot_steps: [1]}}
  - name: "{preset}/T{t}_B{b}"
    for:
      preset: [room3d_construction_site]
      cell: [{t: 12, b: 25}, {t: 20, b: 30}, {t: 25, b: 45}, {t: 30, b: 30}, {t: 30, b: 40}, {t: 30, b: 50}, {t: 30, b: inf}]
    eval: *cell
  - name: "{preset}/T{t}_B{b}"
    for:
      preset: [object3d_ladder]
      cell: [{t: 8, b: 6}, {t: 10, b: 8}, {t: 12, b: 6}, {t: 12, b: 10}, {t: 12, b: 15}, {t: 12, b: inf}, {t: 16, b: 10}]
    eval: *cell
tables:
  - script: studies/tables/presets_sweep_table.py
    args: ["{out}"]
    to: docs/study3d/presets_sweep.md
