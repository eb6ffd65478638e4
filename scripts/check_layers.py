#!/usr/bin/env python3
"""Include-graph check: every #include "explore/<layer>/..." in src/ must point to the same folder or to a
level below it, in the order written here (docs/ARCHITECTURE.md). Folders on one level are siblings
that may not include each other: io, learn and report are separate libraries (CMake components), each
built on core alone. Exits 1 listing each upward or sideways include that is not in KNOWN_UPWARD
(exceptions with a reason written beside them; none today). Standard library only.
Usage: check_layers.py [REPO_ROOT]"""
import os
import re
import sys

# The data flow, lowest first. "types" are the public headers that define the value types the API
# names (include/explore/, PUBLIC_TYPES): below everything, so that the library's own code uses the
# very types a user sees. The other public headers are "api"; cli is the binary (src/cli), above all.
PUBLIC_TYPES = {"error.h", "version.h", "geometry.h", "grid.h", "travel_mode.h", "belief.h", "episode_config.h",
                "sensors.h", "views.h", "policy_plugin.h"}
PUBLIC_HOME = {"planner.h": "online", "model.h": "learn"}
# Lowest first. The CMake components (CMakeLists.txt, EXPLORE_COMPONENT_FOLDERS) follow these levels:
# core is types through online, then io, learn and report side by side, then the full library.
LEVELS = [["types"], ["core"], ["world"], ["sensor"], ["belief"], ["gain"], ["episode"], ["oracle"], ["policy"],
          ["online"], ["io", "learn", "report"], ["experiment"], ["eval"], ["api"], ["cli"]]
LAYERS = [name for level in LEVELS for name in level]

# Upward includes allowed as exceptions (including file -> included header). None remain; an entry
# here needs a reason written beside it, and a new upward include fails the check.
KNOWN_UPWARD = set()

INCLUDE = re.compile(r'^\s*#\s*include\s+"explore/([a-z0-9_]+)/([^"]+)"')
# The public headers (include/explore/NAME.h) are the api layer.
PUBLIC_INCLUDE = re.compile(r'^\s*#\s*include\s+"explore/([a-z0-9_]+\.h)"')


def public_layer(header):
    return "types" if header in PUBLIC_TYPES else PUBLIC_HOME.get(header, "api")


def layer_of(path):
    parts = path.split("/")
    if parts[0] == "include":
        return public_layer(parts[-1])
    if parts[0] == "cli":
        return "cli"
    return parts[1] if parts[0] == "explore" else None


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..")
    src = os.path.join(root, "src")
    rank = {name: i for i, level in enumerate(LEVELS) for name in level}

    def not_allowed(here, there):  # above, or a sibling on the same level
        return rank[there] > rank[here] or (rank[there] == rank[here] and there != here)

    bad, seen_known, files = [], set(), 0
    walked = [(d, n, src) for d, _, n in os.walk(src)]
    walked += [(d, n, root) for d, _, n in os.walk(os.path.join(root, "include"))]
    for dirpath, names, base in walked:
        for name in sorted(names):
            if not name.endswith((".h", ".cpp")):
                continue
            full = os.path.join(dirpath, name)
            rel = os.path.relpath(full, base).replace(os.sep, "/")
            here = layer_of(rel)
            if here not in rank:
                bad.append(f"{rel}: folder '{here}' is not in the layer order (scripts/check_layers.py LAYERS)")
                continue
            files += 1
            short = rel.split("/", 1)[1] if rel.startswith("explore/") else rel
            with open(full, encoding="utf-8") as f:
                for lineno, line in enumerate(f, 1):
                    public = PUBLIC_INCLUDE.match(line)
                    if public:
                        there = public_layer(public.group(1))
                        if not_allowed(here, there):
                            bad.append(f"{rel}:{lineno}: {here} includes the public header {public.group(1)} of {there}, "
                                       "a layer above it or beside it")
                        continue
                    m = INCLUDE.match(line)
                    if not m:
                        continue
                    there = m.group(1)
                    if there not in rank:
                        bad.append(f"{rel}:{lineno}: includes explore/{there}/, a folder not in the layer order")
                    elif not_allowed(here, there):
                        key = (short, f"{there}/{m.group(2)}")
                        if key in KNOWN_UPWARD:
                            seen_known.add(key)
                        else:
                            side = "beside it" if rank[there] == rank[here] else "above it"
                            bad.append(f"{rel}:{lineno}: {here} includes {there}/{m.group(2)}, a layer {side}")
    for key in sorted(KNOWN_UPWARD - seen_known):
        bad.append(f"{key[0]} no longer includes {key[1]}: remove it from KNOWN_UPWARD in scripts/check_layers.py")
    for b in bad:
        print("check_layers: " + b)
    print(f"check_layers: {files} files, {len(seen_known)} known upward includes left, {len(bad)} problems")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
