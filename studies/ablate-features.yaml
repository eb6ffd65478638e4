about: >
  The feature ablation of docs/LEARNING.md ("Features that look beyond the fan"): the real-map preset
  configs/real2d_train.yaml trained with each feature set below, then every model, every heuristic and
  both frontier baselines evaluated together on the preset's dev stream (10 worlds x 4 node sets), so
  that all differences are paired on the same instances. The preset's own feature set is the learner
  ablation's `preset` run (the same config and seed, so the same model), reused when it is there.
out: out/ablate-features
vars:
  config: configs/real2d_train.yaml
  legacy: "ig_average_entropy,ig_occlusion_aware,ig_unobserved_voxel,ig_rear_side_voxel,ig_rear_side_entropy,ig_proximity_count,distance_rel_max,distance_rel_budget,bearing_cos,bearing_sin,heading_change_cos,heading_change_sin,travelled,remaining_budget,time"
  models: "explore:{out}/resolution_free/train/model.bin,explore:{out}/legacy16/train/model.bin,explore:{out}/nearby/train/model.bin,explore:{out}/rate/train/model.bin,explore:{out}/beyond_fan/train/model.bin"
runs:
  - {name: resolution_free, out: "{out}/resolution_free/train", reuse: out/ablate-learner/preset/train,
     train: {config: "{config}", set: {train.features: "[{legacy},unknown_visible_frac]"}}}
  - {name: legacy16, out: "{out}/legacy16/train",
     train: {config: "{config}", set: {train.features: "[{legacy},unknown_visible_abs]"}}}
  - {name: nearby, out: "{out}/nearby/train",
     train: {config: "{config}", set: {train.features: "[{legacy},unknown_visible_frac,nearby_gain_share,nearby_count_share]"}}}
  - {name: rate, out: "{out}/rate/train",
     train: {config: "{config}", set: {train.features: "[{legacy},unknown_visible_frac,gain_rate_rel]"}}}
  - {name: beyond_fan, out: "{out}/beyond_fan/train",
     train: {config: "{config}", set: {train.features: "[{legacy},unknown_visible_frac,nearby_gain_share,nearby_count_share,gain_rate_rel]"}}}
  - name: dev
    eval: {config: "{config}", set: {eval.worlds: 10}, html: true,
           policies: "{heuristics},frontier_nearest,frontier_cost,random,{models}"}
tables:
  - script: studies/tables/ablation_table.py
    args: ["{out}", resolution_free, legacy16, nearby, rate, beyond_fan]
    to: docs/learning/features.md
