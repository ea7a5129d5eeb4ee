#!/usr/bin/env bash
# mfstab point --scheme pysph-elastic (issue 25): PySPH's ElasticSolidsScheme by its own parameter
# names. Checks that the help names PySPH's files and mfstab's differences; that the defaults
# (artificial_stress_eps = 0.3, n = 4) remove the longitudinal (pi, 0) mode of a stretched lattice
# while the transverse one still grows (tests/pysph/SCHEME.md, measured in PySPH) and that
# artificial_stress_eps=0 brings the longitudinal one back; that the JSON record and the printed
# "uses N %" agree with dt / dt_crit; that a state with no growing root has a critical step at or
# below 2 / max|lambda| for EPEC (|1 + z + z^2/2| <= 1 needs |z| <= 2 on the real axis).
set -u
mfstab="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail=0
check() { # check <what> <command...>: the command must succeed
  local what="$1"; shift
  if "$@"; then echo "ok: $what"; else echo "FAILED: $what"; fail=1; fi
}
py=/usr/bin/python3

"$mfstab" point --help > "$work/help.txt"
check "help names PySPH's source files" grep -q "pysph/sph/solid_mech/basic.py, MonaghanArtificialStress" "$work/help.txt"
check "help says where mfstab differs" grep -q "where mfstab differs" "$work/help.txt"
check "help names the defaults" grep -q "artificial_stress_eps = 0.3" "$work/help.txt"

"$mfstab" point --scheme pysph-elastic --lambda1 1.05 --output "$work/on.json" > "$work/on.txt"
check "stretched, defaults: exit 0, unstable" grep -q "^verdict: unstable" "$work/on.txt"
"$mfstab" point --scheme pysph-elastic --lambda1 1.05 --set artificial_stress_eps=0 \
  --output "$work/off.json" > "$work/off.txt"
check "eps = 0.3 removes the longitudinal (pi, 0) mode, the transverse one grows; eps = 0 brings it back" \
  $py - "$work/on.json" "$work/off.json" <<'PY'
import json, sys
on, off = (json.load(open(f))["modes"] for f in sys.argv[1:3])
assert on["pi0-long"]["growth_rate_per_s"] < 0, on["pi0-long"]
assert on["pi0-trans"]["growth_rate_per_s"] > 0, on["pi0-trans"]
assert off["pi0-long"]["growth_rate_per_s"] > 0, off["pi0-long"]
PY

"$mfstab" point --scheme pysph-elastic --lambda1 1 --set kernel=WendlandQuintic --dt 1e-5 \
  --viscosity always-on --output "$work/rest.json" > "$work/rest.txt"
check "unstretched: no growing root" grep -qE "^verdict: (stable|neutral)" "$work/rest.txt"
check "the printed percentages are dt / dt_crit of the record, EPEC within 2 / max|lambda|" \
  $py - "$work/rest.json" "$work/rest.txt" <<'PY'
import json, re, sys
j = json.load(open(sys.argv[1]))
text = open(sys.argv[2]).read()
m = re.search(r"uses ([0-9.e+-]+) % of the critical step of EPEC, ([0-9.e+-]+) % of leapfrog", text)
assert m, text
for key, printed in (("epec", m.group(1)), ("leapfrog", m.group(2))):
    step = j[key]
    assert not step["unstable_for_every_dt"], step
    assert abs(100 * j["dt_s"] / step["critical_dt_s"] - float(printed)) < 1e-6 * float(printed)
    assert abs(step["dt_over_critical"] * step["critical_dt_s"] - j["dt_s"]) < 1e-12 * j["dt_s"]
epec = j["epec"]
assert epec["critical_dt_s"] * epec["max_abs_lambda_per_s"] <= 2.0 * (1 + 1e-6), epec
PY

# map --scheme: each state's growth rate is point --scheme's at that F; a lattice stretched beyond
# the support (lambda > 2 hdx = 2.6 in both directions) has no pairs left: neutral
"$mfstab" map --scheme pysph-elastic --lambda1 1:1.1:3 --lambda2 1:2.7:2 --no-refine \
  --output "$work/map.csv" > "$work/map.txt" 2>&1 || cat "$work/map.txt"
"$mfstab" point --scheme pysph-elastic --lambda1 1.1 --no-refine --output "$work/p11.json" > /dev/null
check "map --scheme: verdicts and rates as point --scheme's; disconnected lattice neutral" \
  $py - "$work/map.csv" "$work/p11.json" <<'PY'
import csv, json, sys
rows = {(float(r["lambda1"]), float(r["lambda2"])): r for r in csv.DictReader(open(sys.argv[1]))}
assert rows[(1.0, 1.0)]["verdict"] == "neutral", rows[(1.0, 1.0)]
point = json.load(open(sys.argv[2]))
state = rows[(1.1, 1.0)]
assert state["verdict"] == point["verdict"] == "unstable", (state, point["verdict"])
assert abs(float(state["growth_rate"]) - point["growth_rate_per_s"]) < 1e-9 * point["growth_rate_per_s"]
assert json.load(open(sys.argv[1] + ".json"))["scheme"] == "pysph-elastic"
PY
"$mfstab" map --scheme pysph-elastic --lambda1 2.7:2.8:2 --lambda2 2.7:2.8:2 --no-boundary \
  --output "$work/apart.csv" > /dev/null 2>&1
check "beyond the support in both directions: neutral" \
  $py -c "import csv,sys; v={r['verdict'] for r in csv.DictReader(open(sys.argv[1]))}; assert v == {'neutral'}, v" "$work/apart.csv"

echo "scheme point: done"
exit "$fail"
