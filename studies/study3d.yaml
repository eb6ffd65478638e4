about: >
  The 3D study (docs/STUDY3D.md): train ExpLOre on generated office desks with the paper's 3D setting
  (configs/paper3d_office_desk.yaml: T = 10, B = 12 m, |A| = 50, N = 10, 100 training desks) and
  evaluate it against every heuristic, random, greedy, the hallucinating oracle and the oracle on
  unseen desks and on real tabletop scans (configs/real3d_scans.yaml, fetched by
  scripts/fetch-test-data.sh); with a TUM fr1/desk download in data/rgbd_dataset_freiburg1_desk also on
  that recording (without the hallucinating oracle). Every evaluation is on the test split, a test look
  made once (finished once its report.md, written last, is there). Its training's peak memory is in
  models/README.md (paper3d_office_desk) and docs/PERFORMANCE.md.
out: out/study3d
vars:
  policies: "{heuristics},random,greedy,oracle"
  model: "explore:{out}/office_desk/train/model.bin"
runs:
  - name: fetch-test-data
    command: {argv: [scripts/fetch-test-data.sh]}
  - name: office_desk/train
    train: {config: configs/paper3d_office_desk.yaml}
  - name: office_desk/test_desks
    done: report.md
    eval: {config: configs/paper3d_office_desk.yaml, split: test, html: true,
           policies: "{policies},hallucinating_oracle,{model}"}
  - name: office_desk/test_scans
    done: report.md
    needs: .cache/data/pcl/table_scene_lms400.pcd
    eval: {config: configs/real3d_scans.yaml, split: test, html: true,
           set: {hallucinating_oracle.prior: paper3d_office_desk.yaml}, policies: "{policies},hallucinating_oracle,{model}"}
  - name: office_desk/test_tum
    done: report.md
    needs: data/rgbd_dataset_freiburg1_desk
    eval: {config: configs/real3d_tum_fr1_desk.yaml, split: test, html: true, policies: "{policies},{model}"}
tables:
  - script: studies/tables/reproduction_table.py
    args: ["{out}"]
    to: "{out}/results.md"
  - script: studies/tables/reproduction_table.py
    args: ["{out}"]
    to: docs/study3d/results.md
copies:
  - for: {sub: test_desks test_scans test_tum}
    from: "{out}/office_desk/{sub}/curves.png"
    to: "docs/study3d/{sub}_curves.png"
    optional: true
  - for: {sub: test_desks test_scans test_tum, p: occlusion_aware average_entropy oracle}
    from: "{out}/office_desk/{sub}/snapshots_{p}.png"
    to: "docs/study3d/{sub}_snapshots_{p}.png"
    optional: true
  - for: {sub: test_desks test_scans test_tum}
    from: "{out}/office_desk/{sub}/snapshots_explore_*.png"
    to: "docs/study3d/{sub}_snapshots_explore.png"
    optional: true
