"""The Python module against the CLI (the same state by two paths), the physics and the errors.

Run from ctest (python/CMakeLists.txt) with PYTHONPATH at the module's build folder and MFSTAB_CLI
the mfstab program; OPENBLAS_NUM_THREADS=1 as every test of the project.
"""
import csv
import json
import math
import os
import pathlib
import re
import subprocess

import numpy as np
import pytest

import mfstab

CLI = os.environ.get("MFSTAB_CLI", "mfstab")
SOURCE = pathlib.Path(os.environ.get("MFSTAB_SOURCE_DIR", pathlib.Path(__file__).parents[2]))


def cli(*args, cwd=None, check=True):
    r = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, cwd=cwd)
    if check:
        assert r.returncode == 0, r.stderr
    return r


def close(a, b, rel=1e-11, abs_=1e-300):
    """Equal to the 12 significant digits the CLI writes."""
    return np.allclose(np.asarray(a, dtype=complex), np.asarray(b, dtype=complex), rtol=rel, atol=abs_,
                       equal_nan=True)


def printed(text, label):
    """The first number after `label` in the CLI's printout."""
    m = re.search(re.escape(label) + r"\s*([-+0-9.eE]+)", text)
    assert m, f"'{label}' not in:\n{text}"
    return float(m.group(1))


# --- point ---------------------------------------------------------------------------------------

STATE = dict(kernel="eulerian", lambda1=1.1, lambda2=1.0)


def test_point_equals_the_cli_record_and_printout(tmp_path):
    p = mfstab.point(**STATE)
    r = cli("point", "--kernel", "eulerian", "--lambda1", 1.1, "--lambda2", 1.0,
            "--points-per-leg", 2, "--output", tmp_path / "b.csv")
    j = json.loads((tmp_path / "b.csv.json").read_text())
    # the Eulerian kernel under stretch is unstable (the paper's tensile instability) while the
    # material is stable: the method's instability
    assert p["verdict"] == j["verdict"] == "unstable"
    assert p["material_verdict"] == "stable" and p["instability_of"] == "method"
    assert p["growth_rate_per_s"] > 0
    assert close(p["growth_rate_per_s"], j["growth_rate_per_s"], rel=1e-14)
    assert close(p["critical_k_rad_per_m"], j["critical_k_rad_per_m"], rel=1e-14)
    assert close(p["state"]["F"], j["state"]["F"], rel=0)
    assert len(p["quadrature_points_carry"]) == len(j["quadrature_points_carry"]) > 0
    for a, b in zip(p["quadrature_points_carry"], j["quadrature_points_carry"]):
        assert a["kind"] == b["kind"]
        assert close(a["F"], b["F"], rel=1e-14) and close(a["X_over_h"], b["X_over_h"], rel=1e-14)
    # everything the CLI prints, to its 12 digits
    out = r.stdout
    assert close(p["min_normalised"], printed(out, "min Re(mu)/(mu0 V0 |k|^2) ="))
    assert close(p["min_omega2_rad2_per_s2"], printed(out, "min omega^2 ="))
    assert close(p["max_omega_rad_per_s"], printed(out, "of max omega"))
    assert close(p["material_min_Q_over_mu0"], printed(out, "min Q / mu0 ="))
    x = r"([-+]?[0-9.]+(?:e[-+]?[0-9]+)?)"
    pol = re.search(r"polarisation g = \(" + x + x + r"i, " + x + x + r"i\)", out)
    assert pol, out
    g = [complex(float(pol.group(1)), float(pol.group(2))), complex(float(pol.group(3)), float(pol.group(4)))]
    assert close(p["polarisation"], g, abs_=1e-12)
    assert close(p["critical_k_pi_over_h"], np.asarray(p["critical_k_rad_per_m"]) * 1e-3 / math.pi)
    # and the CLI's record holds all of it (issue 14, item 5)
    for key in ("min_normalised", "min_omega2_rad2_per_s2", "max_omega_rad_per_s",
                "material_min_Q_over_mu0", "critical_k_pi_over_h"):
        assert close(p[key], j[key], rel=1e-14), key
    assert close(p["polarisation"], [complex(*c) for c in j["polarisation"]], rel=1e-14, abs_=1e-300)
    assert p["material_verdict"] == j["material_verdict"] and p["instability_of"] == j["instability_of"]
    assert "so: an instability of the discretisation alone" in out


def test_point_3d_and_shear_states():
    # a pure rotation is a rigid motion: the state is the undeformed one, stable, for any angle
    a = mfstab.point(rotation=30.0)
    b = mfstab.point()
    assert a["verdict"] == b["verdict"] == "neutral"  # the stress-point lattice's zero-energy mode
    assert close(a["min_normalised"], b["min_normalised"], rel=1e-8, abs_=1e-10)
    p3 = mfstab.point(dimension=3, F=np.diag([1.1, 1.0, 1.0]), kernel="eulerian")
    assert p3["verdict"] == "unstable" and len(p3["critical_k_rad_per_m"]) == 3


# --- dispersion ----------------------------------------------------------------------------------


def read_branches(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    k = np.array([[float(r["k1"]), float(r["k2"])] for r in rows])
    w = np.array([[complex(float(r["omega2_1"]), float(r["omega2_1_imag"])),
                   complex(float(r["omega2_2"]), float(r["omega2_2_imag"]))] for r in rows])
    s = np.array([float(r["s"]) for r in rows])
    return s, k, w


def test_dispersion_at_k_equals_the_library_band_path(tmp_path):
    cli("point", "--kernel", "eulerian", "--lambda1", 1.2, "--lambda2", 0.9, "--points-per-leg", 7,
        "--output", tmp_path / "b.csv")
    s, k, w = read_branches(tmp_path / "b.csv")
    F = np.diag([1.2, 0.9])
    d = mfstab.dispersion(F, k, kernel="eulerian")
    assert d["omega2_rad2_per_s2"].shape == (len(k), 2)
    scale = np.abs(w).max()
    assert np.abs(d["omega2_rad2_per_s2"] - w).max() < 1e-11 * scale
    path = mfstab.dispersion(F, kernel="eulerian", points_per_leg=7)
    assert np.allclose(path["s_pi_over_h"], s, rtol=1e-11)
    assert np.abs(path["omega2_rad2_per_s2"] - w).max() < 1e-11 * scale
    assert [t[1] for t in path["ticks"]] == ["G", "X", "M", "Y", "G"]


def test_dispersion_long_waves_are_the_continuum_waves():
    # neo-Hookean, mu = 1 MPa, lambda = 2 MPa, rho0 = 1000: at F = I the long waves travel at
    # c_s^2 = mu/rho0 = 1000 and c_p^2 = (lambda + 2 mu)/rho0 = 4000 m^2/s^2, in any direction
    h = 1e-3
    ks = np.array([[1e-2 * math.pi / h, 0.0], [0.0, 2e-2 * math.pi / h], [3e-3 / h, 4e-3 / h]])
    d = mfstab.dispersion(np.eye(2), ks, material="neo-hookean", mu=1.0, lame_lambda=2.0)
    c2 = d["omega2_rad2_per_s2"].real / (ks ** 2).sum(axis=1)[:, None]
    assert np.allclose(c2[:, 0], 1000.0, rtol=2e-3) and np.allclose(c2[:, 1], 4000.0, rtol=2e-3)
    assert np.all(d["growth_rate_per_s"] == 0.0)


# --- errors: the library's messages, as the CLI prints them ------------------------------------


def cli_error(*args):
    r = cli(*args, check=False)
    assert r.returncode == 2, r.stderr
    return r.stderr.strip().removeprefix("mfstab: error: ")


def test_a_bad_value_is_a_value_error_with_the_cli_message():
    # one reader, one message: the CLI's names the flag where Python's names the keyword
    with pytest.raises(ValueError) as e:
        mfstab.point(kernel="eulerain")
    assert "--" + str(e.value) == cli_error("point", "--kernel", "eulerain")
    assert str(e.value) == "kernel = 'eulerain': allowed are lagrangian, eulerian"
    with pytest.raises(ValueError) as e:
        mfstab.map(support=20.0, lambda1="1:2:3", lambda2="1:2:3")
    assert "--" + str(e.value) == cli_error("map", "--support", 20, "--output", "never.csv")
    assert str(e.value) == "support = 20: allowed (1, 10] (R0 <= h leaves a particle without neighbours)"
    with pytest.raises(ValueError) as e:
        mfstab.point(k_samples=1)
    assert "--" + str(e.value).replace("k_samples", "k-samples") == cli_error("point", "--k-samples", 1)
    with pytest.raises(ValueError, match="lambda1 = '0.5:3': expected lo:hi:n"):
        mfstab.map(lambda1="0.5:3")
    with pytest.raises(ValueError, match=r"support = 'two': expected a number"):
        mfstab.point(support="two")


def test_an_unknown_option_is_named_with_the_nearest_one():
    with pytest.raises(ValueError, match=r"point: unknown option 'kernl' \(did you mean 'kernel'\?\)"):
        mfstab.point(kernl="eulerian")
    with pytest.raises(ValueError, match=r"unknown option 'k_sample' \(did you mean 'k_samples'\?\)"):
        mfstab.map(k_sample=4)


# --- map and exact -------------------------------------------------------------------------------


def read_map(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def test_map_equals_the_cli_map(tmp_path):
    opts = ["--kernel", "eulerian", "--lambda1", "0.6:2.2:5", "--lambda2", "0.6:2.2:4",
            "--k-samples", 6]
    cli("map", *opts, "--output", tmp_path / "m.csv")
    rows = read_map(tmp_path / "m.csv")
    side = json.loads((tmp_path / "m.csv.json").read_text())
    m = mfstab.map(kernel="eulerian", lambda1=(0.6, 2.2, 5), lambda2="0.6:2.2:4", k_samples=6)
    assert m["verdict"].shape == (4, 5) and m["lambda1"].shape == (5,)
    assert [r["verdict"] for r in rows] == list(m["verdict"].ravel())
    assert close([float(r["growth_rate"]) for r in rows], m["growth_rate"].ravel())
    assert close([float(r["min_normalised"]) for r in rows], m["min_normalised"].ravel())
    assert close(m["misclassified_area_vs_exact"], side["misclassified_area_vs_exact"], rel=1e-14)
    with open(tmp_path / "m_boundary.csv") as f:
        segments = list(csv.reader(f))[1:]
    assert len(segments) == len(m["boundary"]) > 0
    assert close(np.array(segments, dtype=float), m["boundary"].reshape(-1, 4))
    assert set(m["verdict"].ravel()) >= {"stable", "unstable"}
    assert np.all((m["verdict"] == "unstable") == (m["verdict_code"] == 2))


def test_exact_equals_the_cli_and_the_paper_threshold(tmp_path):
    cli("exact", "--lambda1", "0.5:3:6", "--lambda2", "0.5:3:6", "--output", tmp_path / "e.csv")
    rows = read_map(tmp_path / "e.csv")
    e = mfstab.exact(lambda1="0.5:3:6", lambda2="0.5:3:6")
    assert [r["verdict"] for r in rows] == list(e["verdict"].ravel())
    assert close([float(r["min_Q_over_rho0"]) for r in rows], e["min_omega2"].ravel())
    assert close([float(r["N1"]) for r in rows], e["k_critical"][:, :, 0].ravel())
    # the paper's material loses strong ellipticity in tension beyond lambda1 lambda2 ~ 2.76
    # (solver/scenes/periodic_patch.toml), and is stable at the undeformed state
    l1, l2 = np.meshgrid(e["lambda1"], e["lambda2"])
    assert np.all(e["verdict"][l1 * l2 > 3.0] == "unstable")
    single = mfstab.exact(lambda1="1:1:1", lambda2="1:1:1")
    assert single["verdict"][0, 0] == "stable"


# --- modes: the periodic lattice's modes are the dispersion at its Bloch wave vectors -------------


def test_modes_of_a_periodic_lattice_are_its_bloch_waves():
    n, h = 4, 1e-3
    r = mfstab.modes(lattice=n, lambda1=1.1, lambda2=1.0, modes=2 * n * n, solver="dense")
    assert r["expected_rigid_modes"] == 2 and r["verdict"] in ("stable", "neutral")
    ks = np.array([[2 * math.pi * m1 / (n * h * 1.0), 2 * math.pi * m2 / (n * h)]
                   for m1 in range(n) for m2 in range(n)])
    d = mfstab.dispersion(np.diag([1.1, 1.0]), ks)
    bloch = np.sort(d["omega2_rad2_per_s2"].real.ravel())
    got = np.sort(r["omega2_rad2_per_s2"].real)
    assert len(got) == len(bloch) == 2 * n * n
    scale = bloch.max()
    assert np.abs(got - bloch).max() < 1e-8 * scale
    assert r["shapes"].shape == (2 * n * n, 2 * n * n) and r["positions_m"].shape == (n * n, 2)


# --- run -----------------------------------------------------------------------------------------

PATCH = str(SOURCE / "solver/scenes/periodic_patch.toml")


def test_run_returns_the_summary_and_the_twin_check_agrees(tmp_path):
    lines = []
    s = mfstab.run(PATCH, {"patch.cells": 4, "state.lambda1": 2.2},
                   output=str(tmp_path / "patch"), log=lines.append)
    assert s["twin_check"] == "agree"
    assert s["prediction"]["verdict"] == "unstable"
    rel = s["measured"]["relative_error_growth_rate"]
    assert abs(rel) < 0.05
    on_disk = json.loads((tmp_path / "patch/summary.json").read_text())
    assert on_disk["twin_check"] == s["twin_check"]
    assert on_disk["version"] == mfstab.__version__ and on_disk["git_revision"]
    assert on_disk["command_line"].startswith("mfstab.run(")
    assert close(on_disk["measured"]["growth_rate_per_s"], s["measured"]["growth_rate_per_s"], rel=1e-15)


def test_run_errors_name_the_key():
    with pytest.raises(ValueError, match="state.lambda1 must be a number"):
        mfstab.run(PATCH, ["state.lambda1=abc"], dry_run=True)
    with pytest.raises(ValueError, match=r"unknown key.*state.lambda11 \(did you mean state.lambda1\?\)"):
        mfstab.run(PATCH, {"state.lambda11": 1.0}, dry_run=True)
    with pytest.raises(ValueError, match="could not be opened"):
        mfstab.run("no/such/scene.toml")
    # the Eulerian kernel's fixed support R0 = 2h in the current frame holds too few neighbours at
    # lambda = (2.2, 1.4): the discretisation itself breaks, as mfstab run reports (exit 1)
    with pytest.raises(mfstab.DegenerateDiscretisation, match="singular moment matrix"):
        mfstab.run(PATCH, {"discretisation.kernel": "eulerian"}, dry_run=True)
    d = mfstab.run(PATCH, {"discretisation.kernel": "eulerian", "state.lambda1": 1.1,
                           "state.lambda2": 1.0}, dry_run=True)
    assert isinstance(d, dict) and json.dumps(d)


# --- the examples draw their pictures ------------------------------------------------------------


@pytest.mark.parametrize("script", ["plot_map.py", "plot_dispersion.py"])
def test_examples_draw(tmp_path, script):
    import sys
    out = tmp_path / (script + ".png")
    r = subprocess.run([sys.executable, str(SOURCE / "python/examples" / script), str(out)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and out.stat().st_size > 10000


def test_modes_of_a_mesh_equal_the_cli_and_write_its_triangles(tmp_path):
    mesh = str(SOURCE / "analysis/meshes/plate_with_hole.msh")
    r = mfstab.modes(mesh=mesh, modes=5, output=str(tmp_path / "py"))
    cli("modes", "--mesh", mesh, "--modes", 5, "--output", tmp_path / "cli")
    with open(tmp_path / "cli/modes.csv") as f:
        rows = list(csv.DictReader(f))
    assert [row["kind"] for row in rows] == r["kind"] and r["kind"][:3] == ["rigid"] * 3
    elastic = [float(row["omega2_re"]) for row in rows[3:]]
    assert close(r["omega2_rad2_per_s2"].real[3:], elastic)
    assert r["verdict"] == "stable" and r["expected_rigid_modes"] == 3
    vtu = (tmp_path / "py/mode_003.vtu").read_text()
    cells = re.search(r'NumberOfCells="(\d+)"', vtu).group(1)
    points = re.search(r'NumberOfPoints="(\d+)"', vtu).group(1)
    assert "<FieldData>" in vtu and int(cells) > int(points) == len(r["positions_m"])  # triangles
    assert f'NumberOfCells="{cells}"' in (tmp_path / "cli/mode_003.vtu").read_text()
