about: >
  Which labels the real-map learner should imitate, now that the oracle is a ceiling (issue 29): the
  preset configs/real2d_train.yaml with the learner's own roll-outs (train.rollout: learner, ExpLOre-API)
  against the same preset with the oracle's roll-outs (train.rollout: oracle, the paper's ExpLOre, the
  preset's choice since this study), both trained on the train stream and compared on the dev split
  only: the generated buildings of the preset and the shared SLAM maps with geodesic travel (routes
  planned on the true floor plan, and on the robot's belief), beside every heuristic at the preset's
  tuned λ. Without ../shared/data/maps2d the maps rows are left out.
out: out/real2d-label-source
vars:
  policies: "{heuristics},random,oracle,explore:{out}/learner/model.bin,explore:{out}/oracle/model.bin"
runs:
  - name: "{source}"
    for: {source: [learner, oracle]}
    train: {config: configs/real2d_train.yaml, set: {train.rollout: "{source}"}}
  - name: dev_buildings
    eval: {config: configs/real2d_train.yaml, policies: "{policies}"}
  - name: dev_maps
    needs: ../shared/data/maps2d/intel.pgm
    eval: {config: configs/real2d_maps.yaml, set: {travel.cost: geodesic, travel.known: truth}, policies: "{policies}"}
  - name: dev_maps_belief
    needs: ../shared/data/maps2d/intel.pgm
    eval: {config: configs/real2d_maps.yaml, set: {travel.cost: geodesic, travel.known: belief}, policies: "{policies}"}
tables:
  - script: studies/tables/label_source_table.py
    args: ["{out}", "*{evals}"]
    to: docs/learning/label_source.md
