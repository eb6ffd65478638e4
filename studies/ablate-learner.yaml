about: >
  The learner ablation of docs/LEARNING.md ("Choosing the learner"): the real-map preset
  configs/real2d_train.yaml (generated buildings, geodesic travel on the true floor plan, its tuned
  baselines) trained with each learner variant below, the preset and the learner's roll-outs also with
  the iteration chosen by a 3-iteration window of validation means, then every model, every heuristic
  and both frontier baselines evaluated together on the preset's dev stream (10 worlds x 4 node sets),
  so that all differences are paired on the same instances. Training validates on its own stream,
  disjoint from dev; the real maps are never used here.
out: out/ablate-learner
vars:
  config: configs/real2d_train.yaml
  models: "explore:{out}/preset/train/model.bin,explore:{out}/squared_error/train/model.bin,explore:{out}/states/train/model.bin,explore:{out}/iterations_60/train/model.bin,explore:{out}/learner_rollout/train/model.bin,explore:{out}/preset_window3/train/model.bin,explore:{out}/learner_rollout_window3/train/model.bin"
runs:
  - {name: preset, out: "{out}/preset/train", train: {config: "{config}"}}
  - {name: squared_error, out: "{out}/squared_error/train", train: {config: "{config}", set: {train.boost.objective: squared_error}}}
  - {name: states, out: "{out}/states/train", train: {config: "{config}", set: {train.subsample: states}}}
  - {name: iterations_60, out: "{out}/iterations_60/train", train: {config: "{config}", set: {train.iterations: 60}}}
  - {name: learner_rollout, out: "{out}/learner_rollout/train", train: {config: "{config}", set: {train.rollout: learner}}}
  - name: "{variant}_window3"
    for: {variant: [preset, learner_rollout]}
    out: "{out}/{variant}_window3/train"
    pick_iteration: {from: "{out}/{variant}/train", window: 3}
  - name: dev
    eval: {config: "{config}", set: {eval.worlds: 10}, html: true,
           policies: "{heuristics},frontier_nearest,frontier_cost,random,{models}"}
tables:
  - script: studies/tables/ablation_table.py
    args: [--kind, learner, "{out}", preset, squared_error, states, iterations_60, learner_rollout, preset_window3,
           learner_rollout_window3]
    to: docs/learning/learner.md
