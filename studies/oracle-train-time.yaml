about: >
  Training time by oracle planner (docs/oracle/train_time.md, issue 29's training-time target):
  `explore train` of `config` for `iterations` iterations on `threads` threads with each planner (GCB
  alone, the pair [1, 0], the default with local search), the planners alternated in every round in one
  sitting; with --var base_bin=BINARY also the default planner and GCB alone of an earlier build,
  named --var "base_name=..." (the target is a ratio to that build's GCB alone). Wall and user CPU seconds from /usr/bin/time -v, the ratio to GCB alone in the
  same round. Timings: made again every time; run on an idle machine.
out: out/oracle-train-time
vars:
  config: configs/paper2d_periphery_blocks.yaml
  iterations: 10
  rounds: "1 2"
  threads: 2
  base_bin: ""
  base_name: "baseline build"
lists:
  variants: &variants
    - {variant: gcb, exponents: "[1]", ls: none, vbin: "{bin}"}
    - {variant: pair, exponents: "[1,0]", ls: none, vbin: "{bin}"}
    - {variant: default, exponents: "[1,0]", ls: best, vbin: "{bin}"}
    - {variant: base, exponents: "[1,0]", ls: best, vbin: "{base_bin}"}   # left out without base_bin
    - {variant: base_gcb, exponents: "[1]", ls: none, vbin: "{base_bin}"}  # the earlier build's GCB alone
runs:
  - name: "{variant}_{round}"
    for: {round: "{rounds}", v: *variants}
    when: "{vbin}"
    fresh: true
    out: "{out}/{variant}_{round}/run"
    timed: "{out}/{variant}_{round}/time.txt"
    train: {config: "{config}", binary: "{vbin}", threads: "{threads}",
            set: {train.iterations: "{iterations}", oracle.exponents: "{exponents}", oracle.local_search: "{ls}"}}
tables:
  - script: studies/tables/train_time_table.py
    each: {v: *variants}
    args: ["{out}", "{config}", "{iterations}", "{threads}", "{rounds}", "{base_name}", "{variant}|{exponents}|{ls}"]
    to: docs/oracle/train_time.md
