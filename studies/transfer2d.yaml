about: >
  Part of the 2D study on the test split (docs/REPRODUCTION.md, "Transfer and sample efficiency"):
  1. transfer: every 2D dataset's ExpLOre model (OUT/DATASET/train, made by studies/reproduce2d.yaml into
  the same OUT) on every other dataset's test instances (10 x 10, --split test), next to that dataset's
  heuristics; the transfer runs wait until all four models are there. 2. sample efficiency on
  periphery_blocks: test reward of pi_i for chosen iterations i, against the number of oracle labels,
  for ExpLOre's defaults and for Algorithm 1 as printed (one random action per state, raw Q, re-planning
  oracle, dlib forest; docs/LEARNING.md).
out: out/reproduction
vars:
  datasets: periphery_blocks parallel_lines poisson_disks block_world
  models: "explore:{out}/periphery_blocks/train/model.bin,explore:{out}/parallel_lines/train/model.bin,explore:{out}/poisson_disks/train/model.bin,explore:{out}/block_world/train/model.bin"
  iterations: "001 002 003 005 010 020 030 050 100"
runs:
  - name: "transfer/to_{test}"
    for: {test: "{datasets}"}
    needs: ["{out}/periphery_blocks/train/model.bin", "{out}/parallel_lines/train/model.bin",
            "{out}/poisson_disks/train/model.bin", "{out}/block_world/train/model.bin"]
    eval: {config: "configs/paper2d_{test}.yaml", split: test, html: true, policies: "{heuristics},{models}"}
  - name: sample_efficiency/as_printed
    train: {config: configs/paper2d_periphery_blocks.yaml,
            set: {train.query_all_actions: false, train.actions_per_state: 1, train.label: q, train.oracle_replan: true,
                  train.regressor: random_forest, train.max_train_points: 0}}
  - name: "sample_efficiency/defaults_iter_{n}"
    for: {n: "{iterations}"}
    needs: "{out}/periphery_blocks/train/models/iter_{n}.model"
    eval: {config: configs/paper2d_periphery_blocks.yaml, split: test, html: true,
           policies: "explore:{out}/periphery_blocks/train/models/iter_{n}.model"}
  - name: "sample_efficiency/as_printed_iter_{n}"
    for: {n: "{iterations}"}
    needs: "{out}/sample_efficiency/as_printed/models/iter_{n}.model"
    eval: {config: configs/paper2d_periphery_blocks.yaml, split: test, html: true,
           policies: "explore:{out}/sample_efficiency/as_printed/models/iter_{n}.model"}
tables:
  - script: studies/tables/protocol_tables.py
    args: ["{out}"]
    to: docs/reproduction/transfer.md
