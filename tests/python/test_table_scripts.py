"""The generated-table scripts behind docs/baselines/, docs/oracle/, docs/learning/ and docs/PERFORMANCE.md (scripts/bench_table.py;
studies/tables/oracle_table.py, lomo_table.py, lambda_table.py, frontier_table.py, ablation_table.py, label_planner_table.py, belief_travel_table.py, hallucination_table.py, within_state_variance.py, reproduction_table.py) on small
results.json files made here: the λ and the frontier scales chosen are the dev mean's argmax, a preset block
is replaced, not appended twice, the ceiling verdict follows the issue's rule, time records are read as
/usr/bin/time -v writes them, and models are named by what they are."""
import json
import os
import subprocess
import sys

SOURCE = os.environ.get("EXPLORE_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
SCRIPTS = os.path.join(SOURCE, "scripts")
TABLES = os.path.join(SOURCE, "studies", "tables")  # the tables of scripts/study.py's studies
HEURISTICS = ["average_entropy", "occlusion_aware", "unobserved_voxel", "rear_side_voxel", "rear_side_entropy",
              "proximity_count"]


def write_results(path, split, policies, worlds=None, config=None):
    os.makedirs(path, exist_ok=True)
    doc = {"split": split, "instances": len(next(iter(policies.values()))), "config": config or {}, "policies": {}}
    for name, finals in policies.items():
        mean = sum(finals) / len(finals)
        doc["policies"][name] = {"final": {"mean": mean, "ci95": [mean - 0.01, mean + 0.01]},
                                 "final_per_instance": finals, "paired": {}}
    for a in policies:
        for b in policies:
            if a != b:
                d = sum(x - y for x, y in zip(policies[a], policies[b])) / len(policies[a])
                doc["policies"][a]["paired"][b] = {"mean": d, "ci95": [d - 0.01, d + 0.01], "unit": "world"}
    with open(os.path.join(path, "results.json"), "w") as f:
        json.dump(doc, f)


def run(*args):
    return subprocess.run([sys.executable, *args], capture_output=True, text=True, check=True, cwd=SOURCE).stdout


def test_lambda_table_chooses_the_dev_argmax_and_rewrites_its_block(tmp_path):
    runs = []
    for lam, best in ((0, "proximity_count"), (0.1, "average_entropy"), (1, "average_entropy")):
        policies = {h: [0.1 + (0.05 if h == best else 0.0) + 0.01 * lam] * 2 for h in HEURISTICS}
        d = tmp_path / f"lambda_{lam}"
        write_results(str(d), "dev", policies)
        runs.append(str(d))
    table = run(os.path.join(TABLES, "lambda_table.py"), "demo", "configs/demo.yaml", *runs)
    assert "| proximity_count | **0.1500** |" in table  # λ = 0 wins for proximity_count
    assert "| average_entropy |" in table and "| 1 (grid's largest) |" in table
    config = tmp_path / "demo.yaml"
    config.write_text("seed: 1\nbudget: 10\n")
    for _ in range(2):  # a second run replaces the block
        run(os.path.join(TABLES, "lambda_table.py"), "--write", str(config), "demo", "configs/demo.yaml", *runs)
    text = config.read_text()
    assert text.count("\nlambdas:\n") == 1 and text.count("# on demo's dev split") == 1
    assert "  proximity_count: 0\n" in text and "  average_entropy: 1\n" in text
    assert text.startswith("seed: 1\nbudget: 10\n")
    # A block written while scripts/tune-lambda.sh made them is replaced too, not kept beside the new one.
    config.write_text("seed: 1\n\n# lambdas: each heuristic's λ, chosen on dev by scripts/tune-lambda.sh\n"
                      "# on demo's dev split (docs/baselines/lambda_demo.md).\nlambdas:\n  average_entropy: 3\n")
    run(os.path.join(TABLES, "lambda_table.py"), "--write", str(config), "demo", "configs/demo.yaml", *runs)
    text = config.read_text()
    assert text.count("\nlambdas:\n") == 1 and "scripts/tune-lambda.sh" not in text
    assert "chosen on dev by studies/tune-lambda.yaml" in text and "  average_entropy: 1\n" in text


def test_lambda_table_refuses_a_test_split(tmp_path):
    d = tmp_path / "lambda_0.1"
    write_results(str(d), "test", {h: [0.1, 0.2] for h in HEURISTICS})
    r = subprocess.run([sys.executable, os.path.join(TABLES, "lambda_table.py"), "demo", "c.yaml", str(d)],
                       capture_output=True, text=True, cwd=SOURCE)
    assert r.returncode != 0 and "tuned on dev only" in r.stderr


def test_ceiling_verdict_counts_ties_within_1e9(tmp_path):
    base = {h: [0.2, 0.2, 0.2] for h in HEURISTICS}
    # Equal coverage summed in another order differs in the last bits: a tie, not a loss.
    write_results(str(tmp_path / "ceiling" / "tie"), "dev",
                  dict(base, random=[0.1] * 3, greedy=[0.5, 1.0000000000000002, 0.5], oracle=[0.6, 1.0, 0.6],
                       oracle_open_loop=[0.6, 1.0, 0.6]))
    write_results(str(tmp_path / "ceiling" / "below"), "dev",
                  dict(base, random=[0.1] * 3, greedy=[0.5, 0.9, 0.5], oracle=[0.6, 0.8, 0.4],
                       oracle_open_loop=[0.6, 0.8, 0.4]))
    (tmp_path / "commit").write_text("abc\n")
    table = run(os.path.join(TABLES, "oracle_table.py"), "ceiling", str(tmp_path / "ceiling"))
    rows = {line.split("|")[1].strip(): line for line in table.splitlines() if line.startswith("| tie") or line.startswith("| below")}
    assert rows["tie"].rstrip().endswith("| met |") and "3 of 3 (100%)" in rows["tie"]
    assert "**not met**" in rows["below"] and "1 of 3 (33%)" in rows["below"]


def test_label_planner_table_reads_time_records_and_marks_a_ci_that_excludes_0(tmp_path):
    out = tmp_path / "lp"
    none, best = f"explore:{out}/demo/none/model.bin", f"explore:{out}/demo/best/model.bin"
    write_results(str(out / "demo" / "dev"), "dev",
                  dict({h: [0.1, 0.1] for h in HEURISTICS}, random=[0.0, 0.0], **{none: [0.2, 0.2], best: [0.3, 0.3]}))
    (out / "demo" / "none.time").write_text("\tElapsed (wall clock) time (h:mm:ss or m:ss): 4:03.50\n")
    (out / "demo" / "best.time").write_text("\tElapsed (wall clock) time (h:mm:ss or m:ss): 1:02:00\n")
    table = run(os.path.join(TABLES, "label_planner_table.py"), str(out), "demo")
    row = next(line for line in table.splitlines() if line.startswith("| demo |"))
    assert "| 0.2000 | 0.3000 | **+0.1000 [+0.0900, +0.1100] (world)** |" in row
    assert row.rstrip().endswith("| 244 / 3720 |")
    (out / "demo" / "best.time").write_text("no record\n")
    r = subprocess.run([sys.executable, os.path.join(TABLES, "label_planner_table.py"), str(out), "demo"],
                       capture_output=True, text=True, cwd=SOURCE)
    assert r.returncode != 0 and "best.time" in r.stderr


def test_frontier_table_chooses_the_dev_argmax_and_writes_its_block_once(tmp_path):
    runs = []
    for gain in (0.3, 1, 3):
        for goal in ("centroid", "closest"):
            d = tmp_path / f"gain_{gain:g}_goal_{goal}"
            best = gain == 1 and goal == "closest"
            write_results(str(d), "dev", {"frontier_cost": [0.3 if best else 0.1 + 0.01 * gain] * 2})
            runs.append(str(d))
    table = run(os.path.join(TABLES, "frontier_table.py"), "demo", "configs/demo.yaml", *runs)
    assert "| 1 | 0.1100 | **0.3000** |" in table and "largest gain_scale" not in table
    config = tmp_path / "demo.yaml"
    config.write_text("seed: 1\nlambdas:\n  average_entropy: 0.1\n")
    for _ in range(2):  # a second run replaces the block
        run(os.path.join(TABLES, "frontier_table.py"), "--write", str(config), "demo", "configs/demo.yaml", *runs)
    text = config.read_text()
    assert text.count("\nfrontier:\n") == 1 and text.endswith("frontier:\n  gain_scale: 1\n  goal: closest\n")
    assert text.startswith("seed: 1\nlambdas:\n  average_entropy: 0.1\n")
    r = subprocess.run([sys.executable, os.path.join(TABLES, "frontier_table.py"), "demo", "c.yaml",
                        str(tmp_path / "wrongly_named")], capture_output=True, text=True, cwd=SOURCE)
    assert r.returncode != 0 and "gain_G_goal_X" in r.stderr


def test_lomo_table_gives_every_model_its_row_on_the_same_folds(tmp_path):
    a, b = "explore:m/a.bin", "explore:m/b.bin"
    for fold in ("intel", "aces"):
        policies = dict({h: [0.1, 0.1] for h in HEURISTICS}, frontier_nearest=[0.1, 0.1], frontier_cost=[0.25, 0.25],
                        random=[0.0, 0.0], **{a: [0.3, 0.3], b: [0.2, 0.2]})
        write_results(str(tmp_path / fold), "test", policies, config={"budget": 150})
        path = tmp_path / fold / "results.json"
        doc = json.loads(path.read_text())
        for p in doc["policies"].values():
            p["mean_path_length"] = 100.0  # no mean_budget_share or stranded: results.json before they were
        doc["policies"][a]["about"] = {"algorithm": "ExpLOre"}
        doc["policies"][b]["about"] = {"algorithm": "ExpLOre-API"}
        doc["test_looks"] = {"count": 1, "commit": "abc123" if fold == "intel" else "def456+dirty"}
        path.write_text(json.dumps(doc))
    table = run(os.path.join(TABLES, "lomo_table.py"), str(tmp_path), "m/a.bin,m/b.bin", "intel", "aces")
    assert "Built at commit abc123 (intel); def456+dirty (aces)" in table  # each test look's build
    rows = [line for line in table.splitlines() if line.startswith("| intel |") or line.startswith("| aces |")]
    assert sum("| ExpLOre |" in r for r in rows) == 2 and sum("| ExpLOre-API |" in r for r in rows) == 2
    assert "frontier_cost" in table
    # b is below frontier_cost (0.2 < 0.25), so it is above every baseline on no fold; a on both.
    assert "(`m/a.bin`) is above every baseline with a paired CI above 0 on 2 of 2 folds" in table
    assert "(`m/b.bin`) is above every baseline with a paired CI above 0 on 0 of 2 folds" in table
    assert "| intel | 67% (0) |" in table  # 100 m of the budget of 150, truth travel: never stranded
    # Over the maps, one baseline for both folds: frontier_cost, and a − it = 0.05 on all 4 instances.
    assert "| intel, aces | 4 | frontier_cost | 0.2500 | **+0.0500 [+0.0500, +0.0500]** | -0.0500" in table


def test_lomo_table_counts_stranded_robots_with_belief_travel(tmp_path):
    a = "explore:m/a.bin"
    for fold in ("intel_belief", "aces_belief"):
        policies = dict({h: [0.1, 0.2] for h in HEURISTICS + ["frontier_nearest", "frontier_cost", "random"]},
                        **{a: [0.3, 0.1]})
        write_results(str(tmp_path / fold), "test", policies, config={"budget": 150, "travel": {"known": "belief"}})
        path = tmp_path / fold / "results.json"
        doc = json.loads(path.read_text())
        for p in doc["policies"].values():
            p.update(mean_path_length=75.0, mean_budget_share=0.5, stranded=1)
        path.write_text(json.dumps(doc))
    table = run(os.path.join(TABLES, "lomo_table.py"), str(tmp_path), "m/a.bin", "intel_belief", "aces_belief")
    assert "| intel_belief | 50% (1) |" in table
    assert "| intel_belief, aces_belief | 4 | average_entropy |" in table  # ties: the first baseline


def test_belief_travel_table_names_each_model_by_the_travel_it_was_trained_with(tmp_path):
    trained = tmp_path / "train"
    trained.mkdir()
    (trained / "config.json").write_text(json.dumps({"travel": {"cost": "geodesic", "known": "belief"}}))
    a, b = "explore:m/shipped.bin", f"explore:{trained}/model.bin"
    for name in ("intel_truth", "intel_belief"):
        policies = dict({h: [0.1, 0.1] for h in HEURISTICS}, frontier_nearest=[0.1, 0.1], frontier_cost=[0.15, 0.15],
                        random=[0.0, 0.0], **{a: [0.2, 0.2], b: [0.25, 0.25]})
        write_results(str(tmp_path / name), "dev", policies)
        path = tmp_path / name / "results.json"
        doc = json.loads(path.read_text())
        doc["wall_seconds"] = 1.0
        for p in doc["policies"].values():
            p.update(mean_path_length=100.0, stranded=0)
        doc["policies"][a]["about"] = doc["policies"][b]["about"] = {"algorithm": "ExpLOre"}
        path.write_text(json.dumps(doc))
    table = run(os.path.join(TABLES, "belief_travel_table.py"), str(tmp_path), f"m/shipped.bin,{trained}/model.bin",
                "intel_truth", "intel_belief")
    assert "| intel | belief | 2 | ExpLOre, trained with belief travel | 0.2500 | frontier_cost |" in table
    assert "| intel | belief | 2 | ExpLOre | 0.2000 | frontier_cost |" in table
    assert "| intel | belief | **+0.0500 [+0.0400, +0.0600]** |" in table  # the second model minus the first


def test_hallucination_table_names_each_posterior_and_reads_its_diagnostics(tmp_path):
    ds = tmp_path / "demo"
    refs = {h: [0.10, 0.12, 0.11, 0.13] for h in HEURISTICS}
    refs["proximity_count"] = [0.20, 0.22, 0.21, 0.23]
    refs["explore:models/demo.bin"] = [0.30, 0.32, 0.31, 0.33]
    write_results(str(ds / "references"), "dev", refs, config={"eval": {"node_sets": 2}})
    for variant, finals, ess in (("reweight_K64", [0.15, 0.17, 0.16, 0.18], [50.0, 3.0, 2.0, 1.0, 1.0]),
                                 ("composite_K16", [0.40, 0.42, 0.41, 0.43], [16.0] * 5)):
        write_results(str(ds / variant), "dev", {"hallucinating_oracle": finals})
        with open(ds / variant / "episodes.jsonl", "w") as f:
            for _ in range(4):
                f.write(json.dumps({"policy": "hallucinating_oracle",
                                    "diagnostics": {"ess": ess, "posterior_log_loss": [0.2] * 5}}) + "\n")
    table = run(os.path.join(TABLES, "hallucination_table.py"), str(tmp_path))
    assert "| minus proximity_count (paired) | minus ExpLOre (paired) |" in table
    assert "| ExpLOre | 0.315 |" in table and "| proximity_count (best heuristic) | 0.215 |" in table
    composite = next(l for l in table.splitlines() if l.startswith("| hallucinating_oracle composite, K = 16 |"))
    assert ("| +0.200 [+0.200, +0.200] | +0.100 [+0.100, +0.100] | +0.250 [+0.250, +0.250] | 16.0 / 16.0 / 16.0 "
            "| 0.200 / 0.200 / 0.200 |") in composite
    assert "| 50.0 / 1.0 / 1.0 |" in table  # reweight's collapse, read from its episodes
    assert table.index("| hallucinating_oracle composite, K = 16") < table.index("| hallucinating_oracle reweight, K = 64")


def test_the_tables_heuristics_are_the_registrys():
    binary = os.environ.get("EXPLORE_BINARY")
    if not binary:
        import pytest
        pytest.skip("EXPLORE_BINARY is not set (ctest sets it)")
    listed = subprocess.run([binary, "policies", "--kind", "heuristic", "--comma"], capture_output=True, text=True,
                            check=True).stdout.strip().split(",")
    sys.path.insert(0, TABLES)
    from models_table import HEURISTICS as tables
    assert tables == listed == HEURISTICS


def test_bench_table_pastes_a_committed_scripts_table_and_refuses_other_scripts(tmp_path):
    page = tmp_path / "page.md"
    block = ('<!-- bench-script script="studies/tables/python_env_table.py" args="docs/perf/python_env.jsonl" -->\n'
             "stale\n<!-- /bench-script -->\n")
    page.write_text("# Page\n\n" + block)
    run(os.path.join(SCRIPTS, "bench_table.py"), "--update", str(page))
    once = page.read_text()
    expected = run(os.path.join(TABLES, "python_env_table.py"), "docs/perf/python_env.jsonl").rstrip("\n")
    assert "stale" not in once and expected in once and once.endswith("<!-- /bench-script -->\n")
    run(os.path.join(SCRIPTS, "bench_table.py"), "--update", str(page))
    assert page.read_text() == once  # a second update changes nothing
    page.write_text(block.replace("studies/tables/python_env_table.py", "/tmp/elsewhere.py"))
    r = subprocess.run([sys.executable, os.path.join(SCRIPTS, "bench_table.py"), "--update", str(page)],
                       capture_output=True, text=True, cwd=SOURCE)
    assert r.returncode != 0 and "directly under studies/tables/" in (r.stderr + r.stdout)


def test_ablation_table_compares_with_the_best_baseline_frontier_included_and_names_its_commit(tmp_path):
    out = tmp_path / "ablate"
    models = {v: f"explore:{out}/{v}/train/model.bin" for v in ("preset", "states")}
    finals = {"average_entropy": [0.20, 0.22], "frontier_cost": [0.25, 0.27], models["preset"]: [0.30, 0.32],
              models["states"]: [0.28, 0.29]}
    write_results(str(out / "dev"), "dev", finals, config={"budget": 150, "eval": {"worlds": 2, "node_sets": 1}})
    doc = json.loads((out / "dev" / "results.json").read_text())
    for p in doc["policies"].values():
        p["per_step"] = [0.1] * 30
        p["mean_path_length"] = 100.0
    (out / "dev" / "results.json").write_text(json.dumps(doc))
    (out / "commit").write_text("0123456789ab\n")
    table = run(os.path.join(TABLES, "ablation_table.py"), "--kind", "learner", str(out), "preset", "states")
    assert "at commit 0123456789ab" in table and "vs frontier_cost (best baseline)" in table
    assert "| preset | 0.3100 [0.3000, 0.3200] | - | +0.0500" in table
    assert "| states | 0.2850" in table and "| frontier_cost | 0.2600 |" in table


def test_within_state_variance_reads_the_dataset_format_the_trainer_writes(tmp_path):
    # Two states of three actions each: Q = state's level + the action's part, so the within-state share
    # of the variance is the actions' part over the total, and the feature 7 (distance / budget) that
    # drives the action's part correlates -1 with it.
    import struct
    rows = []
    for state, level in ((0, 0.5), (1, 0.1)):
        for action, part in enumerate((-0.02, 0.0, 0.02)):
            features = [0.0] * 20
            features[7] = -part
            rows.append(struct.pack("<20ffII", *features, level + part, 1, state))
    payload = struct.pack("<Q", len(rows)) + b"".join(rows)
    kind = b"dataset"
    blob = b"EXPLORE\x1a" + struct.pack("<I", len(kind)) + kind + struct.pack("<IQQ", 3, len(payload), 0) + payload
    (tmp_path / "dataset.bin").write_bytes(blob)
    out = run(os.path.join(TABLES, "within_state_variance.py"), str(tmp_path / "dataset.bin"))
    values = [0.5 + p for p in (-0.02, 0.0, 0.02)] + [0.1 + p for p in (-0.02, 0.0, 0.02)]
    mean = sum(values) / 6
    share = 4 * 0.02 ** 2 / sum((v - mean) ** 2 for v in values)
    assert "states with >= 2 labelled actions: 2; actions: 6" in out
    assert f"within-state share of the variance of Q: {share:.3f}" in out
    assert "   7 distance / budget        -1.000" in out
    # The page of docs/learning/within_state.md: the same analysis in a code block under the header.
    (tmp_path / "commit").write_text("abc123\n")
    page = run(os.path.join(TABLES, "within_state_variance.py"), "--doc", str(tmp_path))
    assert page.startswith("# How much of the oracle's Q depends on the action")
    assert "at commit\nabc123." in page and "studies/within-state-variance.yaml" in page
    assert page.endswith("```\n" + out + "```\n")


def test_reproduction_table_names_the_learned_algorithm_marks_undefined_gap_shares_and_the_commits(tmp_path):
    out = tmp_path / "reproduction"
    model = "explore:out/m/model.bin"
    finals = {"average_entropy": [0.20, 0.22], "proximity_count": [0.18, 0.19], "oracle": [0.90, 0.92],
              model: [0.30, 0.33]}
    write_results(str(out / "block_world" / "test_10x10"), "test", finals)
    rj = out / "block_world" / "test_10x10" / "results.json"
    doc = json.loads(rj.read_text())
    doc["policies"][model]["about"] = {"kind": "learned", "algorithm": "ExpLOre", "label_source": "oracle",
                                       "label": "advantage", "actions_per_state": "all",
                                       "regressor": "xgboost_boosted", "objective": "squared_error"}
    doc["gap_shares"] = {model: {"best_heuristic": "average_entropy",
                                 "vs_oracle": {"defined": False, "why": "fewer than 10 worlds"}}}
    doc["test_looks"] = {"count": 1, "commit": "0123456789ab"}
    rj.write_text(json.dumps(doc))
    table = run(os.path.join(TABLES, "reproduction_table.py"), str(out))
    assert "commit 0123456789ab (1 evaluation)" in table
    row = next(line for line in table.splitlines() if line.startswith("| block_world | test_10x10 |"))
    assert "ExpLOre (labels: oracle roll-outs, advantage, every action per state; xgboost_boosted, squared_error)" in row
    assert "average_entropy 0.210" in row and "| 0.315 |" in row
    assert row.rstrip().endswith("| - | n/a (fewer than 10 worlds) |")
