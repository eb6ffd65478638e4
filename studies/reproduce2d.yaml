about: >
  The 2D reproduction study (docs/REPRODUCTION.md): for each dataset, train ExpLOre with the paper's
  settings (configs/paper2d_*.yaml) and evaluate it against every heuristic, random, greedy and the
  oracle on 10 unseen worlds x 10 node sets and on 1 unseen world x 100 node sets; then train on
  synthetic block worlds at SLAM-map scale and test on the real maps. Every evaluation is on the test
  split and includes the hallucinating oracle. Beside each dataset's ExpLOre (the presets' learner:
  every feasible action's advantage, boosted trees) it trains the paper's Algorithm 1 as printed (one
  action per sampled state, its raw Q from the re-planning oracle's roll-out, a random forest; its
  iteration chosen on the validation stream like every model) and evaluates both in the same test
  look, which is made once (a finished evaluation is never re-run). About 15 minutes per dataset on 2
  cores at the paper's N = 100; --var iterations=K trains new runs with N = K (a shorter study; the
  tables then say so through training.json).
out: out/reproduction
vars:
  datasets: periphery_blocks parallel_lines poisson_disks block_world
  iterations: ""
  test_policies: "{heuristics},random,greedy,hallucinating_oracle,oracle"
runs:
  - name: "{ds}/train"
    for: {ds: "{datasets}"}
    train: {config: "configs/paper2d_{ds}.yaml", set: {train.iterations: "{iterations}"}}
  - name: "{ds}/train_algorithm1"
    for: {ds: "{datasets}"}
    train:
      config: "configs/paper2d_{ds}.yaml"
      set: {train.iterations: "{iterations}", train.regressor: random_forest, train.query_all_actions: false,
            train.actions_per_state: 1, train.label: q, train.rollout: oracle, train.oracle_replan: true,
            train.max_train_points: 0}
  - name: "{ds}/test_10x10"
    for: {ds: "{datasets}"}
    eval: {config: "configs/paper2d_{ds}.yaml", split: test, html: true,
           policies: "{test_policies},explore:{out}/{ds}/train/model.bin,explore:{out}/{ds}/train_algorithm1/model.bin"}
  - name: "{ds}/test_1x100"
    for: {ds: "{datasets}"}
    eval: {config: "configs/paper2d_{ds}.yaml", split: test, html: true, set: {eval.worlds: 1, eval.node_sets: 100},
           policies: "{test_policies},explore:{out}/{ds}/train/model.bin,explore:{out}/{ds}/train_algorithm1/model.bin"}
  - name: real_maps/train
    train: {config: configs/real2d_blocks_train.yaml, set: {train.iterations: "{iterations}"}}
  - name: real_maps/train_algorithm1
    train:
      config: configs/real2d_blocks_train.yaml
      set: {train.iterations: "{iterations}", train.regressor: random_forest, train.query_all_actions: false,
            train.actions_per_state: 1, train.label: q, train.rollout: oracle, train.oracle_replan: true,
            train.max_train_points: 0}
  - name: real_maps/test_maps
    needs: ../shared/data/maps2d
    eval: {config: configs/real2d_maps.yaml, split: test, html: true,
           set: {hallucinating_oracle.prior: real2d_blocks_train.yaml},
           policies: "{test_policies},explore:{out}/real_maps/train/model.bin,explore:{out}/real_maps/train_algorithm1/model.bin"}
  - name: real_maps/test_10x10
    eval: {config: configs/real2d_blocks_train.yaml, split: test, html: true, set: {eval.worlds: 10, eval.node_sets: 10},
           policies: "{test_policies},explore:{out}/real_maps/train/model.bin,explore:{out}/real_maps/train_algorithm1/model.bin"}
tables:
  - script: studies/tables/reproduction_table.py
    args: ["{out}"]
    to: "{out}/results.md"
  - script: studies/tables/reproduction_table.py
    args: ["{out}"]
    to: docs/reproduction/results.md
copies:
  - for: {ds: "{datasets} real_maps", sub: test_10x10 test_1x100 test_maps}
    from: "{out}/{ds}/{sub}/curves.png"
    to: "docs/reproduction/{ds}_{sub}_curves.png"
    optional: true
  - for: {ds: "{datasets} real_maps", p: average_entropy rear_side_voxel hallucinating_oracle}
    from: "{out}/{ds}/test_1x100/snapshots_{p}.png"
    to: "docs/reproduction/{ds}_snapshots_{p}.png"
    optional: true
  - for: {ds: "{datasets} real_maps"}
    from: "{out}/{ds}/test_1x100/snapshots_explore_*.png"
    to: "docs/reproduction/{ds}_snapshots_explore.png"
    optional: true
