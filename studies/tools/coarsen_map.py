#!/usr/bin/env python3
"""Writes a real occupancy map at a coarser resolution, in ROS map_server form (standard library only):
a binary PGM whose FACTOR x FACTOR blocks become one pixel (occupied if any pixel of the block is
occupied, else free if any is free, else unknown: walls survive and unknown stays marked) and its YAML.
Input values as in ../shared/data/maps2d: 0 occupied, 254 free, 205 unknown.
Usage: coarsen_map.py IN.pgm IN_RESOLUTION FACTOR OUT.yaml   (OUT.pgm is written beside OUT.yaml)"""
import os
import sys


def read_pgm(path):
    with open(path, "rb") as f:
        data = f.read()
    fields, at = [], 0
    while len(fields) < 4:
        while data[at:at + 1].isspace():
            at += 1
        if data[at:at + 1] == b"#":
            at = data.index(b"\n", at) + 1
            continue
        end = at
        while not data[end:end + 1].isspace():
            end += 1
        fields.append(data[at:end])
        at = end
    if fields[0] != b"P5" or int(fields[3]) > 255:
        sys.exit(f"{path}: not an 8-bit binary PGM (P5)")
    w, h = int(fields[1]), int(fields[2])
    pixels = data[at + 1:at + 1 + w * h]
    if len(pixels) != w * h:
        sys.exit(f"{path}: truncated PGM")
    return w, h, pixels


def main():
    src, res, factor, out_yaml = sys.argv[1], float(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
    w, h, px = read_pgm(src)
    cw, ch = w // factor, h // factor
    out = bytearray(cw * ch)
    for cy in range(ch):
        for cx in range(cw):
            block = [px[(cy * factor + dy) * w + cx * factor + dx] for dy in range(factor) for dx in range(factor)]
            out[cy * cw + cx] = 0 if min(block) < 100 else (254 if max(block) > 230 else 205)
    pgm = os.path.splitext(out_yaml)[0] + ".pgm"
    with open(pgm, "wb") as f:
        f.write(b"P5\n%d %d\n255\n" % (cw, ch) + bytes(out))
    with open(out_yaml, "w") as f:
        f.write(f"image: {os.path.basename(pgm)}\nresolution: {res * factor}\norigin: [0.0, 0.0, 0.0]\n"
                "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n")


if __name__ == "__main__":
    main()
