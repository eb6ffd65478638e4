# The paper's 2D setting (Choudhury et al. 2017, Fig. 2): T = 30, B = 2500, |A| = 300, on parallel_lines.
# A 500 m x 500 m map at 1 m per cell with a 50 m, 90-degree laser, so that the budget binds
# (compare --set budget=inf; docs/CONFIG.md). Test set: 10 worlds x 10 random node sets.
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
