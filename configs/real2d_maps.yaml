# Test on the three real SLAM maps (Intel Research Lab, ACES, MIT CSAIL; see ../shared/data/maps2d/README.md)
# with the problem of configs/real2d_train.yaml: 8 m laser, T = 30, B = 150 m, |A| = 300.
# Each map is one world with eval.node_sets random node sets. Paths are relative to the repository root.
seed: 1
budget: 150
horizon: 30
nodes: 300
world:
  maps: [../shared/data/maps2d/intel.pgm, ../shared/data/maps2d/aces.pgm, ../shared/data/maps2d/csail.pgm]
  resolution: 0.05
sensor:
  fov_deg: 90
  rays: 64
  range: 8
eval:
  node_sets: 10
# travel.cost is pinned to euclidean (straight lines, the paper's setting), the travel of the numbers in
# docs/REPRODUCTION.md; the default for imported maps is geodesic (around walls): --set travel.cost=geodesic,
# then planned on the robot's own belief by default (travel.known: belief); the published real-map tables
# with geodesic travel on the floor plan add --set travel.known=truth.
travel:
  cost: euclidean

# lambdas: each heuristic's λ, chosen on dev by studies/tune-lambda.yaml
# on real2d_train's dev split (docs/baselines/lambda_real2d_train.md).
lambdas:
  average_entropy: 0.03
  occlusion_aware: 10
  unobserved_voxel: 0.03
  rear_side_voxel: 10
  rear_side_entropy: 10
  proximity_count: 10

# frontier: frontier_cost's gain_scale and goal, chosen on dev by studies/tune-frontier.yaml
# on real2d_train's dev split (docs/baselines/frontier_real2d_train.md); potential_scale stays at its
# default: only the ratio of the two scales matters.
frontier:
  gain_scale: 0.3
  goal: centroid
