#!/usr/bin/env bash
# mfstab point --material j2: both verdicts printed and recorded; the J2 state's bad inputs exit 2
# naming the value and what is allowed, and write no file.
#   bash tests/cli/test_j2_point.sh build/cli/mfstab
set -u
mfstab="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
fail=0
check() { # description, condition...
  local what="$1"; shift
  if "$@"; then echo "ok: $what"; else echo "FAILED: $what"; fail=1; fi
}
bad() { # description, expected stderr text, arguments...
  local what="$1" text="$2"; shift 2
  "$mfstab" point --material j2 --k-samples 4 --output bad.json "$@" > out.txt 2> err.txt
  local rc=$?
  check "$what exits 2 (got $rc)" test "$rc" -eq 2
  check "$what says: $text" grep -qF -- "$text" err.txt
  grep -qF -- "$text" err.txt || sed 's/^/    stderr: /' err.txt
  check "$what writes no file" test ! -e bad.json
}

# a state on the yield surface: the history committed at F = [[1, 0.01], [0, 1]] by the solver
# would be needed; a virgin state beyond yield is plastic (dgamma > 0) and has both verdicts
"$mfstab" point --material j2 --F 1,0.01,0,1 --density 8930 --k-samples 4 --output j2.json \
  > out.txt 2> err.txt
rc=$?
check "a plastic J2 state runs (exit $rc)" test "$rc" -eq 0
check "it says where the trial is" grep -qF "trial f / sigma_y" out.txt
check "it prints the loading verdict" grep -qF "plastic loading (consistent tangent):" out.txt
check "it prints the unloading verdict" grep -qF "elastic unloading (elastic tangent at b^e):" out.txt
check "each beside the material's" test "$(grep -c "material (acoustic tensor" out.txt)" -eq 2
check "the record has both" /usr/bin/python3 -c "
import json; j = json.load(open('j2.json'))
assert j['plastic_loading']['verdict'] and j['elastic_unloading']['verdict']
assert j['state']['position'].startswith('plastic')"

bad "a negative plastic strain" "plastic strain eps_p = -0.1: must be >= 0" --plastic-strain -0.1
bad "a C^p^-1 that is not isochoric" "det C^p^-1 = 1.2: plastic flow is isochoric" \
  --plastic-metric 1.2,0,0,0,1,0,0,0,1
bad "a b^e that is not SPD" "b^e has eigenvalue" --elastic-left-cauchy-green -1,0,0,0,-1,0,0,0,1
bad "a b^e that does not match F" "does not match F" --F 1.01,0,0,1 \
  --elastic-left-cauchy-green 1,0,0,0,1,0,0,0,1
bad "both histories" "both given" --plastic-metric 1,0,0,0,1,0,0,0,1 \
  --elastic-left-cauchy-green 1,0,0,0,1,0,0,0,1
bad "a scheme that cannot carry history" "so one history cannot be every point's" \
  --gradient shepard --F 1.01,0,0,1
bad "bad constants" "expected four numbers" --j2-constants 1,2,3
"$mfstab" point --plastic-strain 0.1 > out.txt 2> err.txt
rc=$?
check "a J2 option without --material j2 exits 2 (got $rc)" test "$rc" -eq 2
check "and names it" grep -qF -- "--plastic-strain with --material paper" err.txt
exit "$fail"
