#!/usr/bin/env python3
"""Builds the Markdown results table of the 2D reproduction study from the results.json files that
studies/reproduce2d.yaml, studies/study3d.yaml and studies/study3d-rooms.yaml write: one section per dataset directory of OUT_DIR, each
holding train/ and test_*/ directories. Standard library only. Usage: reproduction_table.py OUT_DIR > table.md"""
import json
import math
import os
import sys

from models_table import algorithm as describe_learned  # one wording for every table

from models_table import HEURISTICS  # the six heuristics: one copy, in models_table.py
ORDER = HEURISTICS + ["random", "greedy", "hallucinating_oracle", "oracle", "explore"]


# Which committed config and command made each results.json (studies/reproduce2d.yaml, studies/study3d.yaml,
# studies/study3d-rooms.yaml).
CONFIGS = {ds: f"configs/paper2d_{ds}.yaml" for ds in ("parallel_lines", "periphery_blocks", "poisson_disks", "block_world")}
CONFIGS["real_maps"] = "configs/real2d_blocks_train.yaml (train), configs/real2d_maps.yaml (test_maps)"
CONFIGS["office_desk"] = "configs/paper3d_office_desk.yaml (train, test_desks), configs/real3d_scans.yaml (test_scans)"
CONFIGS["room3d_office"] = "configs/room3d_office.yaml (train, test_rooms)"
CONFIGS["room3d_construction_site"] = "configs/room3d_construction_site.yaml (train, test_rooms)"
COMMANDS = {"test_10x10": "scripts/study.py studies/reproduce2d.yaml (explore eval --split test)",
            "test_1x100": "scripts/study.py studies/reproduce2d.yaml (explore eval --split test --set eval.worlds=1 "
                          "--set eval.node_sets=100)",
            "test_maps": "scripts/study.py studies/reproduce2d.yaml (explore eval --split test, configs/real2d_maps.yaml)",
            "test_desks": "scripts/study.py studies/study3d.yaml (explore eval --split test)",
            "test_scans": "scripts/study.py studies/study3d.yaml (explore eval --split test, configs/real3d_scans.yaml)",
            "test_tum": "scripts/study.py studies/study3d.yaml (explore eval --split test, configs/real3d_tum_fr1_desk.yaml)",
            "test_rooms": "scripts/study.py studies/study3d-rooms.yaml (explore eval --split test)"}


def load(path):
    with open(path) as f:
        return json.load(f)


def short(name):
    return "explore" if name.startswith("explore:") else name


def t_quantile_975(df):
    """0.975 quantile of Student's t with df degrees of freedom (bisection on a Simpson-rule CDF)."""
    c = math.gamma((df + 1) / 2) / (math.sqrt(df * math.pi) * math.gamma(df / 2))
    pdf = lambda x: c * (1 + x * x / df) ** (-(df + 1) / 2)

    def cdf(x, n=2000):
        h = x / n
        area = pdf(0) + pdf(x) + sum((4 if i % 2 else 2) * pdf(i * h) for i in range(1, n))
        return 0.5 + area * h / 3

    lo, hi = 0.0, 20.0
    for _ in range(60):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if cdf(mid) < 0.975 else (lo, mid)
    return (lo + hi) / 2


def paired(a, b):
    """Mean of a - b over instances with its 95% Student-t interval."""
    d = [x - y for x, y in zip(a, b)]
    n = len(d)
    m = sum(d) / n
    sd = math.sqrt(sum((x - m) ** 2 for x in d) / (n - 1)) if n > 1 else 0.0
    h = t_quantile_975(n - 1) * sd / math.sqrt(n) if n > 1 else float("nan")
    return m, m - h, m + h


def table(results, title):
    pol = {short(k): v for k, v in results["policies"].items()}
    best_h = max((h for h in HEURISTICS if h in pol), key=lambda h: pol[h]["final"]["mean"])
    lines = [f"**{title}** ({results['instances']} instances, {results['wall_seconds']:.0f} s on "
             f"{results['threads']} threads)", "",
             "| policy | final reward | 95% CI | mean path (m) |", "|---|---|---|---|"]
    for name in ORDER:
        if name not in pol:
            continue
        # Every learned model its own row, named by its algorithm (two models both shorten to "explore").
        rows = [(k, v) for k, v in results["policies"].items() if short(k) == name]
        for key, p in rows:
            lo, hi = p["final"]["ci95"]
            mark = " (best heuristic)" if name == best_h else ""
            label = f"**{name}**: {algorithm(results['policies'], key)}" if name == "explore" else name
            lines.append(f"| {label}{mark} | {p['final']['mean']:.3f} | [{lo:.3f}, {hi:.3f}] | "
                         f"{p['mean_path_length']:.{1 if p['mean_path_length'] < 100 else 0}f} |")
    split = results.get("split", "(not recorded: made before the dev/test protocol)")
    lines[0:0] = [f"Split: **{split}**. Config: `{results.get('_config_file', '?')}`; command: `{results.get('_command', '?')}`.", ""]
    learned = [k for k in results["policies"] if k.startswith("explore:")]
    if learned and "paired" in results["policies"][learned[0]]:
      for model in learned:
        # World-clustered paired CIs and gap shares, as explore eval computed them (docs/CONFIG.md).
        full = results["policies"][model]
        name = f"{short(model)} ({algorithm(results['policies'], model)})"
        d = full["paired"][[k for k in full["paired"] if short(k) == best_h][0]]
        lines += ["", f"Paired over the same instances, {name} minus {best_h}: {d['mean']:+.3f} "
                      f"[{d['ci95'][0]:+.3f}, {d['ci95'][1]:+.3f}] (95% CI, unit: {d['unit']}, {d['units']} units)."]
        others = [h for h in HEURISTICS if h in full["paired"]]
        beaten = [h for h in others if full["paired"][h]["ci95"][0] > 0]
        lines += [f"It is above {len(beaten)} of the {len(others)} heuristics beyond the paired 95% CI."]
        shares = results.get("gap_shares", {}).get(model, {})
        for ref, label in (("vs_hallucinating_oracle", "hallucinating oracle"), ("vs_oracle", "clairvoyant oracle")):
            g = shares.get(ref)
            if g is None:
                continue
            if not g["defined"]:
                lines += [f"Share of the gap from {best_h} to the {label} that it closes: n/a ({g['why']})."]
            else:
                lo, hi = (("unbounded" if x is None or abs(x) >= 1e8 else f"{x:+.3f}") for x in g["ci95"])
                lines += [f"Share of the gap from {best_h} to the {label} that it closes: {g['share']:+.3f} "
                          f"[{lo}, {hi}] (bootstrap over {g['units']} {g['unit']}s)."]
      if "hallucinating_oracle" in pol:
        hd = pol["hallucinating_oracle"]["paired"][best_h]
        lines += ["", f"Hallucinating oracle minus {best_h}: {hd['mean']:+.3f} [{hd['ci95'][0]:+.3f}, {hd['ci95'][1]:+.3f}]."]
    elif "explore" in pol and "oracle" in pol:
        e, h, o = (pol[n]["final"]["mean"] for n in ("explore", best_h, "oracle"))
        gap = (e - h) / (o - h) if o > h else float("nan")
        lines += ["", f"Fraction of the gap between the best heuristic ({best_h}) and the oracle that ExpLOre "
                      f"closes: {gap:+.3f} (a negative value would mean ExpLOre is below it)."]
        if all("final_per_instance" in pol[n] for n in ("explore", best_h)):
            m, lo, hi = paired(pol["explore"]["final_per_instance"], pol[best_h]["final_per_instance"])
            lines += ["", f"Paired over the same instances (unclustered), ExpLOre minus {best_h}: {m:+.3f} "
                          f"[{lo:+.3f}, {hi:+.3f}] (95% CI)."]
    return "\n".join(lines) + "\n"


def algorithm(pol, name):
    """Which learned algorithm a policy of results.json is (its `about`, since model format 5)."""
    return describe_learned(pol[name].get("about"))


def summary(out):
    """One row per dataset and test set: the numbers the claims in docs/REPRODUCTION.md rest on."""
    rows = ["### Summary (every test set of the study)", "",
            "| dataset | test set | split | learned algorithm | best heuristic | learned | learned - best heuristic [95% CI, unit] | "
            "hallucinating oracle | oracle | share of gap to hallucinating oracle | share of gap to oracle |",
            "|---|---|---|---|---|---|---|---|---|---|---|"]
    # An unbounded end is null (older results.json files wrote ±1e9).
    fmt_ci = lambda g: ("unbounded" if g is None or abs(g) >= 1e8 else f"{g:+.2f}")
    # What a test set is, where its name alone would mislead.
    what = {("real_maps", "test_10x10"): "test_10x10 (synthetic block worlds at SLAM-map scale, "
                                         "configs/real2d_blocks_train.yaml; not the real maps)"}
    for ds in sorted(os.listdir(out)):
        for sub in ("test_10x10", "test_1x100", "test_maps", "test_desks", "test_scans", "test_tum", "test_rooms"):
            rj = os.path.join(out, ds, sub, "results.json")
            if not os.path.exists(rj):
                continue
            r = load(rj)
            pol = r["policies"]
            learned = [k for k in pol if k.startswith("explore:")]
            if not learned or "paired" not in pol[learned[0]]:
                continue
            for model in learned:  # one row per learned algorithm of the test look
                e = pol[model]
                best_h = max((h for h in HEURISTICS if h in pol), key=lambda h: pol[h]["final"]["mean"])
                d = e["paired"][best_h]
                share = r.get("gap_shares", {}).get(model, {})
                cells = []
                for ref in ("vs_hallucinating_oracle", "vs_oracle"):
                    g = share.get(ref)
                    if g is None:
                        cells.append("-")
                    elif not g["defined"]:
                        cells.append(f"n/a ({g['why']})" if "why" in g else "n/a")
                    else:
                        cells.append(f"{g['share']:+.2f} [{fmt_ci(g['ci95'][0])}, {fmt_ci(g['ci95'][1])}]")
                ho = f"{pol['hallucinating_oracle']['final']['mean']:.3f}" if "hallucinating_oracle" in pol else "-"
                orc = f"{pol['oracle']['final']['mean']:.3f}" if "oracle" in pol else "-"
                rows.append(f"| {ds} | {what.get((ds, sub), sub)} | {r.get('split', '?')} | {algorithm(pol, model)} | "
                            f"{best_h} {pol[best_h]['final']['mean']:.3f} | "
                            f"{e['final']['mean']:.3f} | {d['mean']:+.3f} [{d['ci95'][0]:+.3f}, {d['ci95'][1]:+.3f}, "
                            f"{d['unit']}] | {ho} | {orc} | {cells[0]} | {cells[1]} |")
    return "\n".join(rows) + "\n"


def commits(out):
    """The commits of the builds that made the results.json files under `out` (their test_looks record;
    'unrecorded' for files written before explore logged its test looks)."""
    seen = {}
    for root, _dirs, files in os.walk(out):
        if "results.json" in files:
            r = load(os.path.join(root, "results.json"))
            c = r.get("test_looks", {}).get("commit", "unrecorded")
            seen[c] = seen.get(c, 0) + 1
    return ", ".join(f"{c} ({n} evaluation{'s' if n > 1 else ''})" for c, n in sorted(seen.items())) or "none"


def main():
    out = sys.argv[1]
    print("Generated by `studies/tables/reproduction_table.py` from the results.json files under " + out +
          " (`" + os.environ.get("STUDY_COMMAND", "scripts/study.py studies/NAME.yaml") + "`); the builds that made "
          "them: commit " + commits(out) + ".\n")
    print(summary(out))
    for ds in sorted(os.listdir(out)):
        base = os.path.join(out, ds)
        if not os.path.isdir(base) or not os.path.isdir(os.path.join(base, "train")):
            continue  # (transfer/ and sample_efficiency/ are studies/transfer2d.yaml's)
        print(f"### {ds}\n")
        tj = os.path.join(base, "train", "training.json")
        if os.path.exists(tj):
            t = load(tj)
            wall = sum(r["wall_seconds"] for r in t["iterations"])
            print(f"Training: {t['iterations_done']} iterations, {t['iterations'][-1]['data_points']} data points, "
                  f"{wall:.0f} s; best iteration {t['best_iteration']} (validation {t['best_validation']:.3f}).\n")
        for sub, title in (("test_10x10", "10 unseen worlds x 10 node sets"),
                           ("test_1x100", "1 unseen world x 100 node sets (the paper's test)"),
                           ("test_maps", "real SLAM maps (Intel, ACES, CSAIL) x 10 node sets"),
                           ("test_desks", "unseen office desks (10 worlds x 5 node sets)"),
                           ("test_scans", "real tabletop scans (3 scans x 10 node sets)"),
                           ("test_tum", "real RGB-D recording (TUM fr1/desk)"),
                           ("test_rooms", "unseen worlds of the preset (10 worlds x 5 node sets)")):
            rj = os.path.join(base, sub, "results.json")
            if os.path.exists(rj):
                r = load(rj)
                r["_config_file"] = CONFIGS.get(ds, "?")
                r["_command"] = COMMANDS.get(sub, "?")
                print(table(r, title))


if __name__ == "__main__":
    main()
