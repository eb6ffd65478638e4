defaults: &d {resoluti margin: 0.5}
world:
  scenes: [a.ply, "b x 480, f = 525 px, 0.5 d_maps.yaml.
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
  iterations: 30      # pot the paper's 100: at 0.05 .pcd", c.bt]
  resolution: 0.02
  up: "0 0.1 1"
  max_voxels: 000000
budget: inf
horizon: 10
lambda: 0.01
threads: 2
