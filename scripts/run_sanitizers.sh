#!/usr/bin/env bash
# Builds mfstab with AddressSanitizer and UndefinedBehaviorSanitizer in build-sanitize and runs the
# test suite there (not part of the default test run: it is slow, see the README).
#   scripts/run_sanitizers.sh            # address,undefined
#   SANITIZE=undefined JOBS=2 scripts/run_sanitizers.sh
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$root/build-sanitize"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DMFSTAB_SANITIZE="${SANITIZE:-address,undefined}"
cmake --build "$build" -j"${JOBS:-2}"
# leaks in OpenMP and LAPACK runtimes are not ours; halt on the first real error
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
cd "$build"
ctest --output-on-failure -j"${JOBS:-2}" "$@"
