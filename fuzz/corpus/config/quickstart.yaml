# Small default experiment for the README's quick start (about a minute on 2 cores):
# every policy on periphery_blocks, 4 worlds x 5 node sets, in a 200 m x 200 m map.
seed: 1
budget: 1000
horizon: 20
nodes: 150
world:
  generator: periphery_blocks
  width: 200
  height: 200
  resolution: 1.0
sensor:
  fov_deg: 90
  rays: 64
  range: 40
eval:
  worlds: 4
  node_sets: 5
  snapshot_steps: [5, 10, 20]
# ExpLOre on the same problem: 20 iterations x 100 data points on 4 x 5 training instances (about 30 s).
train:
  iterations: 20
  points_per_iteration: 100
  worlds: 4
  node_sets: 5
