#!/usr/bin/env bash
# One command from a fresh Debian 12 checkout:
#   bash scripts/bootstrap.sh figures   install, build, reproduce the paper's figures and tables under
#                                       figures/ (scripts/figures.sh), ending with the paper's numbers
#                                       beside ours
#   bash scripts/bootstrap.sh test      install, build, run the whole test suite with ctest
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
what="${1:-}"
case "$what" in
  figures|test) ;;
  *) echo "usage: bash scripts/bootstrap.sh figures|test" >&2; exit 2 ;;
esac
bash scripts/install_dependencies.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$(nproc)"
if [ "$what" = figures ]; then
  bash scripts/figures.sh
else
  ctest --test-dir build --output-on-failure -j "$(nproc)"
fi
