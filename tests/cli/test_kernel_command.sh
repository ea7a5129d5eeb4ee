#!/usr/bin/env bash
# mfstab kernel: the report of a production code's kernel (the numbers are tested in Catch2, here
# the program): its text and its JSON file, written whole. Its bad inputs are in test_bad_inputs.sh.
set -u
mfstab="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail=0
check() { # description, condition...
  local what="$1"; shift
  if "$@"; then echo "ok: $what"; else echo "FAILED: $what"; fail=1; fi
}
mkdir -p "$work/good"
"$mfstab" kernel cubic --convention pysph --hdx 1.3 --output "$work/good/cubic.json" \
  > "$work/cubic.txt" 2> "$work/stderr.txt"
check "kernel cubic --convention pysph --hdx 1.3 exits 0" test $? -eq 0
sed 's/^/    /' "$work/cubic.txt"
check "the cubic spline's W'' changes sign at r/h = 2/3" grep -qF "r/h = 0.666666666667" "$work/cubic.txt"
check "tension unstable at hdx = 1.3" grep -qF "tension: unstable" "$work/cubic.txt"
check "only the JSON file in its folder (no temporary left)" \
  test "$(ls "$work/good")" = "cubic.json"
check "the JSON file parses and records the command line and the verdicts" /usr/bin/python3 -c "
import json, sys
j = json.load(open('$work/good/cubic.json'))
assert j['command_line'].endswith('--output $work/good/cubic.json'), j['command_line']
assert j['convention']['name_in_code'] == 'CubicSpline'
assert abs(j['h_over_dx'] - 1.3) < 1e-12 and abs(j['support_ratio'] - 2.6) < 1e-12
assert abs(j['normalisation']['integral'] - 1) < 1e-12
assert j['swegle']['tension'] == 'unstable' and j['swegle']['compression'] == 'stable'
assert j['fourier']['negative'] is True or j['dimension'] == 1
"
"$mfstab" kernel --help > "$work/help.txt"
check "the help names the units and the conventions" grep -qF "R0/dx (dimensionless" "$work/help.txt"
exit $fail
