#!/usr/bin/env bash
# The frames mfstab writes, read by VTK itself (Debian's python3-vtk9, the reader ParaView uses):
# a run's binary frames (the default, appended raw) hold the same numbers as the same run's ASCII
# frames (12 digits), and an audit's frames carry their typed fields and the verdict legend.
# Skipped (77) without python3-vtk9 (scripts/install_dependencies.sh installs it).
set -u
mfstab="$1"
here="$(cd "$(dirname "$0")" && pwd)"
python=/usr/bin/python3
"$python" -c "import vtk" 2> /dev/null || { echo "skipped: python3-vtk9 is not installed"; exit 77; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
scene="$here/../../solver/scenes/plate_pull.toml"
small=(--set plate.cells1=12 --set plate.cells2=10 --set run.end_time=1e-3 --set run.output_every=20)
"$mfstab" run "$scene" "${small[@]}" --output "$work/binary" > /dev/null 2>&1 || { echo "FAILED: binary run"; exit 1; }
"$mfstab" run "$scene" "${small[@]}" --set run.vtk_format=ascii --output "$work/ascii" > /dev/null 2>&1 ||
  { echo "FAILED: ASCII run"; exit 1; }
"$mfstab" audit "$work/binary" --no-plot > /dev/null 2>&1 || { echo "FAILED: audit"; exit 1; }
"$python" - "$work" <<'PY'
import glob, os, sys
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

work = sys.argv[1]
fail = 0
def check(what, ok):
    global fail
    print(("ok: " if ok else "FAILED: ") + what)
    fail |= not ok

def read(path):
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()

def arrays(grid):
    pd = grid.GetPointData()
    out = {pd.GetArrayName(i): vtk_to_numpy(pd.GetArray(i)) for i in range(pd.GetNumberOfArrays())}
    out["(points)"] = vtk_to_numpy(grid.GetPoints().GetData())
    return out

binary = sorted(glob.glob(work + "/binary/particles_0*.vtu") + glob.glob(work + "/binary/stress_points_0*.vtu"))
check("the binary run wrote frames (%d)" % len(binary), len(binary) >= 4)
check("... in the appended raw layout", all(b'<AppendedData encoding="raw">' in open(f, "rb").read() for f in binary))
worst = 0.0
for f in binary:
    a = arrays(read(f))
    b = arrays(read(work + "/ascii/" + os.path.basename(f)))
    if set(a) != set(b) or not a["(points)"].size:
        check("%s: the same arrays as its ASCII twin" % os.path.basename(f), False)
        continue
    for name in a:
        scale = max(1e-300, float(np.abs(b[name]).max()))
        worst = max(worst, float(np.abs(a[name] - b[name]).max()) / scale)
check("VTK reads binary frames equal to the ASCII frames to 12 digits (worst %.1e)" % worst, worst < 1e-11)

audit = sorted(glob.glob(work + "/binary/audit_0*.vtu"))
check("the audit wrote a frame per run frame (%d)" % len(audit), len(audit) == len(glob.glob(work + "/binary/stress_points_0*.vtu")))
g = read(audit[-1])
pd = g.GetPointData()
types = {pd.GetArrayName(i): pd.GetArray(i).GetDataTypeAsString() for i in range(pd.GetNumberOfArrays())}
check("audit fields typed: verdict %s, growth %s" % (types.get("verdict"), types.get("growth_rate_1_s")),
      types.get("verdict") == "unsigned char" and types.get("growth_rate_1_s") == "float")
fd = g.GetFieldData()
legend = {fd.GetArrayName(i): fd.GetArray(i).GetValue(0) for i in range(fd.GetNumberOfArrays())}
check("the verdict legend is field data", legend.get("verdict_2_unstable") == 2)
carrying_F = [read(sorted(glob.glob(work + "/binary/%s_0*.vtu" % k))[-1]) for k in ("particles", "stress_points")]
n_F = sum(x.GetNumberOfPoints() for x in carrying_F if x.GetPointData().GetArray("F") is not None)
check("the audit frame holds every point that carries F (%d)" % n_F, g.GetNumberOfPoints() == n_F)
check("one vertex cell per point", g.GetNumberOfCells() == g.GetNumberOfPoints())
sys.exit(1 if fail else 0)
PY
