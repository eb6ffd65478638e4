#!/usr/bin/env python3
"""Recomputes the coverage of recorded 2D episodes without explore's code, from an exported world.

Reads a world written by `explore world export` (PGM + map_server YAML), the run's results.json (for
the laser settings) and episodes.jsonl (from `explore eval --episodes`); for every episode on that world
it casts the laser itself (Amanatides-Woo traversal, first occupied cell per ray, rays stop at the map
border and at unknown cells), recomputes F(V) and the cumulative reward of the path step by step, and
compares them with the record exactly. Standard library only.

Usage: check_coverage.py --world W.yaml --results RUN/results.json --episodes RUN/episodes.jsonl
                         [--world-index K] [--summary OUT.json]
Exit status 0 if every episode matches, 1 otherwise.
"""
import argparse
import json
import math
import os
import sys


def read_map(yaml_path):
    meta = {}
    with open(yaml_path) as f:
        for line in f:
            if ":" in line:
                key, value = line.split(":", 1)
                meta[key.strip()] = value.strip()
    resolution = float(meta["resolution"])
    origin = [float(v) for v in meta["origin"].strip("[]").split(",")]
    image = os.path.join(os.path.dirname(yaml_path), meta["image"])
    with open(image, "rb") as f:
        data = f.read()
    # P5 header: magic, width, height, maxval, each followed by whitespace (no comments in our export).
    fields, pos = [], 0
    while len(fields) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        start = pos
        while not data[pos:pos + 1].isspace():
            pos += 1
        fields.append(data[start:pos])
    pos += 1
    if fields[0] != b"P5" or int(fields[3]) != 255:
        raise SystemExit(f"{image}: expected an 8-bit P5 PGM as explore world export writes")
    width, height = int(fields[1]), int(fields[2])
    pixels = data[pos:pos + width * height]
    # 0 = occupied, 254 = free, 205 = outside; image row 0 is the top (largest y).
    cells = [[0] * width for _ in range(height)]
    for row in range(height):
        cy = height - 1 - row
        for cx in range(width):
            v = pixels[row * width + cx]
            cells[cy][cx] = 1 if v == 0 else (2 if v == 205 else 0)
    return {"width": width, "height": height, "resolution": resolution, "ox": origin[0], "oy": origin[1],
            "cells": cells}


def hits_of(world, x, y, heading, fov_deg, rays, max_range):
    """Occupied cells where the rays of a laser at (x, y, heading) end."""
    w, h, res, ox, oy, cells = (world[k] for k in ("width", "height", "resolution", "ox", "oy", "cells"))
    fov = fov_deg * math.pi / 180.0
    out = set()
    for r in range(rays):
        angle = heading - fov / 2 + fov * (r + 0.5) / rays
        dx, dy = math.cos(angle), math.sin(angle)
        gx, gy = (x - ox) / res, (y - oy) / res
        max_t = max_range / res
        cx, cy = math.floor(gx), math.floor(gy)
        if not (0 <= cx < w and 0 <= cy < h):
            continue
        step_x = 1 if dx > 0 else -1
        step_y = 1 if dy > 0 else -1
        delta_x = abs(1.0 / dx) if dx != 0 else math.inf
        delta_y = abs(1.0 / dy) if dy != 0 else math.inf
        next_x = ((cx + 1 - gx) if dx > 0 else (gx - cx)) * delta_x if dx != 0 else math.inf
        next_y = ((cy + 1 - gy) if dy > 0 else (gy - cy)) * delta_y if dy != 0 else math.inf
        while True:
            state = cells[cy][cx]
            if state == 2:  # outside: the ray ends without a hit
                break
            if state == 1:
                out.add((cx, cy))
                break
            if next_x < next_y:
                t = next_x
                next_x += delta_x
                cx += step_x
            else:
                t = next_y
                next_y += delta_y
                cy += step_y
            if t >= max_t or not (0 <= cx < w and 0 <= cy < h):
                break
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--world", required=True)
    ap.add_argument("--results", required=True)
    ap.add_argument("--episodes", required=True)
    ap.add_argument("--world-index", type=int, default=0)
    ap.add_argument("--summary")
    args = ap.parse_args()
    world = read_map(args.world)
    config = json.load(open(args.results))["config"]
    sensor = config["sensor"]
    fov, rays, max_range = float(sensor["fov_deg"]), int(sensor["rays"]), float(sensor["range"])
    horizon = int(config["horizon"])
    cache = {}  # node set -> per-node hit sets
    checked = mismatched = 0
    finals = {}
    for number, line in enumerate(open(args.episodes), 1):
        e = json.loads(line)
        if e["world"]["index"] != args.world_index:
            continue
        if e["dims"] != 2:
            raise SystemExit(f"{args.episodes}:{number}: only 2D episodes can be checked by this script")
        key = e["instance"]
        if key not in cache:
            cache[key] = [hits_of(world, n[0], n[1], n[2], fov, rays, max_range) for n in e["nodes"]]
        hits = cache[key]
        coverable = len(set().union(*hits))
        covered = set(hits[e["path"][0]])
        total, cumulative = 0.0, []
        for t in range(1, horizon + 1):
            if t < len(e["path"]):
                new = hits[e["path"][t]] - covered
                covered |= new
                total += len(new) / coverable
            cumulative.append(total)
        ok = coverable == e["coverable"] and cumulative == e["cumulative_reward"]
        checked += 1
        if not ok:
            mismatched += 1
            print(f"{args.episodes}:{number}: {e['policy']} instance {key}: recomputed F(V) {coverable} "
                  f"(recorded {e['coverable']}), final {cumulative[-1]!r} (recorded {e['final']!r})")
        finals.setdefault(e["policy"], []).append(cumulative[-1])
    means = {p: sum(v) / len(v) for p, v in finals.items()}
    print(f"check_coverage: {checked - mismatched} of {checked} episodes on world {args.world_index} match exactly")
    if args.summary:
        with open(args.summary, "w") as f:
            json.dump({"checked": checked, "mismatched": mismatched, "mean_final": means}, f, indent=2)
    sys.exit(1 if mismatched or checked == 0 else 0)


if __name__ == "__main__":
    main()
