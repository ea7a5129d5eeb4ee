#!/usr/bin/python3
"""Self-check of the PySPH harness: the three paths to a growth rate agree, and the ghost lag is real.

Asserts, with PySPH itself (exit 77 when it is missing):
- the prestressed patch is an equilibrium of PySPH's equations (largest rate below 1e-12 of its scale);
- PySPH's linearised roots equal the closed form of SCHEME.md (1e-6 relative) and the response to
  each zone-boundary pattern is that pattern (translation invariance, 1e-8);
- the integrated EPEC run grows or decays at the EPEC rate of those roots (within 1 %);
- with the stock groups the ghosts' pressure lags by one stage (half a step's change, 0.49-0.51),
  with the fixed groups not at all;
- bad input exits 2 and writes nothing; SCHEME.md's table equals results.json.
  /usr/bin/python3 tests/pysph/check_harness.py [--cache-dir DIR]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import pysph_env  # noqa: E402

FAILURES = []


def expect(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        FAILURES.append(what)


def harness(args, cache, folder):
    out = os.path.join(folder, "out.json")
    if os.path.exists(out):
        os.remove(out)
    run = subprocess.run([sys.executable, os.path.join(HERE, "periodic_patch.py"), "--cache-dir", cache,
                          "--output", out] + args, capture_output=True, text=True)
    if run.returncode == pysph_env.SKIP_EXIT_CODE:
        print(run.stderr.strip())
        sys.exit(pysph_env.SKIP_EXIT_CODE)
    report = json.load(open(out)) if run.returncode == 0 else None
    return run, report, os.path.exists(out)


def check_rates(report, label):
    expect(report["equilibrium_max_rate"] < 1e-12,
           "{}: equilibrium, largest rate {:.1e}".format(label, report["equilibrium_max_rate"]))
    for wave, j in report["jacobians"].items():
        expect(j["pattern_residual"] < 1e-8 and j["decoupling"] < 1e-8,
               "{} {}: pattern residual {:.1e}, coupling to rho/S {:.1e}".format(
                   label, wave, j["pattern_residual"], j["decoupling"]))
    for mode, e in report["modes"].items():
        spec, lin = e["spec"]["rate"], e["linearised"]["rate"]
        expect(abs(spec - lin) <= 1e-6 * max(abs(lin), 1e-3),
               "{} {}: closed form {:+.6f} = PySPH linearised {:+.6f}".format(label, mode, spec, lin))
        run, epec = e["integrated"]["rate"], e["linearised"]["epec_rate"]
        expect(abs(run - epec) <= 0.01 * abs(epec),
               "{} {}: run {:+.6f} within 1 % of EPEC-linearised {:+.6f}".format(label, mode, run, epec))


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--cache-dir", default=pysph_env.default_cache_dir())
    a = p.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        small = ["--n", "8", "--steps", "400"]
        run, report, _ = harness(["--n", "8", "--steps", "1000", "--eps", "0", "--no-viscosity",
                                  "--mode", "pi0-long", "--mode", "pi0-trans"], a.cache_dir, folder)
        expect(run.returncode == 0, "tension, eps 0, no viscosity runs: " + run.stderr[-300:])
        if report:
            check_rates(report, "eps 0")
        run, report, _ = harness(small + ["--mode", "pi0-long", "--mode", "pi0-trans", "--mode", "pipi-y",
                                          "--ghost-check", "--ghost-groups", "stock"], a.cache_dir, folder)
        expect(run.returncode == 0, "defaults with stock groups run: " + run.stderr[-300:])
        if report:
            check_rates(report, "defaults, stock groups")
            lag = report["ghost_pressure_lag"]["max_ghost_p_minus_eos_over_dp"]
            expect(0.49 < lag < 0.51, "stock groups: ghosts' pressure one stage old ({:.5f})".format(lag))
        run, report, _ = harness(small + ["--no-integrate", "--ghost-check"], a.cache_dir, folder)
        if report:
            lag = report["ghost_pressure_lag"]["max_ghost_p_minus_eos_over_dp"]
            expect(lag < 1e-12, "fixed groups: ghosts' pressure current ({:.1e})".format(lag))
        for bad in (["--eps", "-1"], ["--n-exp", "0"], ["--n", "7"], ["--stretch", "0"],
                    ["--kernel", "Spiky"], ["--mode", "pi-long"]):
            run, _, written = harness(bad, a.cache_dir, folder)
            expect(run.returncode == 2 and not written and bad[1] in run.stderr,
                   "bad input {} exits 2 naming the value, writes nothing".format(" ".join(bad)))
    table = subprocess.run([sys.executable, os.path.join(HERE, "study_table.py"),
                            os.path.join(HERE, "results.json"), "--check", os.path.join(HERE, "SCHEME.md")],
                           capture_output=True, text=True)
    expect(table.returncode == 0, "SCHEME.md's table equals results.json " + table.stderr.strip())
    print("{} failure(s)".format(len(FAILURES)))
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
