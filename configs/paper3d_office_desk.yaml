# The paper's 3D setting (Choudhury et al. 2017, Sec. V-B): ExpLOre trained on simulated office desks,
# T = 10 views, B = 12 m of travel, |A| = 50 candidate views, N = 10 iterations. A Kinect-like depth
# camera (640 x 480, f = 525 px, 0.5 - 4 m, every 8th pixel: 4800 rays) looks at a desk from views
# sampled around it (0.8 - 2 m away, 0.4 - 1.8 m above the floor, aimed at the desk with 15 degrees of
# jitter). The paper trained on 100 Gazebo desks; we train on 100 generated desks, one node set each.
# Test set: 10 unseen desks x 5 node sets. Test on real scans: configs/real3d_scans.yaml.
seed: 1
budget: 12
horizon: 10
nodes: 50
world:
  generator: office_desk
  resolution: 0.04
sensor:
  type: depth_camera
  camera:
    width: 640
    height: 480
    fx: 525
    fy: 525
    cx: 319.5
    cy: 239.5
    min_range: 0.5
    max_range: 4.0
    stride: 8
views:
  radius_min: 0.8
  radius_max: 2.0
  height_min: 0.4
  height_max: 1.8
  aim_jitter_deg: 15
eval:
  worlds: 10
  node_sets: 5
  snapshot_steps: [3, 6, 10]
train:
  iterations: 10
  points_per_iteration: 100
  worlds: 100
  node_sets: 1
  validation_worlds: 8
  validation_node_sets: 1

# lambdas: each heuristic's λ, chosen on dev by studies/tune-lambda.yaml
# on paper3d_office_desk's dev split (docs/baselines/lambda_paper3d_office_desk.md).
lambdas:
  average_entropy: 0.1
  occlusion_aware: 0.3
  unobserved_voxel: 0.3
  rear_side_voxel: 3
  rear_side_entropy: 10
  proximity_count: 3

# frontier: frontier_cost's gain_scale and goal, chosen on dev by studies/tune-frontier.yaml
# on paper3d_office_desk's dev split (docs/baselines/frontier_paper3d_office_desk.md); potential_scale stays at its
# default: only the ratio of the two scales matters.
frontier:
  gain_scale: 0.1
  goal: centroid
