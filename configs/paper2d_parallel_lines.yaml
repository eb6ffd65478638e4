# The paper's 2D setting (Choudhury et al. 2017, Fig. 2 and Table I) on parallel_lines:
# T = 30, B = 2500, |A| = 300; ExpLOre with N = 100 iterations x m = 100 data points, trained on
# 10 worlds x 10 random node sets. A 500 m x 500 m map at 1 m per cell with a 50 m, 90-degree laser, so
# that the budget binds (docs/CONFIG.md). Test set: 10 unseen worlds x 10 node sets; the paper's
# "100 random node sets of one unseen world" is --set eval.worlds=1 --set eval.node_sets=100.
seed: 1
budget: 2500
horizon: 30
nodes: 300
world:
  generator: parallel_lines
  width: 500
  height: 500
  resolution: 1.0
sensor:
  fov_deg: 90
  rays: 64
  range: 50
eval:
  worlds: 10
  node_sets: 10
  snapshot_steps: [7, 15, 30]
train:
  iterations: 100
  points_per_iteration: 100
  worlds: 10
  node_sets: 10

# lambdas: each heuristic's λ, chosen on dev by studies/tune-lambda.yaml
# on paper2d_parallel_lines's dev split (docs/baselines/lambda_paper2d_parallel_lines.md).
lambdas:
  average_entropy: 0.03
  occlusion_aware: 3
  unobserved_voxel: 0.1
  rear_side_voxel: 0
  rear_side_entropy: 0
  proximity_count: 0

# frontier: frontier_cost's gain_scale and goal, chosen on dev by studies/tune-frontier.yaml
# on paper2d_parallel_lines's dev split (docs/baselines/frontier_paper2d_parallel_lines.md); potential_scale stays at its
# default: only the ratio of the two scales matters.
frontier:
  gain_scale: 0.1
  goal: closest
