#!/usr/bin/env bash
# Configures and builds explore (Release) into build/. Usage: scripts/build.sh [extra cmake args]
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DEXPLORE_BUILD_TESTS=ON -DEXPLORE_BUILD_BENCH=ON "$@" >/dev/null
cmake --build build -j"$(nproc)"
