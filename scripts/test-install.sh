#!/usr/bin/env bash
# Installs the build into a temporary prefix, then builds examples/ against the *installed* package
# (CMake find_package(explore COMPONENTS core) and pkg-config) and runs them: the full library's example
# on a small experiment, and the core component's alone, whose binary must not load Open3D, XGBoost,
# dlib, Cairo or MPI. Checks that the install holds the public headers only, which include no
# third-party library, each library's SONAME, and each library's public ABI against cmake/abi/. Run by
# the test suite (Install.ExampleBuildsAgainstTheInstalledPackage). Usage: scripts/test-install.sh BUILD_DIR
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
# The core component alone: a Planner configured in code, linked to explore::core only.
"$tmp/examples/planner_core_only" | tee "$tmp/core_run.txt"
core_steps=$(grep -c '^step' "$tmp/core_run.txt")
[ "$core_steps" -ge 3 ] || { echo "the core-only example took $core_steps steps, expected at least 3"; exit 1; }
heavy=$(ldd "$tmp/examples/planner_core_only" | grep -E 'libOpen3D|libxgboost|libdlib|libcairo|libmpi|libexplore\.so|libexplore_(io|learn|report)' || true)
[ -z "$heavy" ] || { echo "the core-only example loads more than explore::core:"; echo "$heavy"; exit 1; }
rc=0
"$tmp/examples/planner_core_only" --bad-lambda 2> "$tmp/core_bad.txt" || rc=$?
[ "$rc" -eq 2 ] && grep -q "lambda" "$tmp/core_bad.txt" ||
  { echo "a bad lambda gave exit $rc, expected 2 and a message naming the field:"; cat "$tmp/core_bad.txt"; exit 1; }
[ "$steps" -ge 3 ] || { echo "the example took $steps steps, expected at least 3"; exit 1; }
# A bad input reaches the user's code as explore::InputError (include/explore/error.h), caught by type.
rc=0
"$tmp/examples/planner_scan_loop" "$tmp/no_such_config.yaml" 2> "$tmp/bad_run.txt" || rc=$?
[ "$rc" -eq 2 ] && grep -q "no_such_config.yaml" "$tmp/bad_run.txt" ||
  { echo "a missing config gave exit $rc, expected 2 and a message naming the file:"; cat "$tmp/bad_run.txt"; exit 1; }

# Each library: its SONAME, and the public ABI of this MINOR: every function and variable
# cmake/abi/$soname.abi lists is still exported (abidiff of Debian's abigail-tools; a removed or
# renamed one is incompatible, a new one is not). The baselines hold the EXPLORE_PUBLIC symbols only: the
# components' EXPLORE_INTERNAL ones (their own code, for the components above them) may change in any
# build. They are written once per MINOR, when the version is raised (docs/API.md), for each library L:
#   abidw --no-show-locs --no-corpus-path --no-comp-dir-path BUILD/L | grep -v "version='EXPLORE_INTERNAL'" > cmake/abi/SONAME.abi
# Symbols only: the release build has no debug information, so a changed struct layout is not seen here.
command -v abidiff > /dev/null || { echo "abidiff is missing (Debian's abigail-tools; scripts/install-deps.sh installs it)"; exit 1; }
major=${version%%.*} minor=${version#*.}; minor=${minor%%.*}
suffix=$major; [ "$major" = 0 ] && suffix=0.$minor
abi_symbols=0
for lib in libexplore libexplore_core libexplore_io libexplore_learn libexplore_report; do
  file=$(find "$prefix" -name "$lib.so" | head -1)
  [ -n "$file" ] || { echo "$lib.so is not installed"; exit 1; }
  soname=$(objdump -p "$file" | awk '/SONAME/ {print $2}')
  [ "$soname" = "$lib.so.$suffix" ] || { echo "$lib: SONAME $soname, expected $lib.so.$suffix (docs/API.md, Versions and stability)"; exit 1; }
  baseline=$root/cmake/abi/$soname.abi
  [ -f "$baseline" ] || { echo "no ABI baseline $baseline for this MINOR: write it with abidw (see this script)"; exit 1; }
  abi_rc=0
  abidiff "$baseline" "$(dirname "$file")/$soname" > "$tmp/abidiff.txt" || abi_rc=$?
  if (( abi_rc & 11 )); then  # 1: abidiff failed, 2: usage, 8: an incompatible change
    echo "$lib's ABI broke against $baseline (abidiff exit $abi_rc):"; cat "$tmp/abidiff.txt"; exit 1
  fi
  abi_symbols=$((abi_symbols + $(grep -c '<elf-symbol ' "$baseline")))
done

# The public types' layouts: a probe library, built with debug information from the installed headers,
# with one function per struct or class the headers define (its argument a pointer to it), so that
# abidw records every public type's size and members (--headers-dir: the installed headers' types).
# Against this MINOR's baseline a changed or removed type fails (a new member, a reordered one, another
# size), a new type is fine. The baseline is written with the same commands once per MINOR:
#   the probe below, then abidw ... > cmake/abi/layout-$suffix.abi
probe=$tmp/layout_probe.cpp
{
  for h in "$prefix"/include/explore/*.h; do echo "#include <explore/$(basename "$h")>"; done
  echo "namespace explore_layout {"
  grep -hoE '^(struct|class) [A-Z][A-Za-z0-9]*( final)?( : [^{]*)? \{' "$prefix"/include/explore/*.h | awk '{print $2}' |
    sort -u | while read -r type; do echo "void $type(const explore::$type*) {}"; done
  echo "}"
} > "$probe"
types=$(grep -c '^void' "$probe")
(cd "$tmp" && c++ -g -O0 -shared -fPIC -std=c++17 -I"$prefix/include" layout_probe.cpp -o layout_probe.so)  # a relative name: no temporary path in the record
abidw --no-show-locs --no-corpus-path --no-comp-dir-path --headers-dir "$prefix/include/explore" "$tmp/layout_probe.so" > "$tmp/layout.abi"
layout_baseline=$root/cmake/abi/layout-$suffix.abi
[ -f "$layout_baseline" ] || { echo "no layout baseline $layout_baseline for this MINOR: write it (see this script)"; exit 1; }
abidiff "$layout_baseline" "$tmp/layout.abi" > "$tmp/layout_diff.txt" || true
if grep -qE '[1-9][0-9]* (Removed|Changed)' "$tmp/layout_diff.txt"; then
  echo "a public type's layout changed against $layout_baseline (raise the MINOR, docs/API.md):"; cat "$tmp/layout_diff.txt"; exit 1
fi

pc=$(find "$prefix" -name explore.pc)
export PKG_CONFIG_PATH=$(dirname "$pc")
libdir=$(dirname "$(find "$prefix" -name 'libexplore.so')")
# shellcheck disable=SC2046  # pkg-config's flags are words
c++ -O1 "$root/examples/planner_scan_loop.cpp" -o "$tmp/pc_example" $(pkg-config --cflags --libs explore)
LD_LIBRARY_PATH=$libdir "$tmp/pc_example" "$config" unobserved_voxel > "$tmp/pc_run.txt"
cmp "$tmp/cmake_run.txt" "$tmp/pc_run.txt" || { echo "the pkg-config build printed something else"; exit 1; }
# shellcheck disable=SC2046
c++ -O1 "$root/examples/planner_core_only.cpp" -o "$tmp/pc_core_example" $(pkg-config --cflags --libs explore-core)
LD_LIBRARY_PATH=$libdir "$tmp/pc_core_example" > "$tmp/pc_core_run.txt"
cmp "$tmp/core_run.txt" "$tmp/pc_core_run.txt" || { echo "the pkg-config build of the core example printed something else"; exit 1; }
echo "test-install: both examples built against the installed package (CMake and pkg-config) and ran $steps and $core_steps steps, the core one loading explore::core only; the public ABI keeps $abi_symbols symbols over the 5 libraries and the layouts of $types public types"
