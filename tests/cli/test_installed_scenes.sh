#!/usr/bin/env bash
# The installed program finds its shipped scenes: `cmake --install` of a built tree into a
# temporary prefix puts solver/scenes and solver/meshes into P/share/mfstab/solver; run from a
# folder without them, the installed `mfstab bridging` reads the installed scenes (a damaged
# installed scene is refused by its installed path), and the Taylor bar's scene names its mesh
# beside it.
#   bash tests/cli/test_installed_scenes.sh build
set -u
build="$(cd "$1" && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"
fail=0
check() { # description, condition...
  local what="$1"; shift
  if "$@"; then echo "ok: $what"; else echo "FAILED: $what"; fail=1; return 1; fi
}
cmake --install "$build" --prefix "$prefix" > "$work/install.log" 2>&1
check "cmake --install into a temporary prefix exits 0" test $? -eq 0 || sed 's/^/    /' "$work/install.log"
data="$prefix/share/mfstab/solver"
check "the scenes are installed" test -f "$data/scenes/chain_bridging.toml"
check "the Taylor bar's mesh source is installed where its scene names it" \
  test -f "$data/scenes/$(sed -n 's/^geo *= *"\([^"]*\)".*/\1/p' "$data/scenes/taylor_bar.toml")"
cd "$work" # no solver/ folder here
"$prefix/bin/mfstab" bridging figure7 --output-dir "$work/f7" > "$work/f7.txt" 2>&1
check "the installed mfstab bridging figure7 runs from a folder without scenes" test $? -eq 0 ||
  sed 's/^/    /' "$work/f7.txt"
echo "unknown_key = 1" >> "$data/scenes/chain_bridging.toml"
"$prefix/bin/mfstab" bridging figure7 --output-dir "$work/f7b" > "$work/f7b.txt" 2>&1
rc=$?
check "a damaged installed scene is refused (exit 2)" test $rc -eq 2
check "the message names the installed scene" grep -qF "$data/scenes" "$work/f7b.txt" ||
  sed 's/^/    /' "$work/f7b.txt"
exit $fail
