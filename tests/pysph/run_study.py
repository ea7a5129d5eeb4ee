#!/usr/bin/python3
"""The study behind tests/pysph/results.json: PySPH's zone-boundary growth rates, integrated and linearised.

Tension (lambda_x = 1.05) and compression (0.95), plane strain with lambda_y = 1, for eps = 0 and 0.3,
with and without artificial viscosity, at the scheme's other defaults (CubicSpline, hdx = 1.3,
xsph_eps = 0.5, n = 4, wdeltap = W(dx)); then a few variations (XSPH off, WendlandQuintic, hdx 1.5,
the stock ghost groups). A monotone mode that changes by less than e^0.5 over its fit window, or
whose fitted slope still drifts by more than 0.5 % across it, is run again for --long-steps.
Then issue 25's acceptance claims are judged on PySPH's integrated rates.

  /usr/bin/python3 tests/pysph/run_study.py --output tests/pysph/results.json   (15 min at load 7, 1 core)
"""
import argparse
import dataclasses
import json
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import pysph_env  # noqa: E402
from patch_state import DEFAULT_MODES, PatchSettings  # noqa: E402
from periodic_patch import git_revision, write_json  # noqa: E402

GROWING = 1e-4  # c_L/dx: above EPEC's own growth of a neutral mode (~1e-7 here) and fit noise


def cases():
    base = PatchSettings(steps=800)
    out = []
    for state, stretch in (("tension", 1.05), ("compression", 0.95)):
        for eps in (0.0, 0.3):
            for viscous in (False, True):
                out.append(("main", state, dataclasses.replace(
                    base, stretch_x=stretch, eps=eps, alpha=1.0 if viscous else 0.0,
                    beta=1.0 if viscous else 0.0)))
    variations = [("xsph-off", dict(xsph_eps=0.0)), ("WendlandQuintic", dict(kernel="WendlandQuintic")),
                  ("hdx-1.5", dict(hdx=1.5))]
    for tag, change in variations:
        for eps in (0.0, 0.3):
            out.append((tag, "tension", dataclasses.replace(base, eps=eps, alpha=0.0, beta=0.0, **change)))
    out.append(("stock-ghost-groups", "tension", dataclasses.replace(base, eps=0.3, ghost_groups="stock")))
    return out


def summary(mode_entry):
    integ = mode_entry["integrated"]
    fit = integ["fit_displacement"]
    lin = mode_entry["linearised"]
    from_log_fit = integ["rate_from"] == "log-amplitude fit"
    return {"integrated": integ["rate"], "integrated_stderr": fit["stderr"] if from_log_fit else None,
            "integrated_from": integ["rate_from"], "fit_kind": fit["kind"], "fit_window_s": fit["window"],
            "fit_drift": fit.get("drift"), "map_rate": integ["map_rate"], "steps": integ["steps"],
            "linearised": lin["rate"], "linearised_imag": lin["imag"], "linearised_epec": lin["epec_rate"],
            "spec": mode_entry["spec"]["rate"], "spec_imag": mode_entry["spec"]["imag"],
            "agreement": mode_entry["integrated_vs_linearised_epec"],
            "leak_at_window_end": integ["leak_at_window_end"], "wall_s": integ["wall_s"]}


def needs_longer_run(entry):
    """A monotone mode whose fit window saw less than e^0.5, or whose slope still drifts by more
    than 0.5 % across the window (the seed's decaying root not yet gone)."""
    fit = entry["integrated"]["fit_displacement"]
    if fit["kind"] != "monotone" or fit["rate"] is None:
        return False
    change = abs(fit["rate"] * entry["unit"]) * (fit["window"][1] - fit["window"][0])
    return change < 0.5 or (fit["drift"] is not None and abs(fit["drift"]) > 0.005)


def run_one(settings, long_steps):
    from patch_run import run_case
    report = run_case(settings, ghost_check=settings.ghost_groups == "stock")
    unit = report["derived"]["unit_per_s"]
    for name, entry in report["modes"].items():
        entry["unit"] = unit
        if needs_longer_run(entry) and settings.steps < long_steps:
            longer = dataclasses.replace(settings, steps=long_steps, modes=[name])
            entry.update(run_case(longer)["modes"][name])
    return report


def rate(results, tag, state, eps, viscous, mode):
    for r in results:
        s = r["settings"]
        if (r["tag"], r["state"], s["eps"], s["alpha"] > 0) == (tag, state, eps, viscous):
            return r["modes"][mode]["integrated"]
    raise KeyError((tag, state, eps, viscous, mode))


def claims(results):
    """Issue 25's acceptance claims, judged on PySPH's integrated rates (units c_L/dx)."""
    g = lambda *key: rate(results, "main", *key)  # noqa: E731
    out = []
    for viscous in (False, True):
        before, after = g("tension", 0.0, viscous, "pi0-long"), g("tension", 0.3, viscous, "pi0-long")
        out.append({"claim": "eps = 0.3, n = 4 removes the longitudinal zone-boundary mode"
                             + (" (with viscosity)" if viscous else " (no viscosity)"),
                    "holds": before > GROWING and after <= GROWING,
                    "numbers": {"pi0-long eps 0": before, "pi0-long eps 0.3": after}})
        t0, t3 = g("tension", 0.0, viscous, "pi0-trans"), g("tension", 0.3, viscous, "pi0-trans")
        out.append({"claim": "it leaves the transverse zig-zag unstable and makes it grow faster"
                             + (" (with viscosity)" if viscous else " (no viscosity)"),
                    "holds": t3 > GROWING and t3 > t0,
                    "numbers": {"pi0-trans eps 0": t0, "pi0-trans eps 0.3": t3}})
    lv, tv = g("tension", 0.3, True, "pi0-long"), g("tension", 0.3, True, "pi0-trans")
    out.append({"claim": "with viscosity it damps both (rate < 0 for eps = 0.3 with viscosity)",
                "holds": lv < 0.0 and tv < 0.0,
                "numbers": {"pi0-long": lv, "pi0-trans": tv,
                            "pi0-trans without viscosity": g("tension", 0.3, False, "pi0-trans")}})
    for viscous in (False, True):
        nums = {m: g("compression", 0.3, viscous, m) for m in DEFAULT_MODES}
        out.append({"claim": "under compression it leaves the diagonal mode (pi, pi) growing slowly"
                             + (" (with viscosity)" if viscous else " (no viscosity)"),
                    "holds": (min(nums["pipi-x"], nums["pipi-y"]) > GROWING
                              and max(nums["pi0-long"], nums["pi0-trans"]) <= GROWING),
                    "numbers": dict(nums, **{"tension pi0-long eps 0": g("tension", 0.0, viscous,
                                                                         "pi0-long")})})
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--output", required=True, help="results JSON (written whole or not at all)")
    p.add_argument("--long-steps", type=int, default=4000)
    p.add_argument("--cache-dir", default=pysph_env.default_cache_dir())
    a = p.parse_args()
    if a.long_steps < 8:
        p.error("--long-steps {} must be >= 8".format(a.long_steps))
    pysph_env.use_cache_dir(a.cache_dir)
    version = pysph_env.import_pysph_or_skip()
    start, results = time.time(), []
    for tag, state, settings in cases():
        report = run_one(settings, a.long_steps)
        results.append({"tag": tag, "state": state, "settings": report["settings"],
                        "derived": report["derived"],
                        "equilibrium_max_rate": report["equilibrium_max_rate"],
                        "jacobian_checks": {k: {c: v[c] for c in ("pattern_residual", "one_sided_gap",
                                                                   "decoupling")}
                                            for k, v in report["jacobians"].items()},
                        "ghost_pressure_lag": report.get("ghost_pressure_lag"),
                        "modes": {m: summary(e) for m, e in report["modes"].items()}})
        print("{:20s} {:12s} eps {:.1f} alpha {:.0f}: {}".format(
            tag, state, settings.eps, settings.alpha,
            " ".join("{} {:+.5f}/{:+.5f}".format(m, v["integrated"], v["linearised_epec"])
                     for m, v in results[-1]["modes"].items())), file=sys.stderr)
    out = {"tool": "tests/pysph/run_study.py", "git_revision": git_revision(), "pysph_version": version,
           "rate_unit": "c_L/dx", "growing_threshold": GROWING,
           "wall_s": time.time() - start, "load_average_at_end": os.getloadavg(),
           "cases": results, "claims": claims(results)}
    write_json(out, a.output)


if __name__ == "__main__":
    main()
