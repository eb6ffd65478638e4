#!/usr/bin/env python3
"""Tables of docs/PERFORMANCE.md from benchmark records (scripts/bench-record.sh), standard library only.

A table is a marked region of a Markdown file:
    <!-- bench-table record="bench/records/FILE.json" filter="REGEX" -->
    ...generated, do not edit...
    <!-- /bench-table -->
`bench_table.py --update FILE.md` rewrites every marked region from its record (filter: a regular
expression on benchmark names, default all); `bench_table.py RECORD [FILTER]` prints one table. Each
table lists, per benchmark, the real and CPU time (the median where the record has repetitions) and its
counters (and its label, where it has one), followed by the machine, build and commit the record names.

A ratio table compares a walk with the memory stream in each of several records:
    <!-- bench-ratio records="bench/records/A.json bench/records/B.json" walk="BM_Gain3d50" stream="BM_MemoryStream" -->
    ...
    <!-- /bench-ratio -->
one row per record: the walk's and the stream's median steps per second (counters steps_per_s and
steps_per_s_at_13B) and how many times faster the stream is.

A script table is what a committed table script prints from a committed file:
    <!-- bench-script script="studies/tables/NAME.py" args="docs/perf/FILE.jsonl" -->
    ...
    <!-- /bench-script -->
`--update` runs the script (a Python file directly under studies/tables/, where every table script is,
with this interpreter, from the current directory, args split on spaces) and puts what it prints
between the markers."""
import json
import re
import statistics
import subprocess
import sys

MARK = re.compile(r'<!-- bench-table record="([^"]+)"(?: filter="([^"]*)")? -->\n.*?<!-- /bench-table -->', re.S)
RATIO = re.compile(r'<!-- bench-ratio records="([^"]+)" walk="([^"]+)" stream="([^"]+)" -->\n.*?<!-- /bench-ratio -->', re.S)
SCRIPT = re.compile(r'<!-- bench-script script="([^"]+)"(?: args="([^"]*)")? -->\n.*?<!-- /bench-script -->', re.S)


def fmt_time(value, unit):
    return f"{value:.3g} {unit.replace('us', 'µs')}"


def fmt_counter(value):
    if abs(value) >= 1e9:
        return f"{value / 1e9:.3g} G"
    if abs(value) >= 1e6:
        return f"{value / 1e6:.3g} M"
    if abs(value) >= 1e3:
        return f"{value / 1e3:.3g} k"
    return f"{value:.3g}"


def load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except OSError as e:
        sys.exit(f"bench_table: {path}: cannot read the record ({e.strerror})")
    except ValueError as e:
        sys.exit(f"bench_table: {path}: not a JSON record ({e})")


def table(path, pattern=""):
    record = load(path)
    want = re.compile(pattern or ".")
    runs = {}
    for b in record["benchmarks"]:
        if b.get("run_type") == "aggregate" or b.get("error_occurred"):
            continue
        name = b.get("run_name", b["name"])
        if want.search(name):
            runs.setdefault(name, []).append(b)
    skip = {"name", "run_name", "run_type", "repetitions", "repetition_index", "threads", "iterations",
            "real_time", "cpu_time", "time_unit", "family_index", "per_family_instance_index", "aggregate_name",
            "aggregate_unit", "label"}
    lines = ["| benchmark | real time | CPU time | repetitions | counters |", "|---|---|---|---|---|"]
    for name, bs in runs.items():
        unit = bs[0]["time_unit"]
        real = statistics.median(b["real_time"] for b in bs)
        cpu = statistics.median(b["cpu_time"] for b in bs)
        counters = ", ".join(f"{k} {fmt_counter(statistics.median(b[k] for b in bs))}"
                             for k in bs[0] if k not in skip and isinstance(bs[0][k], (int, float)))
        label = f" ({bs[0]['label']})" if bs[0].get("label") else ""
        lines.append(f"| `{name}`{label} | {fmt_time(real, unit)} | {fmt_time(cpu, unit)} | {len(bs)} | {counters} |")
    m, c = record.get("explore_machine", {}), record.get("context", {})
    lines += ["", f"Record `{path}`: {m.get('cpu_model', '?')}, {m.get('cores', '?')} cores, "
              f"{m.get('memory_kb', 0) / 2 ** 20:.0f} GiB, {m.get('compiler', '?')} {m.get('build_type', '')} "
              f"`{m.get('flags', '')}`, commit {m.get('commit', '?')}, {c.get('date', '?')}, load "
              f"{' '.join(f'{x:.2f}' for x in c.get('load_avg', []))}; command `{m.get('command', '?')}`."]
    return "\n".join(lines)


def median_counter(record, path, name, counter):
    values = [b[counter] for b in record["benchmarks"]
              if b.get("run_type") != "aggregate" and b.get("run_name", b["name"]) == name and counter in b]
    if not values:
        sys.exit(f"bench_table: {path}: no {name} with counter {counter}")
    return statistics.median(values)


def ratio_table(paths, walk, stream):
    lines = [f"| record | load | {walk} (steps/s) | {stream} (steps/s at 13 B) | stream / walk |", "|---|---|---|---|---|"]
    for path in paths.split():
        record = load(path)
        w = median_counter(record, path, walk, "steps_per_s")
        s = median_counter(record, path, stream, "steps_per_s_at_13B")
        load_avg = " ".join(f"{x:.2f}" for x in record.get("context", {}).get("load_avg", []))
        lines.append(f"| `{path.rsplit('/', 1)[-1]}` | {load_avg} | {fmt_counter(w)} | {fmt_counter(s)} | {s / w:.2f}× |")
    return "\n".join(lines)


def script_table(script, args):
    if not re.fullmatch(r"studies/tables/[\w.-]+\.py", script):
        sys.exit(f"bench_table: {script}: a script table names a Python file directly under studies/tables/")
    run = subprocess.run([sys.executable, script, *args.split()], capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit(f"bench_table: {script} {args}: failed ({run.stderr.strip()})")
    return run.stdout.rstrip("\n")


def update(md_path):
    with open(md_path) as f:
        text = f.read()

    def render(m):
        head = m.group(0).split("\n", 1)[0]
        return f"{head}\n{table(m.group(1), m.group(2) or '')}\n<!-- /bench-table -->"

    def render_ratio(m):
        head = m.group(0).split("\n", 1)[0]
        return f"{head}\n{ratio_table(m.group(1), m.group(2), m.group(3))}\n<!-- /bench-ratio -->"

    def render_script(m):
        head = m.group(0).split("\n", 1)[0]
        return f"{head}\n{script_table(m.group(1), m.group(2) or '')}\n<!-- /bench-script -->"

    new, n = MARK.subn(render, text)
    new, k = RATIO.subn(render_ratio, new)
    n += k
    new, k = SCRIPT.subn(render_script, new)
    n += k
    with open(md_path, "w") as f:
        f.write(new)
    print(f"bench_table: {md_path}: {n} table(s) regenerated")


def main():
    args = sys.argv[1:]
    if not args or args[0] in ("-h", "--help"):
        sys.exit(__doc__)
    if args[0] == "--update":
        for p in args[1:]:
            update(p)
    else:
        print(table(args[0], args[1] if len(args) > 1 else ""))


if __name__ == "__main__":
    main()
