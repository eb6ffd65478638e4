#!/usr/bin/env python3
"""The table of docs/PERFORMANCE.md, "The Python Env", from docs/perf/python_env.jsonl (written by
studies/bench-python-env.yaml). Usage: python_env_table.py [JSONL]"""
import json
import sys

path = sys.argv[1] if len(sys.argv) > 1 else "docs/perf/python_env.jsonl"
print("| observation | Env.step over the same C++ work | Env.step over the bare C++ episode step |")
print("|---|---|---|")
for line in open(path):
    r = json.loads(line)
    what = "with the feature matrix" if r["features"] else "without features"
    print("| %s | %+.1f %% | %+.1f %% |" % (what, 100 * r["median_overhead"], 100 * r["median_overhead_vs_step"]))
