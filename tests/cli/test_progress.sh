#!/usr/bin/env bash
# Feedback: a progress bar on a terminal (util-linux `script` gives the program one) for map, exact,
# figure1 and report, none when stderr is a file; a --set key typo is answered with the nearest key.
#   bash tests/cli/test_progress.sh build/cli/mfstab
set -u
mfstab="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
source_dir="$(cd "$(dirname "$0")/../.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
fail=0
check() { # description, condition...
  local what="$1"; shift
  if "$@"; then echo "ok: $what"; else echo "FAILED: $what"; fail=1; fi
}
on_terminal() { # output file, command...: the command's terminal output (stdout to /dev/null)
  local out="$1"; shift
  script -qec "$* > /dev/null" /dev/null | tr '\r' '\n' > "$out"
}
if command -v script > /dev/null; then
  on_terminal map.tty "$mfstab" map --kernel eulerian --lambda1 0.6:1.6:12 --lambda2 0.6:1.6:12 \
    --k-samples 4 --output m.csv
  check "map draws a bar on a terminal" grep -q "eulerian map \[#*\] 100% (144/144)" map.tty
  check "... and counts the boundary's bisections after the grid" grep -q "100% + [0-9]* more (boundary)" map.tty
  on_terminal exact.tty "$mfstab" exact --lambda1 0.6:1.6:12 --lambda2 0.6:1.6:12 --output e.csv
  check "exact draws a bar" grep -q "exact map \[#*\] 100% (144/144)" exact.tty
  on_terminal report.tty "$mfstab" report m.csv --output r.html --branch-states 16
  check "report draws a bar" grep -q "report: branches \[#*\] 100% (16/16)" report.tty
  on_terminal figure1.tty "$mfstab" figure1 --resolution 5 --eulerian-resolution 5 --output-dir f1
  check "figure1 draws bars for both panels" test "$(grep -c "map \[#*\] 100% (25/25)" figure1.tty)" -ge 2
else
  echo "SKIPPED: no util-linux script for a terminal"
fi
"$mfstab" map --kernel eulerian --lambda1 0.6:1.6:12 --lambda2 0.6:1.6:12 --k-samples 4 \
  --output m2.csv > /dev/null 2> map.err
check "map writes nothing on stderr when it is not a terminal" test ! -s map.err
cp "$source_dir/solver/scenes/periodic_patch.toml" patch.toml
"$mfstab" run patch.toml --set state.lambda11=1.2 --dry-run > out.txt 2> err.txt
check "a --set key typo exits 2" test $? -eq 2
check "... naming the nearest known key" grep -qF "unknown key(s) state.lambda11 (did you mean state.lambda1?)" err.txt
"$mfstab" run patch.toml --set patch.cels=4 --set run.peroids=3 --dry-run > out.txt 2> err.txt
check "each typo gets its own guess" \
  grep -qF "patch.cels (did you mean patch.cells?), run.peroids (did you mean run.periods?)" err.txt
"$mfstab" run patch.toml --set colour.red=1 --dry-run > out.txt 2> err.txt
check "a key near none gets no guess" test -z "$(grep "did you mean" err.txt)"
exit $fail
