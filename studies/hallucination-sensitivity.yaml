about: >
  Why the hallucinating oracle scores what it does, and which posterior it uses (docs/REPRODUCTION.md,
  "The hallucinating oracle"): on the dev split (5 worlds x 4 node sets of each 2D paper preset) the
  yardstick with each posterior (hallucinating_oracle.posterior: reweight, composite) at pool sizes
  K = 16 and 64, next to oracle_argmax_q (the same decision rule with a perfect posterior), the oracle,
  the preset's tuned heuristics and its shipped ExpLOre model (models/paper2d_DATASET.bin). Composite at
  K = 64 rolls out all 64 worlds at every decision (about 85 s an instance on one core), so it runs on
  periphery_blocks only. The default posterior and K are chosen from this table (dev only).
out: out/hallucination
vars:
  datasets: periphery_blocks block_world parallel_lines poisson_disks
runs:
  - name: "{ds}/references"
    for: {ds: "{datasets}"}
    eval: {config: "configs/paper2d_{ds}.yaml", split: dev, set: {eval.worlds: 5, eval.node_sets: 4},
           policies: "{heuristics},oracle_argmax_q,oracle,explore:models/paper2d_{ds}.bin"}
  - name: "{ds}/{posterior}_K{k}"
    for: {ds: "{datasets}", posterior: [reweight], k: [16, 64]}
    eval: &variant {config: "configs/paper2d_{ds}.yaml", split: dev, episodes: true, policies: hallucinating_oracle,
                    set: {eval.worlds: 5, eval.node_sets: 4, hallucinating_oracle.posterior: "{posterior}",
                          hallucinating_oracle.pool_size: "{k}"}}
  - name: "{ds}/{posterior}_K{k}"
    for: {ds: "{datasets}", posterior: [composite], k: [16]}
    eval: *variant
  - name: "periphery_blocks/composite_K64"
    for: {ds: periphery_blocks, posterior: composite, k: 64}
    eval: *variant
tables:
  - script: studies/tables/hallucination_table.py
    args: ["{out}"]
    to: docs/reproduction/hallucination.md
