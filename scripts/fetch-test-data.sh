#!/usr/bin/env bash
# Fetches the real 3D scans the scene-import tests and the 3D study use: four PCL example clouds that
# Debian ships inside its python3-pcl package (usr/share/doc/python3-pcl/examples/). They are copied to
#   ${EXPLORE_DATA_CACHE:-<repo>/.cache/data}/pcl/
# and never committed. Idempotent: files already in the cache are kept and nothing is downloaded.
#
#   table_scene_lms400.pcd               real tabletop laser scan (SICK LMS400), 460400 points, binary_compressed
#   table_scene_mug_stereo_textured.pcd  stereo camera view of a mug on a table, 640x480 organised (NaNs)
#   milk_cartoon_all_small_clorox.pcd    Kinect view of a milk carton and other objects, 640x480 organised
#   bun0.pcd                             Stanford bunny, one range scan
#
# No root is needed: `apt-get download` fetches the .deb into a temporary directory and `dpkg -x`
# unpacks it there. Without network or apt, the script says so and exits 0: the tests that need the
# scans then skip with a message naming the missing file.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cache="${EXPLORE_DATA_CACHE:-$repo/.cache/data}"
dest="$cache/pcl"
examples="usr/share/doc/python3-pcl/examples"

# name in the cache -> path inside the package
declare -A sources=(
  [table_scene_lms400.pcd]="$examples/pcldata/tutorials/table_scene_lms400.pcd"
  [table_scene_mug_stereo_textured.pcd]="$examples/pcldata/tutorials/table_scene_mug_stereo_textured.pcd"
  [milk_cartoon_all_small_clorox.pcd]="$examples/pcldata/tutorials/correspondence_grouping/milk_cartoon_all_small_clorox.pcd"
  [bun0.pcd]="$examples/official/Surface/bun0.pcd"
)

missing=()
for name in "${!sources[@]}"; do
  [[ -s "$dest/$name" ]] || missing+=("$name")
done
if [[ ${#missing[@]} -eq 0 ]]; then
  echo "fetch-test-data: all scans already in $dest"
  exit 0
fi

skip() {
  echo "fetch-test-data: $1" >&2
  echo "fetch-test-data: the real-scan tests will be skipped (missing: ${missing[*]})" >&2
  exit 0
}

command -v apt-get >/dev/null 2>&1 || skip "apt-get not found (Debian/Ubuntu needed to download python3-pcl)"
command -v dpkg >/dev/null 2>&1 || skip "dpkg not found (needed to unpack python3-pcl)"

tmp="$(mktemp -d "${TMPDIR:-/tmp}/explore-fetch.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT

echo "fetch-test-data: downloading python3-pcl (about 8 MB) for ${missing[*]}"
if ! (cd "$tmp" && apt-get download python3-pcl >"$tmp/apt.log" 2>&1); then
  tail -n 3 "$tmp/apt.log" >&2 || true
  skip "'apt-get download python3-pcl' failed (no network, or run 'apt-get update' first)"
fi
deb="$(find "$tmp" -maxdepth 1 -name 'python3-pcl_*.deb' | head -n 1)"
[[ -n "$deb" ]] || skip "apt-get download produced no python3-pcl .deb"
dpkg -x "$deb" "$tmp/x" || skip "dpkg -x could not unpack $deb"

mkdir -p "$dest"
for name in "${missing[@]}"; do
  src="$tmp/x/${sources[$name]}"
  if [[ ! -f "$src" && -f "$src.gz" ]]; then  # Debian may compress large documentation files
    gzip -dc "$src.gz" >"$tmp/$name"
    src="$tmp/$name"
  fi
  [[ -f "$src" ]] || skip "${sources[$name]} is not in $(basename "$deb") (package layout changed?)"
  if ! head -c 1024 "$src" | grep -aq '^DATA '; then
    skip "${sources[$name]} does not look like a PCD file"
  fi
  cp "$src" "$dest/$name.part"
  mv "$dest/$name.part" "$dest/$name"   # atomic: a reader never sees half a file
  echo "fetch-test-data: $dest/$name ($(wc -c <"$dest/$name") bytes)"
done
