#!/usr/bin/env bash
# Installs every build and run dependency of mfstab from Debian 12 packages (needs root).
set -euo pipefail
packages=(
  cmake g++ make pkg-config git clang-format
  libeigen3-dev liblapack-dev liblapacke-dev libarpack2-dev libgsl-dev
  libgnuplot-iostream-dev libboost-iostreams-dev libboost-filesystem-dev gnuplot-nox
  catch2 libcli11-dev nlohmann-json3-dev libtomlplusplus-dev
  libsuitesparse-dev libopenblas0-pthread libopenmpi-dev openmpi-bin
  gmsh lammps chromium pybind11-dev python3-dev python3-pytest python3-numpy python3-matplotlib python3-vtk9
  python3-pysph cython3 build-essential
)
# The report test drives Debian's chromium with playwright-core from npm (tests/report/; the test
# skips, saying so, without it). Node and npm are the machine's; nothing is fetched at build time.
install_npm_packages() {
  local here
  here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
  if [ -d "$here/tests/report/node_modules/playwright-core" ]; then return 0; fi
  if command -v npm > /dev/null; then
    echo "install_dependencies: npm install in tests/report (playwright-core)"
    (cd "$here/tests/report" && npm install --no-audit --no-fund --silent) ||
      echo "install_dependencies: npm install failed: the report test will be skipped" >&2
  else
    echo "install_dependencies: no npm: the report test (tests/report) will be skipped" >&2
  fi
}
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_dependencies: all ${#packages[@]} packages present"
  install_npm_packages
  exit 0
fi
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install_dependencies: run as root (missing: ${missing[*]})" >&2; exit 1; }
  SUDO=sudo
fi
echo "install_dependencies: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
install_npm_packages
