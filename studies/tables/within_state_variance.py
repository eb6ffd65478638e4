#!/usr/bin/env python3
"""The within-state variance analysis of docs/LEARNING.md ("Choosing the defaults"), from a training
run's dataset.bin (standard library only). A state is the (iteration, state) pair that every action
labelled at it records (dataset format versions 3 and 4). Prints: states and actions, the share of the total variance of Q that lies within
states, the correlation of the action-dependent part (Q minus its state's mean) with each feature, and
the R^2 of a linear fit of that part on the features within states. With --doc OUT_DIR: the page
docs/learning/within_state.md, the analysis of OUT_DIR/dataset.bin under a header naming the command
(STUDY_COMMAND) and the commit (OUT_DIR/commit) of the run.
Usage: within_state_variance.py DATASET_BIN | --doc OUT_DIR   (the run it reads: studies/within-state-variance.yaml)"""
import contextlib
import io
import math
import os
import struct
import sys

MAGIC = b"EXPLORE\x1a"
# kDatasetVersion in src/explore/learn/training_files.cpp -> the features of its records (kFeatureCount in
# src/explore/learn/features.h when it was written)
FEATURES_OF_VERSION = {3: 20, 4: 24}
NAMES = ["average_entropy", "occlusion_aware", "unobserved_voxel", "rear_side_voxel", "rear_side_entropy",
         "proximity_count", "distance / max distance", "distance / budget", "cos bearing", "sin bearing",
         "cos heading change", "sin heading change", "travelled", "budget left", "time", "unknown amount",
         "unknown share", "nearby gain share", "nearby count share", "gain rate", "route detour",
         "route unknown share", "frontier distance", "frontier faced"]
FEATURES = 20  # of the file read last (read_dataset sets it)


def read_dataset(path):
    with open(path, "rb") as f:
        blob = f.read()
    if not blob.startswith(MAGIC):
        sys.exit(f"{path}: not an explore dataset file")
    at = len(MAGIC)
    (kind_len,) = struct.unpack_from("<I", blob, at)
    at += 4
    kind = blob[at:at + kind_len].decode()
    at += kind_len
    if kind != "dataset":
        sys.exit(f"{path}: is a '{kind}' file, expected a 'dataset' file")
    version, size, _checksum = struct.unpack_from("<IQQ", blob, at)
    if version not in FEATURES_OF_VERSION:
        sys.exit(f"{path}: dataset format version {version}, this script reads versions "
                 f"{', '.join(str(v) for v in FEATURES_OF_VERSION)}")
    global FEATURES
    FEATURES = FEATURES_OF_VERSION[version]
    at += 20
    payload = blob[at:at + size]
    (n,) = struct.unpack_from("<Q", payload, 0)
    record = struct.Struct(f"<{FEATURES}ffII")  # features, q, iteration, state
    return [record.unpack_from(payload, 8 + i * record.size) for i in range(n)]


def solve(a, b):
    """Least squares by normal equations with Gauss-Jordan elimination (small systems only)."""
    n = len(b)
    m = [row[:] + [b[i]] for i, row in enumerate(a)]
    for c in range(n):
        p = max(range(c, n), key=lambda r: abs(m[r][c]))
        if abs(m[p][c]) < 1e-12:
            continue
        m[c], m[p] = m[p], m[c]
        for r in range(n):
            if r != c:
                f = m[r][c] / m[c][c]
                m[r] = [x - f * y for x, y in zip(m[r], m[c])]
    return [m[i][n] / m[i][i] if abs(m[i][i]) > 1e-12 else 0.0 for i in range(n)]


def analyse(path):
    rows = read_dataset(path)
    states = {}
    for r in rows:
        states.setdefault((r[FEATURES + 1], r[FEATURES + 2]), []).append(r)
    groups = [g for g in states.values() if len(g) >= 2]
    qs = [r[FEATURES] for g in groups for r in g]
    mean = sum(qs) / len(qs)
    total = sum((q - mean) ** 2 for q in qs)
    centred, feats = [], []
    for g in groups:
        m = sum(r[FEATURES] for r in g) / len(g)
        fm = [sum(r[k] for r in g) / len(g) for k in range(FEATURES)]
        for r in g:
            centred.append(r[FEATURES] - m)
            feats.append([r[k] - fm[k] for k in range(FEATURES)])
    within = sum(x * x for x in centred)
    print(f"states with >= 2 labelled actions: {len(groups)}; actions: {len(qs)}")
    print(f"within-state share of the variance of Q: {within / total:.3f}")
    print("correlation of the within-state part of Q with each feature (centred per state):")
    for k in range(FEATURES):
        xs = [f[k] for f in feats]
        sx = math.sqrt(sum(x * x for x in xs))
        sy = math.sqrt(within)
        if sx == 0 or sy == 0:
            print(f"  {k:2d} {NAMES[k]:<24s} (constant within a state)")
            continue
        c = sum(x * y for x, y in zip(xs, centred)) / (sx * sy)
        print(f"  {k:2d} {NAMES[k]:<24s} {c:+.3f}")
    used = [k for k in range(FEATURES) if k not in (12, 13, 14)]  # constant within a state
    a = [[sum(f[i] * f[j] for f in feats) for j in used] for i in used]
    b = [sum(f[i] * y for f, y in zip(feats, centred)) for i in used]
    w = solve(a, b)
    resid = sum((y - sum(wk * f[k] for wk, k in zip(w, used))) ** 2 for f, y in zip(feats, centred))
    print(f"R^2 of a linear within-state fit on the features: {1 - resid / within:.3f}")


def doc(out):
    text = io.StringIO()
    with contextlib.redirect_stdout(text):
        analyse(os.path.join(out, "dataset.bin"))
    commit_file = os.path.join(out, "commit")
    commit = open(commit_file).read().strip() if os.path.exists(commit_file) else "unrecorded"
    command = os.environ.get("STUDY_COMMAND", "scripts/study.py studies/within-state-variance.yaml")
    print("# How much of the oracle's Q depends on the action (periphery_blocks, raw-Q labels)\n")
    print(f"Generated by `{command}` (a 15-iteration training of\n"
          "configs/paper2d_periphery_blocks.yaml with 10 random actions per sampled state, each labelled with the\n"
          "re-planning oracle's raw Q, then `studies/tables/within_state_variance.py` on its dataset.bin), at commit\n"
          f"{commit}. Read by docs/LEARNING.md, \"Choosing the defaults\".\n")
    print("```")
    print(text.getvalue(), end="")
    print("```")


if __name__ == "__main__":
    if len(sys.argv) != 2 and not (len(sys.argv) == 3 and sys.argv[1] == "--doc"):
        sys.exit(__doc__)
    doc(sys.argv[2]) if sys.argv[1] == "--doc" else analyse(sys.argv[1])
