#!/usr/bin/env bash
# Outputs that explain themselves (issue 14, item 5): every map sidecar names its CSV's columns with
# their units, exact writes its own column names, degenerate states say why, the point record holds
# what point prints, summary.json and modes.json record version, git revision and command line,
# mode files keep the mesh's triangles with omega^2 as field data and a modes.pvd, particle frames
# carry ids and volumes, map --vtk writes a VTK image of verdict codes.
#   bash tests/cli/test_outputs.sh build/cli/mfstab
set -u
mfstab="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
source_dir="$(cd "$(dirname "$0")/../.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
fail=0
"$mfstab" map --kernel eulerian --lambda1 0.6:2.6:6 --lambda2 0.6:2.6:5 --k-samples 4 \
  --output m.csv --vtk m.vti > /dev/null 2>&1 || { echo "FAILED: map"; fail=1; }
"$mfstab" exact --lambda1 0.6:2.6:6 --lambda2 0.6:2.6:5 --output e.csv > /dev/null 2>&1 ||
  { echo "FAILED: exact"; fail=1; }
"$mfstab" point --kernel eulerian --lambda1 1.1 --points-per-leg 2 --output b.csv > point.txt 2>&1 ||
  { echo "FAILED: point"; fail=1; }
"$mfstab" point --kernel eulerian --lambda1 2.6 --lambda2 0.6 --output d.csv > dpoint.txt 2>&1 ||
  { echo "FAILED: point at a degenerate state"; fail=1; }
"$mfstab" modes --mesh "$source_dir/analysis/meshes/plate_with_hole.msh" --modes 4 --output modes \
  > modes.txt 2>&1 || { echo "FAILED: modes"; cat modes.txt; fail=1; }
# (ASCII frames, parsed as XML below; tests/cli/test_vtk_files.sh reads the binary ones with VTK)
"$mfstab" run "$source_dir/solver/scenes/periodic_patch.toml" --set patch.cells=4 \
  --set run.vtk=true --set run.vtk_format=ascii --output run > run.txt 2>&1 || { echo "FAILED: run"; cat run.txt; fail=1; }
/usr/bin/python3 - "$source_dir" <<'PY' || fail=1
import csv, glob, json, re, sys
import xml.etree.ElementTree as ET
ok = True
def check(what, cond):
    global ok
    print(("ok: " if cond else "FAILED: ") + what)
    ok = ok and bool(cond)

side = json.load(open("m.csv.json"))
header = open("m.csv").readline().strip().split(",")
cols = side.get("columns", [])
check("the map sidecar names every CSV column in order", [c["name"] for c in cols] == header)
check("... each with a unit", all("unit" in c for c in cols) and
      dict((c["name"], c["unit"]) for c in cols)["growth_rate"] == "1/s")
rows = list(csv.DictReader(open("m.csv")))
degenerate = [r for r in rows if r["verdict"] == "degenerate"]
reasons = side.get("degenerate_states", [])
check("the stretched Eulerian map has degenerate states (%d)" % len(degenerate), degenerate)
check("the sidecar gives each degenerate state its reason", len(reasons) == len(degenerate) and
      all(r["reason"] for r in reasons))
check("... at the states of the CSV", len(reasons) == len(degenerate) and all(
      abs(float(d["lambda1"]) - r["lambda1"]) < 1e-9 and abs(float(d["lambda2"]) - r["lambda2"]) < 1e-9
      for d, r in zip(degenerate, reasons)))
check("... saying what broke (%s)" % reasons[0]["reason"][:60] if reasons else "no reasons",
      reasons and re.search("moment matrix|neighbour|det F", reasons[0]["reason"]))

eh = open("e.csv").readline().strip().split(",")
check("exact writes its own column names", eh[3:8] == ["min_Q_over_rho0", "growth_per_kappa", "N1", "N2", "min_Q_over_mu0"])
es = json.load(open("e.csv.json"))
check("... and its sidecar names them with units", [c["name"] for c in es["columns"]] == eh and
      es["columns"][3]["unit"] == "m^2/s^2")
erows = list(csv.DictReader(open("e.csv")))
check("... N is a unit direction", all(abs(float(r["N1"])**2 + float(r["N2"])**2 - 1) < 1e-9 for r in erows))

p = json.load(open("b.csv.json"))
out = open("point.txt").read()
for key in ("verdict", "growth_rate_per_s", "critical_k_rad_per_m", "critical_k_pi_over_h",
            "min_normalised", "min_omega2_rad2_per_s2", "max_omega_rad_per_s", "polarisation",
            "material_verdict", "material_min_Q_over_mu0", "instability_of", "quadrature_points_carry",
            "version", "git_revision", "command_line", "columns"):
    check("the point record has " + key, key in p)
m = re.search(r"min omega\^2 = ([-0-9.e+]+)", out)
check("... its min omega^2 is the one printed", m and abs(float(m.group(1)) - p["min_omega2_rad2_per_s2"]) <= 1e-11 * abs(p["min_omega2_rad2_per_s2"]))
check("... and it says whose instability (%s)" % p.get("instability_of"), p.get("instability_of") == "method")

d = json.load(open("d.csv.json"))
check("a degenerate point's record says why (%s)" % d.get("reason", "")[:50],
      d["verdict"] == "degenerate" and "moment matrix" in d.get("reason", ""))
check("... and its branch CSV is the header alone", len(open("d.csv").read().splitlines()) == 1)
s = json.load(open("run/summary.json"))
for key in ("version", "git_revision", "command_line"):
    check("summary.json records " + key, s.get(key))
check("summary.json's command line is this run's", "--set patch.cells=4" in s.get("command_line", ""))
frames = sorted(glob.glob("run/particles_*.vtu"))
check("the run wrote particle frames", frames)
if frames:
    names = [a.get("Name") for a in ET.parse(frames[0]).iter("DataArray")]
    check("particle frames carry particle_id and lumped_volume", "particle_id" in names and "lumped_volume" in names)
    vol = [a for a in ET.parse(frames[0]).iter("DataArray") if a.get("Name") == "lumped_volume"][0]
    check("... the volumes are h^2 = 1e-6 m^2 on the centre lattice",
          all(abs(float(v) - 1e-6) < 1e-15 for v in vol.text.split()))

mj = json.load(open("modes/modes.json"))
for key in ("version", "git_revision", "command_line"):
    check("modes.json records " + key, mj.get(key))
check("modes.json records the mesh as the arrangement", mj["discretisation"]["arrangement"].startswith("mesh "))
msh = open(sys.argv[1] + "/analysis/meshes/plate_with_hole.msh").read()
vtu = ET.parse("modes/mode_000.vtu")
piece = vtu.find(".//Piece")
types = [a for a in vtu.iter("DataArray") if a.get("Name") == "types"][0].text.split()
check("mode files keep the mesh's triangles (%s cells)" % piece.get("NumberOfCells"),
      int(piece.get("NumberOfCells")) > int(piece.get("NumberOfPoints")) and set(types) == {"5"})
fd = {a.get("Name"): float(a.text) for a in vtu.find(".//FieldData").iter("DataArray")}
mcsv = list(csv.DictReader(open("modes/modes.csv")))
check("... with omega^2 as field data, the modes.csv value", abs(fd["omega2_re_rad2_s2"] - float(mcsv[0]["omega2_re"])) <= 1e-9 * max(1, abs(fd["omega2_re_rad2_s2"])))
pvd = [d.get("file") for d in ET.parse("modes/modes.pvd").iter("DataSet")]
check("modes.pvd lists the %d mode files" % len(mcsv), pvd == ["mode_%03d.vtu" % i for i in range(len(mcsv))])

vti = ET.parse("m.vti")
img = vti.find("ImageData")
check("map --vtk writes an image of the 6 x 5 grid", img is not None and img.get("WholeExtent") == "0 5 0 4 0 0")
codes = [a for a in vti.iter("DataArray") if a.get("Name") == "verdict_code"][0].text.split()
names = ["stable", "neutral", "unstable", "degenerate"]
check("... its verdict codes are the CSV's verdicts", [names[int(c)] for c in codes] == [r["verdict"] for r in rows])
sys.exit(0 if ok else 1)
PY
exit $fail
