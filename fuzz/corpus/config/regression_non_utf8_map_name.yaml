# Test on the three realrandom node sets. Paths are relative to the repository root.
seed: 1
budget: 150
horizon: 3 
nodes: 300
world:
  maps: [../shared/data/maps2d/intel.pgm, ../shared/data/map–Í›Ðaces.pgm, ../shared/data/mapw2d/csail.pgm]
  resolution: 0.05
sensor:
  fov_deg: 90
  rays: 64
  range: 8
eval:
  node_sets: 10
