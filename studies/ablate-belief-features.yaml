about: >
  The ablation of the four features of the way and the frontier (route_detour, route_unknown_share,
  frontier_distance, frontier_faced; docs/LEARNING.md, issue 30): the real-map preset
  configs/real2d_train.yaml with routes planned on the robot's belief (travel.known: belief) in
  training and evaluation, N = 10 iterations, trained with the preset's feature set, with the two of the
  way, with the two of the frontier and with all four added, then every model, every heuristic and both frontier baselines evaluated together on the
  preset's dev stream (10 worlds x 4 node sets), so that all differences are paired on the same
  instances. Nothing here reads the test split or the real maps.
out: out/ablate-belief-features
vars:
  config: configs/real2d_train.yaml
  preset: "ig_average_entropy,ig_occlusion_aware,ig_unobserved_voxel,ig_rear_side_voxel,ig_rear_side_entropy,ig_proximity_count,distance_rel_max,distance_rel_budget,bearing_cos,bearing_sin,heading_change_cos,heading_change_sin,travelled,remaining_budget,time,unknown_visible_frac"
  models: "explore:{out}/preset/train/model.bin,explore:{out}/way/train/model.bin,explore:{out}/frontier/train/model.bin,explore:{out}/way_and_frontier/train/model.bin"
runs:
  - {name: preset, out: "{out}/preset/train",
     train: {config: "{config}", set: {travel.known: belief, train.iterations: 10, train.features: "[{preset}]"}}}
  - {name: way, out: "{out}/way/train",
     train: {config: "{config}", set: {travel.known: belief, train.iterations: 10,
             train.features: "[{preset},route_detour,route_unknown_share]"}}}
  - {name: frontier, out: "{out}/frontier/train",
     train: {config: "{config}", set: {travel.known: belief, train.iterations: 10,
             train.features: "[{preset},frontier_distance,frontier_faced]"}}}
  - {name: way_and_frontier, out: "{out}/way_and_frontier/train",
     train: {config: "{config}", set: {travel.known: belief, train.iterations: 10,
             train.features: "[{preset},route_detour,route_unknown_share,frontier_distance,frontier_faced]"}}}
  - name: dev
    eval: {config: "{config}", set: {travel.known: belief, eval.worlds: 10},
           policies: "{heuristics},frontier_nearest,frontier_cost,random,{models}"}
tables:
  - script: studies/tables/ablation_table.py
    args: ["--kind", "belief_features", "{out}", preset, way, frontier, way_and_frontier]
    to: docs/learning/belief_features.md
