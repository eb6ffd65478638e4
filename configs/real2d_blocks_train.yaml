# The block-world training of the 2D reproduction (studies/reproduce2d.yaml, docs/REPRODUCTION.md);
# configs/real2d_train.yaml is the real-map preset. Train on synthetic block worlds at the scale of the real SLAM maps in ../shared/data/maps2d
# (0.05 m per cell, buildings of 45-80 m): a 45 m x 45 m block world, an 8 m, 90-degree laser,
# T = 30, B = 150 m, |A| = 300. Evaluate the model on the real maps with configs/real2d_maps.yaml.
seed: 1
budget: 150
horizon: 30
nodes: 300
world:
  generator: block_world
  width: 900
  height: 900
  resolution: 0.05
  block_world:
    count_min: 15
    count_max: 35
    size_min_frac: 0.02
    size_max_frac: 0.08
sensor:
  fov_deg: 90
  rays: 64
  range: 8
eval:
  worlds: 5
  node_sets: 4
train:
  iterations: 30      # not the paper's 100: at 0.05 m cells each decision walks 3x more cells
  points_per_iteration: 100
  worlds: 10
  node_sets: 10
