about: >
  Leave-one-map-out on the three real SLAM maps of ../shared/data/maps2d (docs/LEARNING.md, "Real maps
  it has never seen"): ExpLOre is trained once, on generated buildings only (configs/real2d_train.yaml;
  no real map is in its training set, so every fold holds out its map, and the other two maps as well),
  then each map is one fold: the model, every heuristic and both frontier baselines on that map's test
  node sets (geodesic travel, the problem of configs/real2d_maps.yaml), paired per instance. Then the
  same three folds at 0.1 m per cell as map_server maps (OUT/MAP_0.1m), with travel planned on the
  robot's belief (OUT/MAP_belief), and the dev split of configs/real2d_train.yaml itself (generated
  buildings). Other models instead of the study's own (all evaluated on the same instances of each
  fold): --var model=A,B --var learned=explore:A,explore:B --var train= (no training of its own).
  node_sets: per map (default 30).
out: out/leave-one-map-out
vars:
  maps: ../shared/data/maps2d
  node_sets: 30
  train: "yes"
  model: "{out}/train/model.bin"
  learned: "explore:{model}"
  policies: "{heuristics},frontier_nearest,frontier_cost,random,{learned}"
  folds: intel aces csail intel_0.1m aces_0.1m csail_0.1m intel_belief aces_belief csail_belief
runs:
  - name: train
    when: "{train}"
    train: {config: configs/real2d_train.yaml}
  - name: "{map}"
    for: {map: intel aces csail}
    needs: "{maps}/intel.pgm"
    eval: {config: configs/real2d_maps.yaml, split: test, policies: "{policies}",
           set: {world.maps: "[{maps}/{map}.pgm]", travel.cost: geodesic, travel.known: truth, eval.node_sets: "{node_sets}"}}
  - name: "coarsen_{map}"
    for: {map: intel aces csail}
    needs: "{maps}/intel.pgm"
    command: {argv: [python3, studies/tools/coarsen_map.py, "{maps}/{map}.pgm", "0.05", "2", "{out}/maps_0.1/{map}.yaml"],
              creates: "{out}/maps_0.1/{map}.yaml"}
  - name: "{map}_0.1m"
    for: {map: intel aces csail}
    needs: "{maps}/intel.pgm"
    eval: {config: configs/real2d_maps.yaml, split: test, policies: "{policies}",
           set: {world.maps: "[{out}/maps_0.1/{map}.yaml]", travel.cost: geodesic, travel.known: truth,
                 eval.node_sets: "{node_sets}"}}
  - name: "{map}_belief"
    for: {map: intel aces csail}
    needs: "{maps}/intel.pgm"
    eval: {config: configs/real2d_maps.yaml, split: test, policies: "{policies}",
           set: {world.maps: "[{maps}/{map}.pgm]", travel.cost: geodesic, travel.known: belief, eval.node_sets: "{node_sets}"}}
  - name: dev_buildings
    eval: {config: configs/real2d_train.yaml, policies: "{policies}"}
tables:
  # Pictures: the first test instance of the first fold, ExpLOre and that fold's best baseline, with the
  # paths as the robot drives them; with belief travel, the model beside frontier_cost.
  - script: studies/tables/best_snapshots.py
    args: ["{out}/intel", docs/learning/lomo_intel_best_heuristic.png]
  - script: studies/tables/lomo_table.py
    args: ["{out}", "{model}", "*{folds}"]
    to: docs/learning/leave_one_map_out.md
copies:
  - {from: "{out}/intel/snapshots_{learned|first|safe}.png", to: docs/learning/lomo_intel_explore.png}
  - {from: "{out}/intel_belief/snapshots_{learned|first|safe}.png", to: docs/learning/lomo_intel_belief_explore.png}
  - {from: "{out}/intel_belief/snapshots_frontier_cost.png", to: docs/learning/lomo_intel_belief_frontier_cost.png}
