about: >
  Which oracle planner the training labels should use (issue 29, items 4 and 5): each preset trained
  twice from the same train stream, once with the labels' oracle as evaluated (train.oracle.local_search:
  best, the family [1, 0] with local search on its best plan) and once without local search (none, which
  meets the training-time target), then both models compared on the dev split beside every heuristic at
  the preset's tuned λ. Each training is one uninterrupted run, timed whole: /usr/bin/time -v's record
  is PRESET/LS.time and the commit of the binary PRESET/LS.commit, so that the chosen run can be
  shipped as it is. Other presets: --var "presets=NAME NAME".
out: out/label-planner
vars:
  presets: paper2d_block_world paper2d_poisson_disks
runs:
  - name: "{preset}/{ls}"
    for: {preset: "{presets}", ls: [none, best]}
    timed: "{out}/{preset}/{ls}.time"
    train: {config: "configs/{preset}.yaml", set: {train.oracle.local_search: "{ls}"}}
  - name: "{preset}/dev"
    for: {preset: "{presets}"}
    eval: {config: "configs/{preset}.yaml",
           policies: "{heuristics},random,explore:{out}/{preset}/none/model.bin,explore:{out}/{preset}/best/model.bin"}
tables:
  - script: studies/tables/label_planner_table.py
    args: ["{out}", "*{presets}"]
    to: docs/learning/label_planner.md
