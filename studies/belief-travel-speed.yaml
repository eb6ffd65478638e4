about: >
  Belief travel against truth travel, evaluation wall time (docs/perf/belief_travel_speed.md, issue 30's
  target: belief at most 2x truth): `explore eval --config configs/real2d_maps.yaml` on one shared map
  (geodesic travel, `node_sets` dev node sets, 2 threads), every heuristic, both frontier baselines,
  random and explore:models/real2d.bin, once with travel.known: truth and once with belief, for each
  build, the builds alternated in every one of `rounds` rounds in one sitting (an A/B: the machine
  drifts). The builds: --var "builds=LABEL=BINARY LABEL=BINARY" (the first is the reference whose truth
  travel the others must equal). Timings: made again every time; run on an idle machine.
out: out/belief-travel-speed
vars:
  builds: "before=build/explore after=build/explore"
  rounds: "1 2 3"
  map: intel
  node_sets: 5
  maps: ../shared/data/maps2d
runs:
  - name: "{b|left}_{known}_{round}"
    for: {round: "{rounds}", b: "{builds}", known: [truth, belief]}
    needs: "{maps}/{map}.pgm"
    fresh: true
    timed: "{out}/{b|left}_{known}_{round}.time"
    eval: {config: configs/real2d_maps.yaml, binary: "{b|right}", threads: 2,
           policies: "{heuristics},frontier_nearest,frontier_cost,random,explore:models/real2d.bin",
           set: {world.maps: "[{maps}/{map}.pgm]", travel.cost: geodesic, travel.known: "{known}",
                 eval.node_sets: "{node_sets}"}}
tables:
  - script: studies/tables/belief_travel_speed_table.py
    each: {b: "{builds}"}
    args: ["{out}", "{map}", "{node_sets}", "{b|left}"]
    to: docs/perf/belief_travel_speed.md
