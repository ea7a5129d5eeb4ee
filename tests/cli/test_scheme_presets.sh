#!/usr/bin/env bash
# mfstab point|map --scheme lammps-smd-tlsph|sphinxsys-tl (issue 25 item 4): the total-Lagrangian
# presets by the codes' own parameter names. Checks that the help names the codes' files and where
# mfstab differs; that LAMMPS's shipped setting (hg = 10, h = 2.01 dx) is stable at rest and hg=0
# leaves it neutral with zero-energy modes at (pi, 0) and (pi, pi) (issue 25's acceptance); that
# map --scheme gives point --scheme's verdicts; that bad parameters exit 2 naming the value and
# what is allowed, with no file written.
set -u
mfstab="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail=0
check() { # check <what> <command...>: the command must succeed
  local what="$1"; shift
  if "$@"; then echo "ok: $what"; else echo "FAILED: $what"; fail=1; fi
}
refused() { # refused <what> <expected text> <args...>: exit 2, the text on stderr, no file
  local what="$1" text="$2"; shift 2
  "$mfstab" "$@" --output "$work/bad.json" > /dev/null 2> "$work/err.txt"
  local code=$?
  if [ "$code" -eq 2 ] && grep -qF -- "$text" "$work/err.txt" && [ ! -e "$work/bad.json" ]; then
    echo "ok: $what"
  else
    echo "FAILED: $what (exit $code)"; cat "$work/err.txt"; fail=1
  fi
}
py=/usr/bin/python3

"$mfstab" point --help > "$work/help.txt"
check "help names LAMMPS's source file" grep -q "src/MACHDYN/pair_smd_tlsph.cpp" "$work/help.txt"
check "help names SPHinXsys's source files" grep -q "elastic_dynamics.cpp, Integration1stHalfPK2" "$work/help.txt"
check "help names the shipped hg" grep -q "hg = 10" "$work/help.txt"
check "help says the viscosity is left out" grep -q "artificial viscosity (Q1) is not analysed" "$work/help.txt"

"$mfstab" point --scheme lammps-smd-tlsph --output "$work/hg.json" > "$work/hg.txt"
check "LAMMPS shipped setting at rest: stable" grep -q "^verdict: stable" "$work/hg.txt"
"$mfstab" point --scheme lammps-smd-tlsph --set hg=0 --output "$work/nohg.json" > "$work/nohg.txt"
check "hg = 0: neutral, zero modes at (pi, 0) and (pi, pi); hg = 10 lifts them" \
  $py - "$work/hg.json" "$work/nohg.json" <<'PY'
import json, sys
on, off = (json.load(open(f)) for f in sys.argv[1:3])
assert off["verdict"] == "neutral", off["verdict"]
scale = max(abs(w) for m in on["zone_modes_omega2_rad2_per_s2"].values() for w in m)
for name in ("(pi, 0)", "(pi, pi)"):
    assert max(abs(w) for w in off["zone_modes_omega2_rad2_per_s2"][name]) < 1e-9 * scale, off
    assert min(on["zone_modes_omega2_rad2_per_s2"][name]) > 1e-3 * scale, on
assert on["scheme_discretisation"]["pair_penalty"] == {"kind": "lammps", "amplitude": 10.0}
PY

"$mfstab" point --scheme sphinxsys-tl --set xi=2 --lambda1 1.1 --output "$work/sx.json" > /dev/null
"$mfstab" map --scheme sphinxsys-tl --set xi=2 --lambda1 1:1.1:2 --lambda2 1:1.1:2 --no-refine \
  --no-boundary --output "$work/map.csv" > "$work/map.txt" 2>&1 || cat "$work/map.txt"
"$mfstab" point --scheme sphinxsys-tl --set xi=2 --lambda1 1.1 --no-refine --output "$work/p.json" > /dev/null
check "map --scheme sphinxsys-tl: the verdict of point --scheme at lambda1 = 1.1" \
  $py - "$work/map.csv" "$work/p.json" <<'PY'
import csv, json, sys
rows = {(float(r["lambda1"]), float(r["lambda2"])): r for r in csv.DictReader(open(sys.argv[1]))}
point = json.load(open(sys.argv[2]))
assert rows[(1.1, 1.0)]["verdict"] == point["verdict"], (rows[(1.1, 1.0)], point["verdict"])
assert json.load(open(sys.argv[1] + ".json"))["scheme"] == "sphinxsys-tl"
PY

refused "hg < 0 refused" "hg=-1: lammps-smd-tlsph's hg allowed 0 to 1000" \
  point --scheme lammps-smd-tlsph --set hg=-1
refused "unknown parameter refused, the names listed" "has no parameter 'alpha'; allowed rho0, E" \
  point --scheme lammps-smd-tlsph --set alpha=1
refused "artificial viscosity refused" "Q1=0.06: lammps-smd-tlsph's Q1 allowed 0 to 0" \
  point --scheme lammps-smd-tlsph --set Q1=0.06
refused "not a number refused" "xi=two: sphinxsys-tl's xi must be a finite number" \
  point --scheme sphinxsys-tl --set xi=two
refused "unknown scheme refused, the schemes listed" "--scheme 'lammps': allowed pysph-elastic | lammps-smd-tlsph | sphinxsys-tl" \
  point --scheme lammps
refused "--dt with a total-Lagrangian scheme refused" "--dt with --scheme sphinxsys-tl: not offered" \
  point --scheme sphinxsys-tl --dt 1e-6
refused "map: hg < 0 refused" "hg=-2" map --scheme lammps-smd-tlsph --set hg=-2 --lambda1 1:1.1:2 --lambda2 1:1.1:2

echo "scheme presets: done"
exit "$fail"
