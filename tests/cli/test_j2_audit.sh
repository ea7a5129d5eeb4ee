#!/usr/bin/env bash
# mfstab audit of a J2 run (a short coarse Taylor bar without stabilisation): every point is
# analysed at its own plastic state; the audit's plastic point and the stabilisation criterion's
# deciding state are repeated by `mfstab point --material j2` (an independent path: its own options,
# its own analyser) and must agree; bad input exits 2 with no audit file: a J2 run on a scheme that
# cannot carry history (Shepard gradients), and a frame with a negative plastic strain.
#   bash tests/cli/test_j2_audit.sh build/cli/mfstab
set -u
mfstab="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
here="$(cd "$(dirname "$0")" && pwd)"
scene="$here/../../solver/scenes/taylor_bar.toml"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail=0
check() { # description, condition...
  local what="$1"; shift
  if "$@"; then echo "ok: $what"; else echo "FAILED: $what"; fail=1; fi
}
bar=(--set discretisation.stabilisation=0 --set run.end_time=6e-6 --set run.output_every=40
  --set run.vtk_format=ascii --set mesh.cache="$work/meshes")
audit=(--no-plot --no-cache --k-samples 3 --tolerance 1e-2 --threads 2)

"$mfstab" run "$scene" --output "$work/bar" "${bar[@]}" > "$work/run.txt" 2>&1
check "the J2 bar runs" grep -qF "wrote $work/bar/summary.json" "$work/run.txt"
check "its frames carry C^p^-1" grep -qF 'Name="plastic_metric_inverse"' "$work/bar/stress_points_000001.vtu"
check "and the J2 constants" grep -qF 'Name="j2_yield_stress_Pa"' "$work/bar/stress_points_000001.vtu"

"$mfstab" audit "$work/bar" "${audit[@]}" --stabilisation 0:0.4:5 > "$work/audit.txt" 2> "$work/err.txt"
rc=$?
check "the audit of the J2 run exits 0 (got $rc)" test "$rc" -eq 0
[ "$rc" -eq 0 ] || sed 's/^/    stderr: /' "$work/err.txt"
check "it analyses each point's own J2 state" grep -qF "states: each point's own J2 state" "$work/audit.txt"
check "it prints the criterion" grep -qF "no method-only instability from" "$work/audit.txt"

# the cross-checks: point at the audit's first plastic soft mode (else its worst state) and at the
# criterion's deciding state one grid step below and at the answer
/usr/bin/python3 - "$work" <<'EOF' > "$work/cases.txt"
import json, sys
work = sys.argv[1]
a = json.load(open(f"{work}/bar/audit.json"))
c = json.load(open(f"{work}/bar/stabilisation_criterion.json"))
assert a["frames"][-1]["plastic_loading"] > 0, "no point yields in the last frame"
w = a["first_plastic_soft_mode"] or a["first_plastic_method_only_instability"]
assert w and w["plastic_loading"], "no plastic state flagged"
h = json.load(open(f"{work}/bar/summary.json"))["scene_values"]
def case(name, F, C, eps, alpha, verdict, r, rm):
    flat = lambda M: ",".join(repr(v) for row in M for v in row)
    print(name, flat(F), flat(C), repr(eps), repr(alpha), verdict, repr(r), repr(rm))
case("audit", w["F"], w["plastic_metric_inverse"], w["equivalent_plastic_strain"], 0.0,
     w["verdict"], w["min_normalised"], w["material_min_normalised"])
d = c["decided_soft_mode"]
i = c["alphas"].index(c["no_soft_mode_alpha"])
b = d["one_step_below"]
case("below", d["F"], d["plastic_metric_inverse"], d["equivalent_plastic_strain"],
     c["alphas"][i - 1], b["verdict"], b["min_normalised"], b["material_min_normalised"])
case("answer", d["F"], d["plastic_metric_inverse"], d["equivalent_plastic_strain"],
     c["alphas"][i], "-", float("nan"), float("nan"))
print("softness", c["min_softness"])
EOF
check "the audit flags a plastic state and the criterion decides on one" test "$(wc -l < "$work/cases.txt")" -eq 4
softness=$(awk '$1 == "softness" {print $2}' "$work/cases.txt")
while read -r name F C eps alpha verdict r rm; do
  [ "$name" = softness ] && continue
  "$mfstab" point --dimension 3 --material j2 --density 8930 --spacing 0.001 --k-samples 3 \
    --j2-constants 117000,0.35,400,100 --F "$F" --plastic-metric "$C" --plastic-strain "$eps" \
    --stabilisation "$alpha" --output "$work/$name.json" > /dev/null 2> "$work/err.txt"
  check "point repeats the $name state" test -f "$work/$name.json"
  check "point agrees with the audit at the $name state" /usr/bin/python3 -c "
import json, math, sys
j = json.load(open('$work/$name.json'))['plastic_loading']
r, rm, s = float('$r'), float('$rm'), float('$softness')
soft = j['min_normalised'] < s * j['material_min_Q_over_mu0'] and j['material_verdict'] == 'stable'
if '$name' == 'answer':
    assert not soft and j['verdict'] != 'unstable', j          # the criterion's alpha holds
else:
    assert j['verdict'] == '$verdict', (j['verdict'], '$verdict')
    assert math.isclose(j['min_normalised'], r, rel_tol=1e-9, abs_tol=1e-12), (j['min_normalised'], r)
    assert math.isclose(j['material_min_Q_over_mu0'], rm, rel_tol=1e-9), (j['material_min_Q_over_mu0'], rm)
    assert soft or j['verdict'] == 'unstable'                   # flagged there
"
done < "$work/cases.txt"

expect2() { # description, expected stderr text, run folder
  local what="$1" text="$2" folder="$3"
  rm -f "$folder/audit.json"
  "$mfstab" audit "$folder" "${audit[@]}" > /dev/null 2> "$work/err.txt"
  local rc=$?
  check "$what exits 2 (got $rc)" test "$rc" -eq 2
  check "$what says: $text" grep -qF -- "$text" "$work/err.txt"
  grep -qF -- "$text" "$work/err.txt" || sed 's/^/    stderr: /' "$work/err.txt"
  check "$what writes no audit" test ! -e "$folder/audit.json"
}
"$mfstab" run "$scene" --output "$work/shepard" "${bar[@]}" --set run.end_time=1e-6 \
  --set discretisation.gradient=shepard > /dev/null 2>&1
expect2 "a J2 run with Shepard gradients" "one history cannot be every point's" "$work/shepard"
# a negative equivalent plastic strain written into the first point of a frame
/usr/bin/python3 - "$work/bar/stress_points_000001.vtu" <<'EOF'
import re, sys
p = sys.argv[1]
s = open(p).read()
m = re.search(r'Name="equivalent_plastic_strain"[^>]*>\s*(\S+)', s)
s = s[:m.start(1)] + "-0.1" + s[m.end(1):]
open(p, "w").write(s)
EOF
expect2 "a frame with a negative plastic strain" "eps_p = -0.1: must be >= 0" "$work/bar"
exit "$fail"
