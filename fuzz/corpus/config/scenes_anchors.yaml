defaults: &d {resolution: 0.04, margin: 0.5}
world:
  scenes: [a.ply, "b.pcd", c.bt]
  resolution: 0.02
  up: "0 0.1 1"
  max_voxels: 1000000
budget: inf
horizon: 10
lambda: 0.01
threads: 2
