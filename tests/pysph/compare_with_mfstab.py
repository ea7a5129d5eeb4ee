#!/usr/bin/python3
"""mfstab's predicted growth rates against PySPH's own runs of the prestressed periodic patch.

For a few representative settings (tension without artificial stress or viscosity; tension with
PySPH's defaults, eps = 0.3 and alpha = beta = 1; compression with the defaults) this runs PySPH
itself through periodic_patch.py (an 8 x 8 patch, its EPEC integrator, the ghosts' pressure and
artificial stress recomputed in a group of their own: the harness's default --ghost-groups fixed,
SCHEME.md section 7) and mfstab's prediction program (ulsph_prediction: the roots of the rate-form
SPH's Bloch Jacobian by AD, the switched viscosity on each mode's own approaching pairs), and
checks, per zone-boundary mode:
  - mfstab's Re(lambda) equals PySPH's linearised right-hand side's to 1e-6 (relative; absolute
    in c_L/dx below 1e-3);
  - PySPH's measured (integrated) rate agrees with mfstab's EPEC rate at the same dt within 10 %
    where either exceeds 1e-4 c_L/dx in magnitude (growth or decay), and both stay below it
    otherwise (no growth beyond round-off over the run).
Exit 0 pass, 1 fail, 77 when PySPH is missing (the skip), 2 bad arguments.
  /usr/bin/python3 tests/pysph/compare_with_mfstab.py --prediction build/tests/ulsph_prediction \\
      --cache-dir build/tests/pysph-cache
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import pysph_env  # noqa: E402

THRESHOLD = 1e-4  # c_L/dx: results.json's growing_threshold

# (label, harness options, modes, steps)
CASES = [
    ("tension 1.05, eps 0, no viscosity", ["--stretch", "1.05", "--eps", "0", "--no-viscosity"],
     ["pi0-long", "pi0-trans", "pipi-x"], 400),
    ("tension 1.05, PySPH defaults (eps 0.3, alpha = beta = 1)", ["--stretch", "1.05"],
     ["pi0-long", "pi0-trans", "pipi-y"], 400),
    ("compression 0.95, PySPH defaults", ["--stretch", "0.95"], ["pi0-long", "pipi-x"], 600),
]


def run_json(command, what):
    run = subprocess.run(command, capture_output=True, text=True)
    if run.returncode == pysph_env.SKIP_EXIT_CODE:
        print(run.stderr.strip())
        sys.exit(pysph_env.SKIP_EXIT_CODE)
    if run.returncode != 0:
        print("FAIL {} exited {}: {}".format(what, run.returncode, run.stderr.strip()[-600:]))
        sys.exit(1)
    return run.stdout


def close(a, b, rel, floor, absolute):
    return abs(a - b) <= (rel * abs(b) if abs(b) >= floor else absolute)


def compare_case(label, options, modes, steps, args, folder):
    mode_options = [x for m in modes for x in ("--mode", m)]
    out = os.path.join(folder, "pysph.json")
    start = time.time()
    run_json([sys.executable, os.path.join(HERE, "periodic_patch.py"), "--n", "8", "--steps",
              str(steps), "--cache-dir", args.cache_dir, "--output", out] + options + mode_options,
             "periodic_patch.py")
    pysph_s = time.time() - start
    pysph = json.load(open(out))
    mfstab = json.loads(run_json([args.prediction] + options + mode_options, "ulsph_prediction"))
    failures = 0
    print("{} (PySPH {:.1f} s, dt = {:.4g} dx/c_L)".format(label, pysph_s,
                                                         pysph["derived"]["dt_cL_over_dx"]))
    print("  {:<10} {:>12} {:>12} {:>12} {:>12}  {}".format(
        "mode", "PySPH lin.", "mfstab", "PySPH run", "mfstab EPEC", "verdict"))
    for mode in modes:
        p, m = pysph["modes"][mode], mfstab["modes"][mode]
        lin, rate = p["linearised"]["rate"], m["rate"]
        run, epec = p["integrated"]["rate"], m["epec_rate"]
        ok_lin = close(rate, lin, 1e-6, 1e-3, 1e-6)
        if abs(run) > THRESHOLD or abs(epec) > THRESHOLD:
            ok_run = abs(epec - run) <= 0.10 * abs(run)
            what = "{:+.2f} % apart".format(100.0 * (epec - run) / run) if run else "run is 0"
        else:
            ok_run = True
            what = "both below {:g}".format(THRESHOLD)
        ok = ok_lin and ok_run
        failures += 0 if ok else 1
        print("  {:<10} {:>+12.6f} {:>+12.6f} {:>+12.6f} {:>+12.6f}  {}{}".format(
            mode, lin, rate, run, epec, "ok, " if ok else "FAIL, ", what
            + ("" if ok_lin else "; linearisations differ")))
    return failures


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--prediction", required=True, help="the ulsph_prediction program")
    p.add_argument("--cache-dir", default=pysph_env.default_cache_dir(),
                   help="where PySPH compiles its generated code")
    args = p.parse_args()
    if not os.access(args.prediction, os.X_OK):
        p.error("--prediction {}: not an executable file".format(args.prediction))
    print("rates in c_L/dx; PySPH's ghosts get their pressure and artificial stress in a group of "
          "their own (periodic_patch.py --ghost-groups fixed)")
    failures = 0
    with tempfile.TemporaryDirectory() as folder:
        for label, options, modes, steps in CASES:
            failures += compare_case(label, options, modes, steps, args, folder)
    print("{} failure(s)".format(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
