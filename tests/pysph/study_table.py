#!/usr/bin/python3
"""SCHEME.md's tables of growth rates and claims, made from results.json (never typed by hand).

  study_table.py results.json                 print the tables
  study_table.py results.json --write FILE    replace the text between the markers in FILE
  study_table.py results.json --check FILE    exit 1 if FILE's tables differ from results.json
Exit code 2 on bad input (a missing file or markers).
"""
import argparse
import json
import os
import sys
import tempfile

BEGIN, END = "<!-- results-table:begin -->", "<!-- results-table:end -->"
VISCOSITY = {False: "off", True: "1, 1"}


def number(value, digits=5):
    return "—" if value is None else "{:+.{}f}".format(value, digits)


def with_error(value, error):
    if value is None:
        return "—"
    return number(value) + ("" if error is None else " ± {:.0e}".format(error))


def agreement(entry):
    a = entry["agreement"]
    if a is None:
        return "—"
    if a["relative"] is not None:
        return "{:+.2%}".format(a["relative"])
    return "{:+.0e} abs".format(a["absolute"])


def rows(results):
    head = ("| case | state | eps | alpha, beta | mode | integrated (EPEC run) | linearised, EPEC "
            "| linearised Re(lambda) | Im(lambda) | closed form | run vs linearised |")
    lines = [head, "|" + "---|" * 11]
    for case in results["cases"]:
        s = case["settings"]
        for mode, e in case["modes"].items():
            lines.append("| {} | {} | {:g} | {} | {} | {} | {} | {} | {} | {} | {} |".format(
                case["tag"], case["state"], s["eps"], VISCOSITY[s["alpha"] > 0], mode,
                with_error(e["integrated"], e["integrated_stderr"]), number(e["linearised_epec"]),
                number(e["linearised"]), number(e["linearised_imag"], 4), number(e["spec"]),
                agreement(e)))
    return lines


def claim_rows(results):
    lines = ["| claim | holds in PySPH | integrated rates (c_L/dx) |", "|---|---|---|"]
    for c in results["claims"]:
        nums = ", ".join("{} {}".format(k, number(v)) for k, v in c["numbers"].items())
        lines.append("| {} | {} | {} |".format(c["claim"], "yes" if c["holds"] else "**no**", nums))
    return lines


def tables(results):
    first = results["cases"][0]
    d = first["derived"]
    states = {}
    for case in results["cases"]:
        states.setdefault(case["state"], (case["settings"]["stretch_x"], case["derived"]["sigma_over_E"]))
    state_text = "; ".join("{} lambda_x = {:g}: sigma/E = ({:+.4f}, {:+.4f}, {:+.4f}) (xx, yy, zz)".format(
        name, stretch, *sigma) for name, (stretch, sigma) in states.items())
    text = ["Rates in units of c_L/dx (c_L = {:.4g} m/s, dx = {:g} m: 1 c_L/dx = {:.4g} 1/s); "
            "dt = {:.3g} dx/c_L; {}. Made by `run_study.py` ({}, PySPH {}) in {:.0f} s at load "
            "{:.0f}; table by `study_table.py`."
            .format(d["c_longitudinal"], first["settings"]["dx"], d["unit_per_s"],
                    d["dt_cL_over_dx"], state_text, results["git_revision"], results["pysph_version"],
                    results["wall_s"], results["load_average_at_end"][1]), ""]
    return "\n".join(text + rows(results) + [""] + claim_rows(results))


def replaced(document, table):
    if BEGIN not in document or END not in document:
        return None
    head, rest = document.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    return head + BEGIN + "\n" + table + "\n" + END + tail


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("results")
    group = p.add_mutually_exclusive_group()
    group.add_argument("--write")
    group.add_argument("--check")
    a = p.parse_args()
    for path in (a.results, a.write or a.check):
        if path and not os.path.isfile(path):
            p.error("{}: no such file".format(path))
    with open(a.results) as f:
        table = tables(json.load(f))
    target = a.write or a.check
    if not target:
        print(table)
        return 0
    with open(target) as f:
        document = f.read()
    new = replaced(document, table)
    if new is None:
        p.error("{} has no {} ... {} markers".format(target, BEGIN, END))
    if a.check:
        if new != document:
            print("{}: its results table differs from {}; run study_table.py --write"
                  .format(target, a.results), file=sys.stderr)
            return 1
        print("{}: results table equals {}".format(target, a.results))
        return 0
    fd, temporary = tempfile.mkstemp(dir=os.path.dirname(os.path.abspath(target)), prefix=".table.")
    with os.fdopen(fd, "w") as f:
        f.write(new)
    os.chmod(temporary, os.stat(target).st_mode & 0o777)
    os.replace(temporary, target)
    return 0


if __name__ == "__main__":
    sys.exit(main())
