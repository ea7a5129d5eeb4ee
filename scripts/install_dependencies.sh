#!/usr/bin/env bash
# Installs every build and run dependency of mfstab from Debian 12 packages (needs root).
set -euo pipefail
packages=(
  cmake g++ make pkg-config git clang-format
  libeigen3-dev liblapack-dev liblapacke-dev libarpack2-dev libgsl-dev
  libgnuplot-iostream-dev libboost-iostreams-dev libboost-filesystem-dev gnuplot-nox
  catch2 libcli11-dev nlohmann-json3-dev libtomlplusplus-dev
  libsuitesparse-dev libopenblas0-pthread libopenmpi-dev openmpi-bin
  gmsh # meshes the Taylor bar (solver/meshes/taylor_bar.geo) on its first run
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_dependencies: all ${#packages[@]} packages present"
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
