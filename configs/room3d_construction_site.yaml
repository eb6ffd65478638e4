# A 3D setting where the budget and occlusion bind (docs/STUDY3D.md, "Presets that tell policies
# apart"): a construction site (world.generator construction_site: 8-20 pallets, pipes, barrels, block
# piles, heaps, cable reels and a wall over 12 m x 12 m at 0.1 m), explored by a robot that drives
# among the objects with a depth camera.
# Why these choices:
# - views anywhere in the site's free space (views.placement free_space), 0.6-2.0 m above the ground,
#   0.3 m from any object, looking in every direction: inside the site, not on a ring around it;
# - a robot's camera: 320 x 240 pixels at fx = fy = 277 (60 x 47 degrees), 0.3-5.0 m, every 8th pixel
#   (1,200 rays);
# - T = 30 views within B = 40 m of travel, about 1.3 m per view on a 12 m site: the oracle sees over
#   80% of what all 100 views see, while a route that wanders runs out (random reaches about three
#   times as much with B = inf). Chosen on the dev split (studies/presets3d-sweep.yaml, docs/study3d/presets_sweep.md). Travel is
#   straight-line (Euclidean), as in the paper's 3D setting.
seed: 1
budget: 40
horizon: 30
nodes: 100
world:
  generator: construction_site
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
    max_range: 5.0
    stride: 8
views:
  placement: free_space
  height_min: 0.6
  height_max: 2.0
  clearance: 0.3
  pitch_min_deg: -5
  pitch_max_deg: 35
eval:
  worlds: 10
  node_sets: 5
  snapshot_steps: [10, 20, 30]
train:
  iterations: 10
  points_per_iteration: 100
  worlds: 100
  node_sets: 1
  validation_worlds: 8
  validation_node_sets: 1

# lambdas: each heuristic's λ, chosen on dev by studies/tune-lambda.yaml
# on room3d_construction_site's dev split (docs/baselines/lambda_room3d_construction_site.md).
lambdas:
  average_entropy: 1
  occlusion_aware: 3
  unobserved_voxel: 3
  rear_side_voxel: 10
  rear_side_entropy: 10
  proximity_count: 10

# frontier: frontier_cost's gain_scale and goal, chosen on dev by studies/tune-frontier.yaml
# on room3d_construction_site's dev split (docs/baselines/frontier_room3d_construction_site.md); potential_scale stays at its
# default: only the ratio of the two scales matters.
frontier:
  gain_scale: 0.1
  goal: centroid
