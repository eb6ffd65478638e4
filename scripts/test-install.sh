#!/usr/bin/env bash
# Installs the build into a temporary prefix, then builds examples/ against the *installed* package
# twice (CMake find_package(explore) and pkg-config), runs the example on a small experiment, and checks
# that the install holds the public headers only, which include no third-party library. Run by the test suite
# (Install.ExampleBuildsAgainstTheInstalledPackage). Usage: scripts/test-install.sh BUILD_DIR
set -euo pipefail
build=$(cd "${1:?usage: scripts/test-install.sh BUILD_DIR}" && pwd)
root=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/explore_install.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
prefix="$tmp/prefix"

cmake --install "$build" --prefix "$prefix" > "$tmp/install.log"
echo "installed $(find "$prefix" -type f | wc -l) files into a temporary prefix"

# The install is sealed: the public headers (include/explore/*.h) and no header of the library's own
# folders, so nothing internal can leak into a user's build (docs/API.md).
outside=$(find "$prefix/include" -type f ! -path "$prefix/include/explore/*.h" -o -type f -path "$prefix/include/explore/*/*" | sort)
if [ -n "$outside" ]; then
  echo "installed headers outside include/explore/*.h:"; echo "$outside"; exit 1
fi
# They include each other and the standard library only.
third_party=$(grep -rhoE '^#include <[^>]+>' "$prefix/include" | sort -u |
  grep -vE '<(algorithm|array|cmath|cstddef|cstdint|cstdio|cstring|functional|limits|memory|optional|stdexcept|string|type_traits|utility|vector)>' || true)
internal=$(grep -rhoE '^#include "[^"]+"' "$prefix/include" | sort -u | grep -vE '^#include "explore/[a-z0-9_]+\.h"$' || true)
if [ -n "$third_party$internal" ]; then
  echo "installed headers include non-standard or non-public headers:"; echo "$third_party$internal"; exit 1
fi

config="$tmp/robot.yaml"
cat > "$config" <<'YAML'
seed: 4
budget: 200
horizon: 8
nodes: 60
world: {generator: periphery_blocks, width: 80, height: 80, resolution: 1.0}
sensor: {fov_deg: 120, rays: 48, range: 25}
planner: {policy: unobserved_voxel}
train: {iterations: 2}   # a training section, as configs carry one, is accepted and ignored
YAML

cmake -S "$root/examples" -B "$tmp/examples" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release > "$tmp/configure.log"
cmake --build "$tmp/examples" -j2 > "$tmp/build.log" || { cat "$tmp/build.log"; exit 1; }
"$tmp/examples/planner_scan_loop" "$config" | tee "$tmp/cmake_run.txt"
steps=$(grep -c '^step' "$tmp/cmake_run.txt")
# The installed headers and library agree on the version (include/explore/version.h).
version=$(sed -n 's/^#define EXPLORE_VERSION_STRING "\(.*\)"$/\1/p' "$root/include/explore/version.h")
grep -qx "explore $version (headers $version)" "$tmp/cmake_run.txt" ||
  { echo "the example did not report library and headers $version:"; head -1 "$tmp/cmake_run.txt"; exit 1; }
soname=$(objdump -p "$(find "$prefix" -name 'libexplore.so')" | awk '/SONAME/ {print $2}')
major=${version%%.*} minor=${version#*.}; minor=${minor%%.*}
want=libexplore.so.$major; [ "$major" = 0 ] && want=libexplore.so.0.$minor
[ "$soname" = "$want" ] || { echo "SONAME $soname, expected $want (docs/API.md, Versions and stability)"; exit 1; }
[ "$steps" -ge 3 ] || { echo "the example took $steps steps, expected at least 3"; exit 1; }
# A bad input reaches the user's code as explore::InputError (include/explore/error.h), caught by type.
rc=0
"$tmp/examples/planner_scan_loop" "$tmp/no_such_config.yaml" 2> "$tmp/bad_run.txt" || rc=$?
[ "$rc" -eq 2 ] && grep -q "no_such_config.yaml" "$tmp/bad_run.txt" ||
  { echo "a missing config gave exit $rc, expected 2 and a message naming the file:"; cat "$tmp/bad_run.txt"; exit 1; }

# The ABI of this MINOR: every function and variable cmake/abi/$soname.abi lists is still exported (abidiff
# of Debian's abigail-tools; a removed or renamed one is incompatible, a new one is not). The baseline is
# written once per MINOR, when the version is raised (docs/API.md):
#   abidw --no-show-locs --no-corpus-path --no-comp-dir-path BUILD/libexplore.so > cmake/abi/SONAME.abi
# Symbols only: the release build has no debug information, so a changed struct layout is not seen here.
command -v abidiff > /dev/null || { echo "abidiff is missing (Debian's abigail-tools; scripts/install-deps.sh installs it)"; exit 1; }
baseline=$root/cmake/abi/$soname.abi
[ -f "$baseline" ] || { echo "no ABI baseline $baseline for this MINOR: write it with abidw (see this script)"; exit 1; }
abi_rc=0
abidiff "$baseline" "$(find "$prefix" -name "$soname")" > "$tmp/abidiff.txt" || abi_rc=$?
if (( abi_rc & 11 )); then  # 1: abidiff failed, 2: usage, 8: an incompatible change
  echo "the library's ABI broke against $baseline (abidiff exit $abi_rc):"; cat "$tmp/abidiff.txt"; exit 1
fi

pc=$(find "$prefix" -name explore.pc)
export PKG_CONFIG_PATH=$(dirname "$pc")
# shellcheck disable=SC2046  # pkg-config's flags are words
c++ -O1 "$root/examples/planner_scan_loop.cpp" -o "$tmp/pc_example" $(pkg-config --cflags --libs explore)
LD_LIBRARY_PATH=$(dirname "$(find "$prefix" -name 'libexplore.so')") "$tmp/pc_example" "$config" unobserved_voxel > "$tmp/pc_run.txt"
cmp "$tmp/cmake_run.txt" "$tmp/pc_run.txt" || { echo "the pkg-config build printed something else"; exit 1; }
echo "test-install: the example built against the installed package (CMake and pkg-config) and ran $steps steps; the ABI keeps $(grep -c '<elf-symbol ' "$baseline") symbols of $(basename "$baseline")"
