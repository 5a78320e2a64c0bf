#!/usr/bin/env bash
# One setup step for a fresh Debian machine: install the Debian packages the
# project needs (only those missing), then configure and build in Release.
#   scripts/setup.sh [BUILD_DIR]      (default: build)
# Environment: GRAINLOG_BUILD_TYPE (Release), GRAINLOG_CMAKE_ARGS (extra args),
# GRAINLOG_EXTRA_PACKAGES (more Debian packages, e.g. the test step's clang),
# GRAINLOG_PACKAGES_ONLY=1 (install the packages, build nothing).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${1:-$root/build}

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev libcgal-dev libgmp-dev libmpfr-dev
  libhdf5-dev hdf5-tools zlib1g-dev
  libboost-program-options-dev
  libgtest-dev googletest libbenchmark-dev
  help2man
  python3 python3-numpy python3-matplotlib python3-h5py python3-venv python3-pip python3-setuptools
  # what ctest's Python tests run with: pytest and the clients they check the exports with
  python3-pytest python3-pandas python3-mdanalysis python3-vtk9
)
# shellcheck disable=SC2206
packages+=(${GRAINLOG_EXTRA_PACKAGES:-})

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

[ "${GRAINLOG_PACKAGES_ONLY:-0}" != 1 ] || exit 0

jobs=$(nproc 2>/dev/null || echo 2)
# shellcheck disable=SC2086
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE="${GRAINLOG_BUILD_TYPE:-Release}" ${GRAINLOG_CMAKE_ARGS:-}
cmake --build "$build_dir" -j "$jobs"
