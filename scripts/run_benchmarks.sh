#!/usr/bin/env bash
# All benchmarks (not part of the test run): dispersion, solver, finite-body modes, the Taylor
# bar's step, and the speed-accuracy charts. Prints absolute figures and ratios measured in
# the same run.
#   bash scripts/run_benchmarks.sh          (after scripts/bootstrap.sh has built the project)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
b=build/tests/bench
echo "== machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
"$b/mfstab_bench_dispersion"
"$b/mfstab_bench_solver"
"$b/mfstab_bench_modes" 100 200 317
# one step of the paper-resolution quarter Taylor bar in 3D (1 and 2 threads, the J2 update alone)
"$b/mfstab_bench_taylor" paper 300 100
./build/cli/mfstab charts --output-dir figures
# the advisor over Figure 1's range, pruned against the brute-force grid (states analysed, time)
for prune in "" --no-prune; do
  ./build/cli/mfstab advise --lambda1 0.5:3:41 --lambda2 0.5:3:41 $prune --output-dir out/bench_advice | grep "states analysed"
done
# the audit of a 10,000-point plate run of 100 frames against the run's own time
build/tests/bench/mfstab_bench_audit out/bench_audit
