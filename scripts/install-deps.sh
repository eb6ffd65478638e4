#!/usr/bin/env bash
# Installs the Debian packages explore needs to build, test and benchmark. Idempotent: installs only
# what is missing. Needs root (or sudo) when something is missing.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libboost-math-dev
  libcairo2-dev libdlib-dev zlib1g-dev
  libopen3d-dev liboctomap-dev  # 3D worlds: mesh / point-cloud / PNG I/O, OctoMap files
  openmpi-bin libopenmpi-dev    # optional at build time; installed so the MPI tests run
  libxgboost-dev xgboost  # xgboost (the CLI): Debian's XGBoostTargets.cmake insists that /usr/bin/xgboost exists
  libgtest-dev libgmock-dev libbenchmark-dev
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib python3-yaml  # the Python module, its tests and examples; PyYAML: scripts/study.py
  libroscpp-dev ros-core libtf2-ros-dev libnav-msgs-dev libsensor-msgs-dev libgeometry-msgs-dev  # the ROS 1 nodes
  libvisualization-msgs-dev libstd-srvs-dev libmap-msgs-dev libros-rosgraph-msgs-dev             # and their tests
  python3-geometry-msgs python3-nav-msgs python3-sensor-msgs python3-visualization-msgs  # rostopic echo of the nodes' topics
  clang libclang-rt-14-dev  # scripts/fuzz.sh: clang 14 and its libFuzzer / sanitizer runtimes (libclang_rt.fuzzer)
  clang-format-14           # scripts/format.sh and the test Format.TheTreeIsClangFormatted
  abigail-tools             # scripts/test-install.sh: abidiff of libexplore.so against cmake/abi/
  chromium                  # the HTML report's browser test (web/test/e2e.mjs drives it headless)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
else
  echo "install-deps: installing ${missing[*]}"
  SUDO=""
  if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The HTML report's page (web/) needs node and npm: Debian's, installed only when either command is
# missing (a machine with another build of node that bundles npm keeps it).
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  echo "install-deps: installing Debian's nodejs and npm (for report.html)"
  SUDO=""
  if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends nodejs npm ||
    echo "install-deps: could not install nodejs and npm: the HTML report (report.html) will be skipped"
fi

# Its npm packages, exactly as web/package-lock.json pins them, once per lock file. Without node and npm
# the C++ project still builds, and explore eval skips report.html.
web="$(dirname "$0")/../web"
if [[ ! -f $web/package-lock.json ]]; then
  :  # a checkout without the page
elif command -v npm >/dev/null && command -v node >/dev/null; then
  stamp="$web/node_modules/.explore-lock.sha256"
  want="$(sha256sum "$web/package-lock.json" | cut -d' ' -f1)"
  if [[ ! -f $stamp || $(cat "$stamp") != "$want" ]]; then
    echo "install-deps: npm ci in web/"
    (cd "$web" && npm ci --no-audit --no-fund --loglevel=error)
    echo "$want" >"$stamp"
  fi
else
  echo "install-deps: node/npm not found: the HTML report (report.html) will be skipped"
fi
