#!/usr/bin/python3
"""Reads a PySPH output file (.npz with numpy alone, .hdf5 with h5py) and what an audit needs from it.

Prints JSON: time, arrays, stored properties, constants; per array the density's J = rho_ref/rho,
the pressure and, when the file holds them (PySPH's --detailed-output), the deviatoric stress and
the Cauchy stress sigma = S - p I. With --reference (the run's first file, *_00000.npz) it also
rebuilds each particle's deformation gradient from the positions, by least squares over its
neighbours within 2h in the reference file (same particle order: serial PySPH never reorders, and
its gid is unset), and compares det F with rho_ref/rho (the continuity density's J).

  /usr/bin/python3 tests/pysph/read_pysph_output.py rings_output/rings_00200.npz \
      --reference rings_output/rings_00000.npz
Exit codes: 0, 2 on a file that is not a PySPH output.
"""
import argparse
import json
import os
import sys

import numpy as np


def load_npz(path):
    data = np.load(path, allow_pickle=True)  # the pickles are dicts of numpy arrays and str
    if "version" not in data.files:
        raise ValueError("{}: no 'version' entry, not a PySPH output".format(path))
    solver = data["solver_data"].item()
    if int(data["version"]) == 1:
        arrays = {name: {"arrays": props, "constants": {}}
                  for name, props in data["arrays"].item().items()}
    else:
        arrays = data["particles"].item()
    return solver, {name: {"arrays": a["arrays"], "constants": a.get("constants", {})}
                    for name, a in arrays.items()}


def load_hdf5(path):
    try:
        import h5py
    except ImportError:
        raise ValueError("{}: reading .hdf5 needs python3-h5py".format(path))
    with h5py.File(path, "r") as f:
        solver = {k: v for k, v in f["solver_data"].attrs.items()}
        arrays = {}
        for name, group in f["particles"].items():
            props = {k: np.array(d) for k, d in group["arrays"].items() if d.attrs["stored"]}
            consts = {k: np.array(d) for k, d in group["constants"].items()}
            arrays[name] = {"arrays": props, "constants": consts}
    return solver, arrays


def load(path):
    if path.endswith(".npz"):
        return load_npz(path)
    if path.endswith(".hdf5"):
        return load_hdf5(path)
    raise ValueError("{}: PySPH writes .npz or .hdf5".format(path))


def pairs_within(points, radius):
    """(i, j), i != j, of the points closer than radius: a cell list, vectorised."""
    cells = np.floor((points - points.min(axis=0)) / radius).astype(np.int64)
    width = cells[:, 0].max() + 3
    keys = (cells[:, 1] + 1) * width + cells[:, 0] + 1
    order = np.argsort(keys, kind="stable")
    sorted_keys = keys[order]
    found_i, found_j = [], []
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            target = keys + dy * width + dx
            start = np.searchsorted(sorted_keys, target, side="left")
            stop = np.searchsorted(sorted_keys, target, side="right")
            count = stop - start
            i = np.repeat(np.arange(len(points)), count)
            offsets = np.arange(count.sum()) - np.repeat(np.cumsum(count) - count, count)
            j = order[np.repeat(start, count) + offsets]
            keep = (i != j) & (np.linalg.norm(points[i] - points[j], axis=1) < radius)
            found_i.append(i[keep])
            found_j.append(j[keep])
    return np.concatenate(found_i), np.concatenate(found_j)


def deformation_gradient(X, x, h):
    """F_a = (sum_b w x_ab X_ab^T)(sum_b w X_ab X_ab^T)^-1, w = (1 - R/2h)^2 over R < 2h (2D)."""
    i, j = pairs_within(X, 2.0 * float(np.max(h)))
    dX, dx = X[j] - X[i], x[j] - x[i]
    w = np.clip(1.0 - np.linalg.norm(dX, axis=1) / (2.0 * h[i]), 0.0, None) ** 2
    A = np.zeros((len(X), 2, 2))
    B = np.zeros((len(X), 2, 2))
    np.add.at(A, i, w[:, None, None] * dx[:, :, None] * dX[:, None, :])
    np.add.at(B, i, w[:, None, None] * dX[:, :, None] * dX[:, None, :])
    return A @ np.linalg.inv(B)


def stats(values):
    return {"min": float(np.min(values)), "max": float(np.max(values))} if np.size(values) else None


def audit_view(array, reference):
    a, c = array["arrays"], array["constants"]
    out = {"particles": int(a["x"].size), "stored": sorted(a), "constants":
           {k: np.asarray(v).tolist() for k, v in c.items()}}
    if "rho_ref" in c and "rho" in a:
        out["J_from_density"] = stats(float(np.asarray(c["rho_ref"]).ravel()[0]) / a["rho"])
    if "p" in a:
        out["p"] = stats(a["p"])
    if all(k in a for k in ("s00", "s01", "s11")):
        sigma = np.empty((a["x"].size, 2, 2))
        sigma[:, 0, 0], sigma[:, 1, 1] = a["s00"] - a["p"], a["s11"] - a["p"]
        sigma[:, 0, 1] = sigma[:, 1, 0] = a["s01"]
        principal = np.linalg.eigvalsh(sigma)
        out["sigma_principal_in_plane"] = {"smallest": stats(principal[:, 0]),
                                           "largest": stats(principal[:, 1])}
    else:
        out["sigma_principal_in_plane"] = "not stored: run PySPH with --detailed-output"
    if reference is not None:
        X = np.column_stack([reference["arrays"]["x"], reference["arrays"]["y"]])
        x = np.column_stack([a["x"], a["y"]])
        F = deformation_gradient(X, x, reference["arrays"]["h"])
        stretches = np.sqrt(np.linalg.eigvalsh(np.swapaxes(F, 1, 2) @ F))
        out["deformation_gradient"] = {"det": stats(np.linalg.det(F)),
                                       "principal_stretch": stats(stretches)}
        if "J_from_density" in out:
            J = float(np.asarray(c["rho_ref"]).ravel()[0]) / a["rho"]
            gap = np.abs(np.linalg.det(F) - J)
            out["deformation_gradient"]["det_minus_J_density"] = {
                "median": float(np.median(gap)), "p99": float(np.percentile(gap, 99)),
                "max": float(gap.max())}
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("file")
    p.add_argument("--reference", help="the run's first output (reference positions)")
    a = p.parse_args()
    for path in (a.file, a.reference):
        if path and not os.path.isfile(path):
            p.error("{}: no such file".format(path))
    try:
        solver, arrays = load(a.file)
        reference = load(a.reference)[1] if a.reference else {}
    except ValueError as error:
        p.error(str(error))
    for name in arrays:
        if a.reference and (name not in reference
                            or reference[name]["arrays"]["x"].size != arrays[name]["arrays"]["x"].size):
            p.error("{}: array {} differs in size from {}".format(a.reference, name, a.file))
    report = {"file": a.file, "solver_data": {k: float(v) for k, v in solver.items()},
              "arrays": {name: audit_view(arr, reference.get(name)) for name, arr in arrays.items()},
              "pysph_imported": any(m.startswith("pysph") for m in sys.modules)}
    print(json.dumps(report, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
