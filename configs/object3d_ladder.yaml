# A 3D setting around one object that occludes itself (docs/STUDY3D.md, "Presets that tell policies
# apart"): a ladder (world.generator ladder: straight, A-frame or step ladders, 1.2-2.2 m tall, over a
# 4.8 m x 4.8 m grid at 0.04 m) inspected by a robot's depth camera from anywhere in the free space
# around it. Its rungs and rails hide each other, so every side needs its own view.
# Why these choices:
# - views anywhere in the free space (views.placement free_space), 0.3-2.4 m above the floor, 0.3 m from
#   the ladder, looking in every direction: around and inside the scene, not aimed at it;
# - a robot's camera: 320 x 240 pixels at fx = fy = 277 (60 x 47 degrees), 0.3-4.0 m, every 8th pixel
#   (1,200 rays);
# - T = 12 views within B = 10 m, chosen on the dev split (studies/presets3d-sweep.yaml,
#   docs/study3d/presets_sweep.md): there the oracle sees over 90% of what all 100 views see (with T = 8,
#   B = 6 it stays below 80%), while random reaches about a third of what it reaches with B = inf.
#   Travel is straight-line (Euclidean), as in the paper's 3D setting.
seed: 1
budget: 10
horizon: 12
nodes: 100
world:
  generator: ladder
sensor:
  type: depth_camera
  camera:
    width: 320
    height: 240
    fx: 277
    fy: 277
    cx: 159.5
    cy: 119.5
    min_range: 0.3
    max_range: 4.0
    stride: 8
views:
  placement: free_space
  height_min: 0.3
  height_max: 2.4
  clearance: 0.3
  pitch_min_deg: -20
  pitch_max_deg: 40
eval:
  worlds: 10
  node_sets: 5
  snapshot_steps: [4, 8, 12]
train:
  iterations: 10
  points_per_iteration: 100
  worlds: 100
  node_sets: 1
  validation_worlds: 8
  validation_node_sets: 1
