#!/usr/bin/env bash
# Formats every tracked C++ file with Debian's clang-format-14 and the repository's .clang-format, or
# with --check lists the files that differ and exits 1 (the test Format.TheTreeIsClangFormatted).
# Usage: scripts/format.sh [--check]
set -euo pipefail
cd "$(dirname "$0")/.."
formatter=${CLANG_FORMAT:-clang-format-14}
command -v "$formatter" > /dev/null ||
  { echo "format: $formatter not found; scripts/install-deps.sh installs Debian's clang-format-14" >&2; exit 2; }
mapfile -t files < <(git ls-files '*.cpp' '*.h')
if [[ ${1:-} == --check ]]; then
  bad=0
  for f in "${files[@]}"; do
    if ! "$formatter" --dry-run --Werror "$f" > /dev/null 2>&1; then
      echo "format: $f is not formatted (run scripts/format.sh)"
      bad=1
    fi
  done
  [[ $bad == 0 ]] && echo "format: ${#files[@]} files formatted"
  exit $bad
fi
"$formatter" -i "${files[@]}"
