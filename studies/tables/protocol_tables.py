#!/usr/bin/env python3
"""Tables of studies/transfer2d.yaml from the results.json files under OUT_DIR (standard library only):
the cross-dataset transfer matrix and the sample-efficiency table, both on the test split.
Usage: protocol_tables.py OUT_DIR > docs/reproduction/transfer.md"""
import json
import os
import sys

COMMAND = os.environ.get("STUDY_COMMAND", "scripts/study.py studies/transfer2d.yaml")

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))  # the shared table helpers
from models_table import HEURISTICS  # noqa: E402 (the six heuristics: one copy, in scripts/models_table.py)
DATASETS = ["periphery_blocks", "parallel_lines", "poisson_disks", "block_world"]


def load(path):
    with open(path) as f:
        return json.load(f)


def trained_on(policy):
    """explore:out/reproduction/DS/train/model.bin -> DS."""
    parts = policy.split("/")
    return parts[-3] if len(parts) >= 3 else policy


def best_heuristic(results):
    pol = results["policies"]
    return max((h for h in HEURISTICS if h in pol), key=lambda h: pol[h]["final"]["mean"])


def transfer(out):
    lines = ["## Transfer: train on one dataset, test on every other", "",
             "Split: **test** (10 worlds x 10 node sets per test dataset, configs/paper2d_TEST.yaml). Command: "
             f"`{COMMAND}`. Cell: ExpLOre's final reward, then its paired difference to the test "
             "dataset's best heuristic with the 95% CI over worlds.", ""]
    tests = [d for d in DATASETS if os.path.exists(os.path.join(out, "transfer", "to_" + d, "results.json"))]
    if not tests:
        return "\n".join(lines + ["(no transfer runs found)"]) + "\n"
    lines += ["| trained on \\ tested on | " + " | ".join(tests) + " |", "|---" * (len(tests) + 1) + "|"]
    results = {t: load(os.path.join(out, "transfer", "to_" + t, "results.json")) for t in tests}
    best = {t: best_heuristic(results[t]) for t in tests}
    for train in DATASETS:
        cells = []
        for t in tests:
            pol = results[t]["policies"]
            name = next((p for p in pol if p.startswith("explore:") and trained_on(p) == train), None)
            if name is None:
                cells.append("-")
                continue
            d = pol[name]["paired"][best[t]]
            mark = "**" if train == t else ""
            cells.append(f"{mark}{pol[name]['final']['mean']:.3f}{mark} ({d['mean']:+.3f} [{d['ci95'][0]:+.3f}, {d['ci95'][1]:+.3f}])")
        lines.append(f"| {train} | " + " | ".join(cells) + " |")
    lines += ["| best heuristic | " + " | ".join(
        f"{best[t]} {results[t]['policies'][best[t]]['final']['mean']:.3f}" for t in tests) + " |"]
    return "\n".join(lines) + "\n"


def sample_efficiency(out):
    base = os.path.join(out, "sample_efficiency")
    lines = ["## Sample efficiency on periphery_blocks", "",
             f"Split: **test** (10 x 10, configs/paper2d_periphery_blocks.yaml). Command: `{COMMAND}`. "
             "pi_{i+1} is the model trained after iteration i (models/iter_i.model); labels = oracle Q labels "
             "aggregated by then (training.json). ExpLOre = today's defaults; Algorithm 1 as printed = one "
             "random action per state, raw Q, re-planning oracle, dlib forest.", ""]
    runs = {"defaults": os.path.join(out, "periphery_blocks", "train"), "as_printed": os.path.join(base, "as_printed")}
    labels = {}
    for run, d in runs.items():
        tj = os.path.join(d, "training.json")
        if os.path.exists(tj):
            labels[run] = {r["iteration"]: r["data_points"] for r in load(tj)["iterations"]}
    ref = os.path.join(out, "periphery_blocks", "test_10x10", "results.json")
    if os.path.exists(ref):
        r = load(ref)
        h = best_heuristic(r)
        lines += [f"Reference on the same instances: best heuristic {h} {r['policies'][h]['final']['mean']:.3f}"
                  + (f", hallucinating oracle {r['policies']['hallucinating_oracle']['final']['mean']:.3f}"
                     if "hallucinating_oracle" in r["policies"] else "") + ".", ""]
    lines += ["| iteration i | ExpLOre labels | ExpLOre test reward [95% CI] | as printed: labels | as printed: test reward [95% CI] |",
              "|---|---|---|---|---|"]
    for i in (1, 2, 3, 5, 10, 20, 30, 50, 100):
        row = [str(i)]
        any_run = False
        for run in ("defaults", "as_printed"):
            rj = os.path.join(base, f"{run}_iter_{i:03d}", "results.json")
            if not os.path.exists(rj):
                row += ["-", "-"]
                continue
            any_run = True
            p = next(iter(load(rj)["policies"].values()))
            lo, hi = p["final"]["ci95"]
            row += [str(labels.get(run, {}).get(i, "?")), f"{p['final']['mean']:.3f} [{lo:.3f}, {hi:.3f}]"]
        if any_run:
            lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines) + "\n"


def main():
    out = sys.argv[1]
    print("# Transfer and sample efficiency (generated by studies/tables/protocol_tables.py)\n")
    print(transfer(out))
    print(sample_efficiency(out))


if __name__ == "__main__":
    main()
