#!/usr/bin/env python3
"""Groups a profile by stage of the pipeline: ray casting, belief updates, information gain and
features, oracle, regressor training, regressor prediction, memory copies, the rest.

Input: the text of `callgrind_annotate --inclusive=no` (instruction counts, exact and repeatable) or of
`perf report --stdio --no-children --sort symbol` (sampled self time). Prints a Markdown table with
each stage's share, then the top functions. Usage: profile_table.py FILE [TOP=12]."""
import re
import sys

# First matching pattern wins (order matters: xgboost prediction before xgboost training).
STAGES = [
    ("ray casting (laser / camera views, traversal)",
     r"compute_laser_view|compute_camera_view|compute_node_view|traverse_ray|collect_measured_cells|pixel_direction|sample_nodes|build_instance"),
    ("belief updates", r"EvidenceGrid::(integrate|update)|binary_entropy|__ieee754_(exp|log)|__exp1|\b(exp|log)\b"),
    ("information gain and features", r"evaluate_gain|compute_features|Episode::gain|HeuristicPolicy"),
    ("oracle (GCB route search, coverage)",
     r"plan_gcb|cheapest_insertion|two_opt|oracle_rollout_gain|oracle_q_label|marginal|cover\b|CoverageTracker|path_length"),
    ("regressor prediction", r"[Pp]redict|RegTree::GetLeaf|GetNext|FVec|XGBoosterPredict|QModel::predict"),
    ("regressor training",
     r"xgboost|dlib|GHist|Histogram|UpdateTree|BuildHist|Quantile|SketchContainer|omp|gomp|GOMP|QModel::train"),
    ("memory copies and allocation", r"memmove|memcpy|memset|malloc|_int_free|free\b|operator new|operator delete|realloc|cfree"),
    ("kernel (page faults, I/O)", r"^\[k\]"),
]

def parse(lines):
    rows = []
    for line in lines:
        m = re.match(r"\s*([\d,]+)\s+\(\s*([\d.]+)%\)\s+(.*)$", line)  # callgrind_annotate: "N (p%)  file:function"
        if m:
            if "PROGRAM TOTALS" not in m.group(3):
                rows.append((float(m.group(2)), re.sub(r"^(\?\?\?|[^\s:]+\.[A-Za-z+]+):", "", m.group(3).strip())))
            continue
        m = re.match(r"\s*([\d.]+)%\s+\S+\s+\[[.k]\]\s+(.*)$", line)  # perf (with a comm/dso column)
        if not m:
            m = re.match(r"\s*([\d.]+)%\s+\[[.k]\]\s+(.*)$", line)
        if m:
            kernel = "[k]" in line.split("%", 1)[1][:40]
            rows.append((float(m.group(1)), ("[k] " if kernel else "") + m.group(2).strip()))
    return rows

def stage_of(symbol):
    for name, pattern in STAGES:
        if re.search(pattern, symbol):
            return name
    return "other"

def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    top = int(sys.argv[2]) if len(sys.argv) > 2 else 12
    with open(sys.argv[1], errors="replace") as f:
        rows = parse(f)
    if not rows:
        sys.exit(f"profile_table: {sys.argv[1]}: no profile rows recognised")
    total = sum(p for p, _ in rows)
    shares = {}
    for p, sym in rows:
        shares[stage_of(sym)] = shares.get(stage_of(sym), 0.0) + p
    print("| stage | share |\n|---|---|")
    for name in [s for s, _ in STAGES] + ["other"]:
        if name in shares:
            print(f"| {name} | {100.0 * shares[name] / total:.1f}% |")
    print(f"\nTop {top} functions (self):\n\n| share | function | stage |\n|---|---|---|")
    for p, sym in sorted(rows, reverse=True)[:top]:
        short = re.sub(r"\(.*", "", sym)[:90].strip().replace("|", "\\|")
        print(f"| {100.0 * p / total:.1f}% | `{short}` | {stage_of(sym)} |")

if __name__ == "__main__":
    main()
