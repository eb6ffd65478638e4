about: >
  Trains the pretrained models shipped in models/ from their committed presets, copies each into
  models/NAME.bin, evaluates it once on its preset's test split (the model, every heuristic and random),
  and writes models/README.md (studies/tables/models_table.py) with each model's config, command,
  commit and test score, then models/subset_scores.json: the score on a few of those test instances
  (world 0, the first `subset` node sets; on the Intel map for the real-map models), made again every
  time, which ShippedModels.ReproducesItsTestSubsetScore checks exactly. A training records its
  /usr/bin/time -v (OUT/NAME/time.txt), the binary's commit and its command; finished trainings and
  evaluations are kept (delete OUT/NAME to redo one), an interrupted training resumes (without a time
  record). Without ../shared/data/maps2d the real-map models keep the subset entries they had.
out: out/models
vars:
  subset: 2
  maps: ../shared/data/maps2d
  names: paper2d_parallel_lines paper2d_periphery_blocks paper2d_poisson_disks paper2d_block_world real2d real2d_learner_rollouts paper3d_office_desk
lists:
  # Each model: its training config and --set, its test config and --set, the subset's overrides and
  # what they need.
  models: &models
    - {name: paper2d_parallel_lines, train_config: configs/paper2d_parallel_lines.yaml, train_set: "",
       test_config: configs/paper2d_parallel_lines.yaml, test_set: "", subset_set: "eval.worlds=1 eval.node_sets={subset}", subset_needs: ""}
    - {name: paper2d_periphery_blocks, train_config: configs/paper2d_periphery_blocks.yaml, train_set: "",
       test_config: configs/paper2d_periphery_blocks.yaml, test_set: "", subset_set: "eval.worlds=1 eval.node_sets={subset}", subset_needs: ""}
    - {name: paper2d_poisson_disks, train_config: configs/paper2d_poisson_disks.yaml, train_set: "",
       test_config: configs/paper2d_poisson_disks.yaml, test_set: "", subset_set: "eval.worlds=1 eval.node_sets={subset}", subset_needs: ""}
    - {name: paper2d_block_world, train_config: configs/paper2d_block_world.yaml, train_set: "",
       test_config: configs/paper2d_block_world.yaml, test_set: "", subset_set: "eval.worlds=1 eval.node_sets={subset}", subset_needs: ""}
    - {name: real2d, train_config: configs/real2d_train.yaml, train_set: "",
       test_config: configs/real2d_maps.yaml, test_set: "travel.cost=geodesic travel.known=truth",
       subset_set: "world.maps=[{maps}/intel.pgm] eval.node_sets={subset} travel.cost=geodesic travel.known=truth",
       subset_needs: "{maps}/intel.pgm"}
    - {name: real2d_learner_rollouts, train_config: configs/real2d_train.yaml, train_set: "train.rollout=learner",
       test_config: configs/real2d_maps.yaml, test_set: "travel.cost=geodesic travel.known=truth",
       subset_set: "world.maps=[{maps}/intel.pgm] eval.node_sets={subset} travel.cost=geodesic travel.known=truth",
       subset_needs: "{maps}/intel.pgm"}
    - {name: paper3d_office_desk, train_config: configs/paper3d_office_desk.yaml, train_set: "",
       test_config: configs/paper3d_office_desk.yaml, test_set: "", subset_set: "eval.worlds=1 eval.node_sets={subset}", subset_needs: ""}
runs:
  - name: "{name}/train"
    for: {m: *models}
    timed: {time: "{out}/{name}/time.txt", commit: "{out}/{name}/commit", command: "{out}/{name}/command"}
    train: {config: "{train_config}", set: "{train_set}"}
  - name: "{name}/ship"
    for: {m: *models}
    copy: {from: "{out}/{name}/train/model.bin", to: "models/{name}.bin"}
  - name: "{name}/test"
    for: {m: *models}
    eval: {config: "{test_config}", split: test, set: "{test_set}", policies: "{heuristics},random,explore:models/{name}.bin"}
  - name: "subset/{name}"
    for: {m: *models}
    needs: ["models/{name}.bin", "{subset_needs}"]
    fresh: true
    eval: {config: "{test_config}", split: test, set: "{subset_set}", test_log: "{out}/subset/test_looks.jsonl",
           policies: "explore:models/{name}.bin"}
tables:
  - script: studies/tables/models_table.py
    args: ["{out}", "*{names}"]
    to: models/README.md
  - script: studies/tables/subset_scores.py
    each: {m: *models}
    args: ["{out}/subset", models/subset_scores.json, "{name}|{test_config}|{subset_set}"]
