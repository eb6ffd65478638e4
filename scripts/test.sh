#!/usr/bin/env bash
# The README's test command: install what is missing, build, and run the whole test suite via ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
scripts/fetch-test-data.sh  # real 3D scans for the import tests (skipped with a message if unavailable)
ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 600
