# Train on generated buildings (world.generator: floor_plan, docs/CONFIG.md) at the scale of the real
# SLAM maps in ../shared/data/maps2d (0.05 m per cell): a 45 m x 45 m plan, an 8 m, 90-degree laser,
# T = 30, B = 150 m, |A| = 300, as configs/real2d_blocks_train.yaml (which trains on block worlds). Evaluate
# the model on the real maps with configs/real2d_maps.yaml; model selection uses the dev stream of
# floor plans below (eval.*), never the maps.
seed: 1
budget: 150
horizon: 30
nodes: 300
world:
  generator: floor_plan
  width: 900
  height: 900
  resolution: 0.05
sensor:
  fov_deg: 90
  rays: 64
  range: 8
eval:
  worlds: 5
  node_sets: 4
train:
  iterations: 30      # as configs/real2d_train.yaml
  points_per_iteration: 100
  worlds: 10
  node_sets: 10
