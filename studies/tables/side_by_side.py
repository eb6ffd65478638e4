#!/usr/bin/env python3
"""The snapshots of a run's best heuristic and of its learned policy side by side, as one PNG (for
docs/study3d/PRESET_BEST_vs_explore.png): the heuristic with the highest mean final reward in
RUN_DIR/results.json, its snapshots_HEURISTIC.png left, the first snapshots_explore_*.png right, padded
to one height with a white gap. Needs matplotlib (Debian's python3-matplotlib).
Usage: side_by_side.py RUN_DIR OUT_PREFIX   (writes OUT_PREFIX_BEST_vs_explore.png and prints its name)"""
import glob
import json
import os
import sys

from models_table import HEURISTICS  # the six heuristics: one copy, in models_table.py


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    run, prefix = sys.argv[1], sys.argv[2]
    with open(os.path.join(run, "results.json")) as f:
        pol = json.load(f)["policies"]
    best = max((h for h in HEURISTICS if h in pol), key=lambda h: pol[h]["final"]["mean"])
    learned = sorted(glob.glob(os.path.join(run, "snapshots_explore_*.png")))
    if not learned:
        sys.exit(f"side_by_side.py: {run} has no snapshots_explore_*.png")
    import matplotlib.image as mpimg  # only here: the tables' other scripts need the standard library alone
    import numpy as np
    a, b = mpimg.imread(os.path.join(run, f"snapshots_{best}.png")), mpimg.imread(learned[0])
    h = max(a.shape[0], b.shape[0])

    def pad(im):
        return np.pad(im, ((0, h - im.shape[0]), (0, 0), (0, 0)), constant_values=1.0)

    out = f"{prefix}_{best}_vs_explore.png"
    mpimg.imsave(out, np.concatenate([pad(a), np.ones((h, 12, a.shape[2])), pad(b)], axis=1))
    print(out)


if __name__ == "__main__":
    main()
