#!/usr/bin/env bash
# mfstab used from outside its build: `cmake --install` of a built tree into a temporary prefix, then
# the project in this folder (ten lines of CMake, one verdict) configured with find_package(mfstab),
# built and run, and the same program compiled with `pkg-config --cflags --libs mfstab`; the
# installed program finds the installed scenes. Only the consumer is compiled, never mfstab itself.
#   bash tests/consumer/test_consumer.sh build
set -u
build="$(cd "$1" && pwd)"
here="$(cd "$(dirname "$0")" && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"
fail=0
check() { # description, condition...
  local what="$1"; shift
  if "$@"; then echo "ok: $what"; else echo "FAILED: $what"; fail=1; return 1; fi
}
show() { sed 's/^/    /' "$1"; }
# the paper's material at lambda = (1.1, 0.9), Lagrangian kernel with stress points on the centre
# lattice (the defaults): its zero-energy mode makes the state neutral, inside the stable domain
expected="verdict at (1.1, 0.9): neutral, inside the stable domain"

cmake --install "$build" --prefix "$prefix" > "$work/install.log" 2>&1
check "cmake --install into a temporary prefix exits 0" test $? -eq 0 || show "$work/install.log"
for f in bin/mfstab bin/mfstab-mpi include/mfstab/stability.hpp include/mfstab/material.hpp \
  include/mfstab/scene.hpp include/mfstab/twin_check.hpp; do
  check "installed $f" test -e "$prefix/$f"
done
config="$(find "$prefix" -name mfstabConfig.cmake)"
pc="$(find "$prefix" -name mfstab.pc)"
check "installed mfstabConfig.cmake, mfstabConfigVersion.cmake and mfstabTargets.cmake" \
  test -n "$config" -a -e "${config%/*}/mfstabConfigVersion.cmake" -a -e "${config%/*}/mfstabTargets.cmake"
check "installed mfstab.pc" test -n "$pc"
"$prefix/bin/mfstab" point --lambda1 1.1 --lambda2 0.9 > "$work/point.txt"
check "the installed mfstab gives the same verdict" grep -qx "verdict: neutral" "$work/point.txt"

# the shipped scenes in P/share/mfstab/solver, found by the installed program from a folder without
# solver/ (after the current folder, before the source tree); the Taylor bar's scene names its mesh
# source relative to itself; a damaged installed scene is refused by its installed path
data="$prefix/share/mfstab/solver"
check "the scenes are installed" test -f "$data/scenes/chain_bridging.toml"
check "the Taylor bar's mesh source is installed where its scene names it" \
  test -f "$data/scenes/$(sed -n 's/^geo *= *"\([^"]*\)".*/\1/p' "$data/scenes/taylor_bar.toml")"
mkdir -p "$work/elsewhere"
(cd "$work/elsewhere" && "$prefix/bin/mfstab" bridging figure7 --output-dir "$work/f7") > "$work/f7.txt" 2>&1
check "the installed mfstab bridging figure7 runs from a folder without scenes" test $? -eq 0 ||
  show "$work/f7.txt"
echo "unknown_key = 1" >> "$data/scenes/chain_bridging.toml"
(cd "$work/elsewhere" && "$prefix/bin/mfstab" bridging figure7 --output-dir "$work/f7b") > "$work/f7b.txt" 2>&1
check "a damaged installed scene is refused (exit 2)" test $? -eq 2
check "the message names the installed scene" grep -qF "$data/scenes" "$work/f7b.txt" ||
  show "$work/f7b.txt"

# (1) CMake: find_package(mfstab) from the prefix, link mfstab::analysis (in the background while
# (2) compiles the same file through pkg-config)
(cmake -S "$here" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$prefix" \
   -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF > "$work/cmake.log" 2>&1 &&
   cmake --build "$work/consumer" >> "$work/cmake.log" 2>&1) &
cmake_job=$!
export PKG_CONFIG_PATH="${pc%/*}"
flags="$(pkg-config --cflags --libs mfstab 2> "$work/pc.log")"
check "pkg-config --cflags --libs mfstab exits 0" test $? -eq 0 || show "$work/pc.log"
check "pkg-config's include folder is the prefix's" \
  test "$(realpath "$(pkg-config --variable=includedir mfstab)")" = "$(realpath "$prefix/include")"
# shellcheck disable=SC2086
c++ -std=c++17 "$here/verdict.cpp" -o "$work/verdict_pc" $flags > "$work/cxx.log" 2>&1
check "the consumer compiles and links with pkg-config's flags" test $? -eq 0 || show "$work/cxx.log"
check "the pkg-config build prints the verdict" test "$("$work/verdict_pc")" = "$expected"

wait "$cmake_job"
check "the consumer configures and builds with find_package(mfstab)" test $? -eq 0 ||
  show "$work/cmake.log"
check "find_package found the installed package, not the build tree" \
  grep -q "^mfstab_DIR:PATH=$prefix/" "$work/consumer/CMakeCache.txt"
"$work/consumer/verdict" > "$work/verdict.txt"
check "the CMake consumer runs" test $? -eq 0
check "the CMake consumer prints the verdict: $expected" grep -qxF "$expected" "$work/verdict.txt" ||
  show "$work/verdict.txt"
exit $fail
