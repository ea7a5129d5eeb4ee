#!/usr/bin/python3
"""The audit of the Taylor bar's own plastic states against its particle scatter (issue 26 item 3).

Runs the Taylor bar (solver/scenes/taylor_bar.toml) at a resolution and stabilisation alpha with VTK
frames, audits every quadrature point's own J2 state in every frame (`mfstab audit`: the consistent
tangent of the solver's return, history frozen; the run's lattice of its arrangement at the mesh's
mean edge length), optionally finds the criterion's alpha (`audit --stabilisation`), and writes one
record: per frame the audit's counts (plastic loading, method-only instabilities, soft modes,
material instabilities) beside the particles' scatter |x_I - x^h(X_I)| / h of time_series.csv, the
first flagged time and place against the first time the scatter exceeds 0.5 h.

    /usr/bin/python3 scripts/taylor_bar_plastic_audit.py --resolution paper --alpha 0 \\
        --runs-dir /work/runs/plasticaudit --output figures/taylor_bar/plastic_audit_paper.json

The run (and its frames) stays in --runs-dir; only the record is meant to be committed. The
program is started with an argument vector (no shell).
"""
import argparse
import csv
import json
import math
import pathlib
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent


def run(argv, log):
    t0 = time.time()
    with open(log, "w") as out:
        rc = subprocess.run(argv, stdout=out, stderr=subprocess.STDOUT).returncode
    if rc != 0:
        sys.exit(f"{argv[0]} {argv[1]} failed (exit {rc}); see {log}")
    return time.time() - t0


def scene_sets(a, folder, extra):
    sets = [f"taylor.resolution={a.resolution}", f"discretisation.stabilisation={a.alpha}",
            f"discretisation.arrangement={a.arrangement}", f"run.output={folder}",
            f"run.output_every={a.output_every}", f"mesh.cache={a.runs_dir}/meshes"]
    if a.end_time:
        sets.append(f"run.end_time={a.end_time}")
    out = []
    for s in sets + extra:
        out += ["--set", s]
    return out


def first_time(rows, key, threshold):
    for r in rows:
        if float(r[key]) > threshold:
            return r
    return None


def where(w):
    """An audit point record -> time (us), reference-free position (mm), r, z."""
    if not w:
        return None
    x = w["position_m"]
    return {"time_us": w["time_s"] * 1e6, "frame": w["frame"], "point": w["point"],
            "x_mm": [1e3 * v for v in x], "r_mm": 1e3 * math.hypot(x[0], x[1]),
            "z_mm": 1e3 * x[2], "verdict": w["verdict"], "material_verdict": w["material_verdict"],
            "min_normalised": w.get("min_normalised"),
            "material_min_normalised": w.get("material_min_normalised")}


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--mfstab", default=str(ROOT / "build/cli/mfstab"))
    p.add_argument("--resolution", default="coarse")
    p.add_argument("--alpha", type=float, default=0.0)
    p.add_argument("--arrangement", default="centre", help="the audit's lattice: centre | tetrahedra")
    p.add_argument("--end-time", type=float, default=0.0, help="s (0: the scene's 80 us)")
    p.add_argument("--output-every", type=int, default=100)
    p.add_argument("--runs-dir", default=str(ROOT / "build/taylor_bar_audit"))
    p.add_argument("--k-samples", type=int, default=4)
    p.add_argument("--tolerance", type=float, default=1e-2)
    p.add_argument("--min-softness", type=float, default=1e-3)
    p.add_argument("--stabilisation", default="", help="lo:hi:n: also the criterion's alpha")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--reuse", action="store_true", help="audit the run already in the folder")
    p.add_argument("--reuse-audit", action="store_true",
                   help="only rewrite the record from the run and audit already in the folder")
    p.add_argument("--output", required=True, help="the record (JSON); a CSV beside it")
    a = p.parse_args()
    runs = pathlib.Path(a.runs_dir)
    runs.mkdir(parents=True, exist_ok=True)
    scene = str(ROOT / "solver/scenes/taylor_bar.toml")
    folder = runs / f"{a.resolution}_alpha{a.alpha:g}_{a.arrangement}"
    # the mesh's mean edge length first (one step), so that the audit's lattice has the mesh's h
    probe = runs / f"{a.resolution}_probe"
    if not (probe / "summary.json").exists():
        run([a.mfstab, "run", scene] + scene_sets(a, probe, ["run.end_time=1e-9", "run.vtk=false"]),
            runs / f"{a.resolution}_probe.log")
    h = json.loads((probe / "summary.json").read_text())["taylor_bar_model"]["mean_edge_length_m"]
    sets = scene_sets(a, folder, [f"discretisation.spacing={h!r}"])
    reuse = a.reuse or a.reuse_audit
    run_s = 0.0 if reuse else run([a.mfstab, "run", scene] + sets, str(folder) + "_run.log")
    audit = [a.mfstab, "audit", str(folder), "--no-plot", "--no-cache", "--k-samples",
             str(a.k_samples), "--tolerance", str(a.tolerance), "--threads", str(a.threads),
             "--min-softness", str(a.min_softness)]
    if a.stabilisation:
        audit += ["--stabilisation", a.stabilisation]
    audit_s = 0.0 if a.reuse_audit else run(audit, str(folder) + "_audit.log")
    report = json.loads((folder / "audit.json").read_text())
    summary = json.loads((folder / "summary.json").read_text())
    with open(folder / "time_series.csv", newline="") as f:
        series = list(csv.DictReader(f))
    scatter_at = {round(float(r["time_s"]) * 1e12): r for r in series}  # ps: frames share the times
    rows = []
    for fr in report["frames"]:
        s = scatter_at.get(round(fr["time_s"] * 1e12))
        rows.append({"frame": fr["frame"], "time_us": fr["time_s"] * 1e6, "points": fr["points"],
                     "plastic_loading": fr["plastic_loading"],
                     "method_only_unstable": fr["method_only_unstable"],
                     "plastic_method_only_unstable": fr["plastic_method_only_unstable"],
                     "soft_modes": fr["soft_modes"], "plastic_soft_modes": fr["plastic_soft_modes"],
                     "neutral": fr["count"]["neutral"], "material_unstable": fr["material_unstable"],
                     "max_growth_rate_1_s": fr["max_growth_rate_1_s"],
                     "max_e_foldings_per_step": fr["max_e_foldings_per_step"],
                     "scatter_rms_h": float(s["scatter_rms_h"]) if s else None,
                     "scatter_max_face_h": float(s["scatter_max_face_h"]) if s else None,
                     "scatter_max_h": float(s["scatter_max_h"]) if s else None})
    over = first_time(series, "scatter_max_h", 0.5)
    first_over = None
    if over:
        X = [float(over[k]) for k in ("scatter_max_X_m", "scatter_max_Y_m", "scatter_max_Z_m")]
        first_over = {"time_us": float(over["time_s"]) * 1e6, "scatter_max_h": float(over["scatter_max_h"]),
                      "X_mm": [1e3 * v for v in X], "R_mm": 1e3 * math.hypot(X[0], X[1]),
                      "Z_mm": 1e3 * X[2]}
    flags = {k: where(report[k]) for k in (
        "first_method_only_instability", "first_plastic_method_only_instability",
        "first_soft_mode", "first_plastic_soft_mode", "first_left_stable_domain")}
    flagged = [f["time_us"] for k, f in flags.items() if f and "plastic" in k]
    record = {
        "what": "the Taylor bar's own J2 states audited against the particle scatter |x_I - x^h(X_I)| / h",
        "provenance": {"source": "scripts/taylor_bar_plastic_audit.py " + " ".join(sys.argv[1:])},
        "resolution": a.resolution, "alpha": a.alpha, "arrangement": a.arrangement,
        "mean_edge_length_m": h, "k_samples": a.k_samples, "tolerance_on_F": a.tolerance,
        "min_softness": a.min_softness,
        "particles": summary["taylor_bar_model"]["particles"],
        "quadrature_points": summary["taylor_bar_model"]["quadrature_points"],
        "steps": summary.get("steps"), "run_wall_s": run_s, "audit_wall_s": audit_s,
        "audit_analysis_s": report["timing"]["analysis_s"],
        "distinct_states": report["clusters"]["distinct_states"],
        "point_frames": report["clusters"]["point_frames"],
        "totals": {
            "frames": len(rows),
            "max_growth_rate_1_s": max(r["max_growth_rate_1_s"] for r in rows),
            "method_only_point_frames": sum(r["method_only_unstable"] for r in rows),
            "plastic_method_only_point_frames": sum(r["plastic_method_only_unstable"] for r in rows),
            "material_unstable_point_frames": sum(r["material_unstable"] for r in rows),
            "soft_mode_point_frames": sum(r["soft_modes"] for r in rows),
            "neutral_point_frames": sum(r["neutral"] for r in rows),
            "plastic_loading_point_frames": sum(r["plastic_loading"] for r in rows),
            "max_scatter_h": max(r["scatter_max_h"] or 0.0 for r in rows),
            "max_scatter_face_h": max(r["scatter_max_face_h"] or 0.0 for r in rows)},
        "flags": flags, "scatter_first_over_half_h": first_over,
        "flagged_in_plastic_zone_before_scatter_half_h":
            bool(flagged and first_over and min(flagged) < first_over["time_us"]),
        "frames": rows,
    }
    crit = folder / "stabilisation_criterion.json"
    if a.stabilisation and crit.exists():
        c = json.loads(crit.read_text())
        record["stabilisation_criterion"] = {k: c[k] for k in (
            "alphas", "no_method_only_alpha", "no_soft_mode_alpha", "decided_method_only",
            "decided_soft_mode", "states", "analyses", "seconds")}
    out = pathlib.Path(a.output)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(record, indent=2) + "\n")
    tmp.replace(out)
    with open(out.with_suffix(".csv.tmp"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    out.with_suffix(".csv.tmp").replace(out.with_suffix(".csv"))
    print(json.dumps({k: record[k] for k in ("flags", "scatter_first_over_half_h",
                                            "flagged_in_plastic_zone_before_scatter_half_h")}, indent=1))
    print(f"wrote {out} and {out.with_suffix('.csv')}")


if __name__ == "__main__":
    main()
