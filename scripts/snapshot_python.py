"""Helpers of scripts/snapshot_outputs.sh, run by it in a case folder (with /usr/bin/python3):

    snapshot_python.py point|map|dispersion|modes|run   the Python module's main calls, each
        result written as <name>.json (arrays as nested lists, complex numbers as [re, im], floats
        by repr: exact; NaN as "nan"); an exception is recorded as {"error", "message"}
    snapshot_python.py seed-costs CACHE   every cost in the advisor's cost cache replaced by a fixed
        number from the candidate's label (a ranking by measured timings is not reproducible)
"""
import hashlib
import json
import sys

import numpy as np


def plain(v):
    if isinstance(v, dict):
        return {str(k): plain(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [plain(x) for x in v]
    if isinstance(v, np.ndarray):
        return plain(v.tolist())
    if isinstance(v, (complex, np.complexfloating)):
        return [float(v.real), float(v.imag)]
    if isinstance(v, np.generic):
        return v.item()
    if isinstance(v, float) and v != v:
        return "nan"
    return v


def record(name, call):
    try:
        out = {"result": plain(call())}
    except Exception as e:  # the error is behaviour too
        out = {"error": type(e).__name__, "message": str(e)}
    with open(name + ".json", "w") as f:
        json.dump(out, f, indent=1, sort_keys=True)
        f.write("\n")
    print(name, "error" if "error" in out else "ok")


def seed_costs(path):
    with open(path) as f:
        cache = json.load(f)
    n = 0
    for costs in cache.values():
        for label in costs:
            h = int(hashlib.sha256(label.encode()).hexdigest()[:12], 16) / 16.0**12
            # 1e-7 to 1e-6 s per particle-step
            costs[label] = float(f"{1e-7 * (1.0 + 9.0 * h):.6e}")
            n += 1
    with open(path, "w") as f:
        json.dump(cache, f, indent=1, sort_keys=True)
        f.write("\n")
    print(f"seeded {n} costs")


which = sys.argv[1] if len(sys.argv) > 1 else ""
if which == "seed-costs":
    seed_costs(sys.argv[2])
    sys.exit(0)
import mfstab  # noqa: E402 (not needed to seed the costs)

if which == "point":
    record("point_eulerian", lambda: mfstab.point(kernel="eulerian", lambda1=1.1, lambda2=1.0))
    record("point_rotated", lambda: mfstab.point(rotation=30.0))
    record("point_3d", lambda: mfstab.point(dimension=3, F=np.diag([1.1, 1.0, 1.0]),
                                            kernel="eulerian"))
    record("point_bad", lambda: mfstab.point(kernel="eulerain"))
    record("point_unknown_option", lambda: mfstab.point(kernl="eulerian"))
elif which == "map":
    record("map_eulerian", lambda: mfstab.map(kernel="eulerian", lambda1=(0.6, 2.2, 5),
                                              lambda2="0.6:2.2:4", k_samples=6))
    record("exact", lambda: mfstab.exact(lambda1="0.5:3:6", lambda2="0.5:3:6"))
elif which == "dispersion":
    F = np.diag([1.1, 1.0])
    ks = np.array([[1000.0, 0.0], [0.0, 2000.0], [1500.0, 1500.0]])
    record("dispersion_k", lambda: mfstab.dispersion(F, ks, kernel="eulerian"))
    record("dispersion_path", lambda: mfstab.dispersion(F, kernel="eulerian", points_per_leg=7))
elif which == "modes":
    record("modes_lattice", lambda: mfstab.modes(lattice=4, lambda1=1.1, lambda2=1.0, modes=32,
                                                 solver="dense"))
    record("modes_mesh", lambda: mfstab.modes(mesh="analysis/meshes/plate_with_hole.msh", modes=5,
                                              output="modes_mesh"))
    record("modes_scene", lambda: mfstab.modes(scene="solver/scenes/plate_pull.toml", modes=6))
elif which == "run":
    record("run_patch", lambda: mfstab.run("solver/scenes/periodic_patch.toml",
                                           {"patch.cells": 4, "state.lambda1": 2.2},
                                           output="run_patch"))
    record("run_dry", lambda: mfstab.run("solver/scenes/periodic_patch.toml",
                                         {"discretisation.kernel": "eulerian", "state.lambda1": 1.1,
                                          "state.lambda2": 1.0}, dry_run=True))
    record("run_degenerate", lambda: mfstab.run("solver/scenes/periodic_patch.toml",
                                                {"discretisation.kernel": "eulerian"},
                                                dry_run=True))
else:
    print(__doc__, file=sys.stderr)
    sys.exit(2)
