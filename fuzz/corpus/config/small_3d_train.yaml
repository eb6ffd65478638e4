seed: 3
world:
  generator: office_desk
  width: 40
  height: 40
  depth: 20
  resolution: 0.05
  surface_only: true
  office_desk: {clutter_min: 1, clutter_max: 3, lamp_probability: 0.5}
budget: 6.0
horizon: 5
nodes: 12
start: [1.0, 1.0, 0.6, 45, -10]
views: {radius_min: 0.6, radius_max: 1.2, height_min: 0.4, height_max: 1.0, aim_jitter_deg: 5}
sensor: {type: depth_camera, camera: {width: 64, height: 48, fx: 50, fy: 50, cx: 31.5, cy: 23.5, stride: 4, max_range: 3}}
policies: [average_entropy, occlusion_aware, random, greedy]
belief: {prior: 0.5, hit: 0.7, miss: 0.4, per_ray_updates: false}
eval: {worlds: 2, node_sets: 2, snapshot_steps: [1, 5], snapshot_instance: 3}
train:
  iterations: 2
  points_per_iteration: 4
  regressor: random_forest
  forest: {trees: 3, min_samples_per_leaf: 2}
  label: q
  rollout: mixture
