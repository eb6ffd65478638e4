# A 3D setting where the budget and occlusion bind (docs/STUDY3D.md, "Presets that tell policies
# apart"): a furnished office (world.generator office_room: 2-4 workstations with their chairs and
# clutter, 1-3 bookshelves against the walls, 0-2 partition screens, 1-4 carton stacks, in a room of
# 5-8 m x 4-6.5 m), explored by a robot whose depth camera moves through the room.
# Why these choices:
# - views anywhere in the room's free space (views.placement free_space), 0.5-1.6 m above the floor,
#   0.25 m from any object or wall, looking in every direction: a robot inside the room, not a ring of
#   views around one object, so what one view sees hides what the next must find;
# - a robot's camera, narrower and shorter than the paper's Kinect: 320 x 240 pixels at fx = fy = 277
#   (60 x 47 degrees), 0.3-3.0 m, every 8th pixel (40 x 30 = 1,200 rays);
# - T = 30 views within B = 24 m of travel: with this camera the clairvoyant oracle needs about 30 views
#   to see 80% of what all 100 views see, and 24 m leave under a metre per view, so a route that
#   wanders runs out (random reaches about 2.5 times as much with B = inf). Chosen on the dev split
#   (studies/presets3d-sweep.yaml, docs/study3d/presets_sweep.md). Travel is straight-line (Euclidean), as in the paper's 3D setting.
seed: 1
budget: 24
horizon: 30
nodes: 100
world:
  generator: office_room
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
    max_range: 3.0
    stride: 8
views:
  placement: free_space
  height_min: 0.5
  height_max: 1.6
  clearance: 0.25
  pitch_min_deg: -10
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
# on room3d_office's dev split (docs/baselines/lambda_room3d_office.md).
lambdas:
  average_entropy: 1
  occlusion_aware: 3
  unobserved_voxel: 3
  rear_side_voxel: 10
  rear_side_entropy: 10
  proximity_count: 10

# frontier: frontier_cost's gain_scale and goal, chosen on dev by studies/tune-frontier.yaml
# on room3d_office's dev split (docs/baselines/frontier_room3d_office.md); potential_scale stays at its
# default: only the ratio of the two scales matters.
frontier:
  gain_scale: 0.1
  goal: closest
