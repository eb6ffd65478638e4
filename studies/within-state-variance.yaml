about: >
  The within-state variance analysis of docs/LEARNING.md ("Choosing the defaults"): a short training run
  that labels 10 random actions per sampled state with the raw oracle Q (the setting of Algorithm 1 as
  printed, but several actions per state so that states can be compared), then
  studies/tables/within_state_variance.py on its dataset.bin.
out: out/variance
runs:
  - name: train
    out: "{out}"
    train: {config: configs/paper2d_periphery_blocks.yaml,
            set: {train.iterations: 15, train.query_all_actions: false, train.actions_per_state: 10, train.label: q,
                  train.oracle_replan: true, train.regressor: random_forest, train.max_train_points: 0,
                  train.validation_worlds: 2}}
tables:
  - script: studies/tables/within_state_variance.py
    args: [--doc, "{out}"]
    to: docs/learning/within_state.md
