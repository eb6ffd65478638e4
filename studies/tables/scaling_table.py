#!/usr/bin/env python3
"""The tables of studies/scaling.yaml (docs/PERFORMANCE.md, "Scaling with problem size"): for each factor,
the wall seconds and peak resident memory of every size, from /usr/bin/time -v's records
OUT_DIR/FACTOR/SIZE.time (standard library only). Usage: scaling_table.py OUT_DIR THREADS"""
import os
import re
import sys

from models_table import time_record

FACTORS = [("map", "map size (cells per side, 1 m cells; world and budget scale with it)"),
           ("nodes", "nodes |A|"),
           ("rays", "laser rays"),
           ("horizon", "horizon T (budget unbounded so that it binds)"),
           ("stride", "3D: camera ray stride (office_desk, |A| = 50, T = 10; rays = 4800 at stride 8)")]


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    out, threads = sys.argv[1], sys.argv[2]
    for factor, title in FACTORS:
        folder = os.path.join(out, factor)
        if not os.path.isdir(folder):
            continue
        # In growing cost: the sizes ascending, the camera's stride descending (more rays).
        sign = -1 if factor == "stride" else 1
        sizes = sorted((f[:-5] for f in os.listdir(folder) if f.endswith(".time")),
                       key=lambda s: sign * float(re.search(r"[\d.]+", s).group(0)))
        print(f"\n**{title}** ({threads} threads)\n\n| size | wall (s) | peak memory (MB) |\n|---|---|---|")
        for size in sizes:
            seconds, _, kb = time_record(os.path.join(folder, size + ".time"))
            mb = kb // 1024
            label = {"map": f"{size} x {size}", "stride": f"stride {size} ({(640 // int(size)) * (480 // int(size))} rays)"}.get(factor, size)
            print(f"| {label} | {seconds:.2f} | {mb} |")


if __name__ == "__main__":
    main()
