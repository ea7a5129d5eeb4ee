#!/usr/bin/env bash
# All benchmarks (not part of the test run): dispersion, solver, finite-body modes, and the
# speed-accuracy charts. Prints absolute figures and ratios measured in the same run.
#   bash scripts/run_benchmarks.sh          (after scripts/bootstrap.sh has built the project)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
b=build/tests/bench
echo "== machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
"$b/mfstab_bench_dispersion"
"$b/mfstab_bench_solver"
"$b/mfstab_bench_modes" 100 200 317
./build/cli/mfstab charts --output-dir figures
