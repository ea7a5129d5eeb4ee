#!/usr/bin/python3
"""Re-measure the cheap, deterministic results quoted in docs/validation/ into measured.json.

    /usr/bin/python3 docs/validation/data/remeasure.py build/cli/mfstab   (from the checkout's top)

Runs Figure 1's counts, the stretch-shear map, the twin checks, the bar wave, the finite-body modes
and the audited plate of the README's tour in a temporary folder (about a minute on two cores) and
writes docs/validation/data/measured.json: each group with the commands that made it, the git
revision and the machine's load. Timings are not recorded (they are not deterministic).
"""
import csv
import json
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[3]
PLATE = ["--set", "plate.pull_velocity=0.5", "--set", "run.end_time=4e-3", "--set",
         "plate.velocity_noise=1e-6", "--set", "material.name=neo-hookean", "--set",
         "material.mu=1", "--set", "material.lame_lambda=0.2"]


class Measure:
    def __init__(self, program, work):
        self.program, self.work, self.commands = program, work, []

    def run(self, *args, ok=(0,)):
        self.commands.append("mfstab " + " ".join(args))
        r = subprocess.run([self.program, *args], cwd=self.work, capture_output=True, text=True,
                           env={**os.environ, "OPENBLAS_NUM_THREADS": "1"})
        if r.returncode not in ok:
            sys.exit(f"{' '.join(args)}: exit {r.returncode}\n{r.stderr}")
        return r.stdout

    def json(self, name):
        return json.loads((self.work / name).read_text())

    def group(self, values):
        group = {"provenance": {"source": "docs/validation/data/remeasure.py",
                                "commands": self.commands, "revision": REVISION,
                                "machine": MACHINE}, **values}
        self.commands = []
        return group


DROP = {"created_utc", "command_line", "git_revision", "absolute_path", "timing", "timings",
        "output_dir", "program", "version", "scene", "scene_values", "provenance"}


def clean(value):
    """The deterministic part of a record: no dates, paths, revisions or timings."""
    if isinstance(value, dict):
        return {k: clean(v) for k, v in value.items()
                if k not in DROP and not k.startswith(("seconds", "wall"))}
    if isinstance(value, list):
        return [clean(v) for v in value]
    return value


def counts(record):
    return record["verdict_counts"]


def figure1(m):
    m.run("figure1", "--output-dir", "f1")
    f = m.json("f1/figure1.json")
    m.run("map", "--kernel", "eulerian", "--eulerian-support", "scaled", "--lambda1", "0.5:3:81",
          "--lambda2", "0.5:3:81", "--output", "scaled.csv")
    ends = list(csv.DictReader(open(m.work / "f1/data/figure1_exact_201_boundary.csv")))
    det = [float(r["lambda1_a"]) * float(r["lambda2_a"]) for r in ends]
    return m.group({"record": clean(f), "exact_boundary_lambda1_lambda2": [min(det), max(det)],
                    "scaled_81": counts(m.json("scaled.csv.json"))})


def stretch_shear(m):
    m.run("map", "--kernel", "eulerian", "--axes", "lambda1:gamma", "--lambda1", "0.6:1.6:41",
          "--gamma", "-0.6:0.6:41", "--lambda2", "1", "--output", "ss.csv")
    rows = list(csv.DictReader(open(m.work / "ss.csv")))
    stable = [r for r in rows if r["verdict"] in ("stable", "neutral")
              and not (float(r["lambda1"]) == 1 and float(r["gamma"]) == 0)]
    l1 = [float(r["lambda1"]) for r in stable]
    g = [abs(float(r["gamma"])) for r in stable]
    m.run("map", "--kernel", "lagrangian", "--axes", "lambda1:gamma", "--lambda1", "0.5:3:41",
          "--gamma", "-1:1:41", "--lambda2", "1", "--output", "lag_ss.csv")
    return m.group({"eulerian": {"counts": counts(m.json("ss.csv.json")),
                                 "islands": {"lambda1": [min(l1), max(l1)], "abs_gamma":
                                             [min(g), max(g)]}},
                    "lagrangian_area": m.json("lag_ss.csv.json")["misclassified_area_vs_exact"]})


def patch(m, name, kernel, l1, l2, *sets):
    args = ["run", "solver/scenes/periodic_patch.toml", "--output", name, "--set",
            f"discretisation.kernel={kernel}", "--set", f"state.lambda1={l1}", "--set",
            f"state.lambda2={l2}"]
    for s in sets:
        args += ["--set", s]
    m.run(*args)
    s = m.json(f"{name}/summary.json")
    return clean({k: s[k] for k in ("prediction", "measured", "twin_check", "energy", "steps")})


def twin(m):
    cases = {
        "lagrangian_2.2_1.4": patch(m, "t1", "lagrangian", 2.2, 1.4),
        "eulerian_1.1_1.0": patch(m, "t2", "eulerian", 1.1, 1.0),
        "eulerian_1.0_0.97": patch(m, "t3", "eulerian", 1.0, 0.97),
        "lagrangian_triangles_1.2_0.9_noise": patch(
            m, "t4", "lagrangian", 1.2, 0.9, "discretisation.arrangement=triangles",
            "perturbation.kind=noise"),
        "eulerian_0.8_0.8_noise": patch(m, "t5", "eulerian", 0.8, 0.8, "perturbation.kind=noise"),
        "lagrangian_nodal_1.2_1.0": patch(m, "t6", "lagrangian", 1.2, 1.0,
                                          "discretisation.integration=nodal"),
    }
    m.run("run", "solver/scenes/bar_wave.toml", "--output", "bar")
    bar = m.json("bar/summary.json")
    return m.group({"cases": cases, "bar_wave": clean(bar)})


def modes(m):
    out = {}
    for name, args in {
            "plate_free": ["--mesh", "analysis/meshes/plate_with_hole.msh"],
            "plate_free_nodal": ["--mesh", "analysis/meshes/plate_with_hole.msh",
                                 "--integration", "nodal"],
            "plate_clamped_stretched": ["--mesh", "analysis/meshes/plate_with_hole.msh", "--fix",
                                        "boundary", "--lambda1", "2.2", "--lambda2", "1.4"],
            "lattice_nodal": ["--lattice", "10", "--integration", "nodal"],
            "lattice_centre": ["--lattice", "10"],
            "lattice_triangles": ["--lattice", "10", "--arrangement", "triangles"]}.items():
        m.run("modes", *args, "--output", f"modes_{name}")
        j = m.json(f"modes_{name}/modes.json")
        rows = csv.DictReader(open(m.work / f"modes_{name}/modes.csv"))
        out[name] = {**clean(j), "modes": [{"omega2_over_omega0sq": float(
            r["omega2_over_omega0sq"]), "kind": r["kind"]} for r in rows]}
    return m.group(out)


def audit(m):
    m.run("run", "solver/scenes/plate_pull.toml", "--output", "pe", "--set",
          "discretisation.kernel=eulerian", *PLATE, ok=(3,))
    m.run("run", "solver/scenes/plate_pull.toml", "--output", "pl", *PLATE)
    m.run("audit", "pe")
    m.run("audit", "pl", "--fail-on", "unstable")
    summary = m.json("pe/summary.json")
    return m.group({"eulerian_run": {"fault": summary["fault"], "steps": summary["steps"],
                                     "final_time_s": summary["final_time_s"]},
                    "eulerian": clean(m.json("pe/audit.json")),
                    "lagrangian": clean(m.json("pl/audit.json"))})


if __name__ == "__main__":
    program = str(pathlib.Path(sys.argv[1]).resolve())
    REVISION = subprocess.run(["git", "describe", "--always", "--dirty"], cwd=ROOT,
                              capture_output=True, text=True).stdout.strip()
    MACHINE = (f"{os.cpu_count()} cores, load average {open('/proc/loadavg').read().split()[0]} "
               "at the start")
    with tempfile.TemporaryDirectory() as tmp:
        work = pathlib.Path(tmp)
        for folder in ("solver/scenes", "solver/meshes", "analysis/meshes"):
            shutil.copytree(ROOT / folder, work / folder)
        m = Measure(program, work)
        data = {"about": __doc__.split("\n")[0], "figure1": figure1(m),
                "stretch_shear": stretch_shear(m), "twin": twin(m), "modes": modes(m),
                "audit": audit(m)}
    out = ROOT / "docs/validation/data/measured.json"
    out.write_text(json.dumps(data, indent=1, sort_keys=True) + "\n")
    print(f"wrote {out}")
