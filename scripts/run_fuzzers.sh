#!/usr/bin/env bash
# Fuzzes the scene parser, the Gmsh reader and the map-tile/sidecar reader with clang's libFuzzer
# (Debian's clang, libclang-rt-14-dev, libomp-dev; installed here when missing and run as root),
# each for a bounded time, from the seed corpus in tests/fuzz/corpus/<target>/ (new inputs that
# reach new code go to build-fuzz/corpus/<target>/, not into the checkout). Not part of the
# default test run: see the README for the times.
#   bash scripts/run_fuzzers.sh              # 60 s per target
#   SECONDS_PER_TARGET=600 bash scripts/run_fuzzers.sh scene
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$root/build-fuzz"
per="${SECONDS_PER_TARGET:-60}"
targets=("${@:-scene gmsh tile}")
read -r -a targets <<< "${targets[*]}"
missing=()
for p in clang libclang-rt-14-dev libomp-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  [ "$(id -u)" -eq 0 ] || { echo "run_fuzzers: install ${missing[*]} (as root)" >&2; exit 1; }
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}"
fi
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DMFSTAB_SANITIZE="fuzzer-no-link,address,undefined" -DMFSTAB_FUZZ=ON -DMFSTAB_BUILD_TESTS=OFF
cmake --build "$build" -j"${JOBS:-2}" --target $(printf 'mfstab_fuzz_%s ' "${targets[@]}")
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export OPENBLAS_NUM_THREADS=1
status=0
for t in "${targets[@]}"; do
  mkdir -p "$build/corpus/$t" "$build/findings/$t"
  echo "== fuzz $t for $per s"
  if ! "$build/tests/fuzz/mfstab_fuzz_$t" -max_total_time="$per" -timeout=10 -rss_limit_mb=2048 \
      -artifact_prefix="$build/findings/$t/" "$build/corpus/$t" "$root/tests/fuzz/corpus/$t"; then
    echo "run_fuzzers: $t found a failure; the input is in $build/findings/$t/" >&2
    status=1
  fi
done
exit $status
