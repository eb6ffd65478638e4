about: >
  Travel planned on the robot's belief against travel planned on the true floor plan, on the three real
  SLAM maps of ../shared/data/maps2d (docs/LEARNING.md, "Travel on the belief"): the shipped real-map
  model, every heuristic and both frontier baselines, dev node sets, the problem of
  configs/real2d_maps.yaml with geodesic travel, once with travel.known: truth and once with
  travel.known: belief; then the dev split of configs/real2d_train.yaml (generated buildings) with
  belief travel. Also copies the model's snapshots on Intel with belief travel into docs/learning.
  Variables: model (the learned model; several side by side: --var model=A,B --var
  learned=explore:A,explore:B, the first one's snapshots copied), node_sets (per map, default 10).
out: out/belief-travel
vars:
  model: models/real2d.bin
  node_sets: 10
  maps: ../shared/data/maps2d
  learned: "explore:{model}"
  policies: "{heuristics},frontier_nearest,frontier_cost,random,{learned}"
runs:
  - name: "{map}_{known}"
    for: {map: [intel, aces, csail], known: [truth, belief]}
    needs: "{maps}/intel.pgm"
    eval: {config: configs/real2d_maps.yaml, policies: "{policies}",
           set: {world.maps: "[{maps}/{map}.pgm]", travel.cost: geodesic, travel.known: "{known}", eval.node_sets: "{node_sets}"}}
  - name: buildings_belief
    eval: {config: configs/real2d_train.yaml, set: {travel.known: belief}, policies: "{policies}"}
tables:
  - script: studies/tables/belief_travel_table.py
    args: ["{out}", "{model}", "*{evals}"]
    to: docs/learning/belief_travel.md
copies:
  - from: "{out}/intel_belief/snapshots_{learned|first|safe}.png"
    to: docs/learning/belief_travel_intel_explore.png
