#!/usr/bin/env python3
"""Copies the snapshots of a run's best baseline (the policy of highest mean final reward that is
neither learned nor random: a heuristic or a frontier baseline) to DEST, and prints its name (for
docs/learning/lomo_FOLD_best_heuristic.png). Standard library only.
Usage: best_snapshots.py RUN_DIR DEST"""
import json
import os
import shutil
import sys


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    run, dest = sys.argv[1], sys.argv[2]
    with open(os.path.join(run, "results.json")) as f:
        pol = json.load(f)["policies"]
    best = max((p for p in pol if not p.startswith("explore:") and p != "random"), key=lambda p: pol[p]["final"]["mean"])
    shutil.copyfile(os.path.join(run, f"snapshots_{best}.png"), dest)
    print(best)


if __name__ == "__main__":
    main()
