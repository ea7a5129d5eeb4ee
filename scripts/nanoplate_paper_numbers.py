#!/usr/bin/python3
"""Writes figures/nanoplate/paper_numbers.json from the outputs of `mfstab nanoplate-mm`
(figures/nanoplate/mm.json and mm_energy.csv): the paper's numbers (section 4.2) beside ours. The
rows `mfstab nanoplate` added (tagged with their plate in brackets) are kept.

    /usr/bin/python3 scripts/nanoplate_paper_numbers.py [figures/nanoplate]
"""
import csv
import json
import math
import os
import sys

folder = sys.argv[1] if len(sys.argv) > 1 else "figures/nanoplate"
mm = json.load(open(os.path.join(folder, "mm.json")))
rows = list(csv.DictReader(open(os.path.join(folder, "mm_energy.csv"))))
energy = [(float(r["strain"]), float(r["strain_energy_epsilon"])) for r in rows]
# the first step whose strain energy falls: the crack has run through the plate
broken = next((energy[i][0] for i in range(1, len(energy)) if energy[i][1] < energy[i - 1][1]),
              None)
spacing_nm = math.sqrt(2.0 * 270.0 * 280.0 / 86915.0 / math.sqrt(3.0))
out = {
    "source": "Xiao & Yang 2006, section 4.2 (cracked nanoplate); ours: mfstab "
              + mm.get("version", "") + " nanoplate-mm on Debian's LAMMPS (/usr/bin/lmp), "
              + mm.get("created_utc", ""),
    "rows": [
        {"quantity": "atoms in the plate", "unit": "1", "paper": 86915, "ours": mm["atoms"],
         "note": "%d x %d rows of the triangular lattice for 270 x 280 nm" % (mm["nx"], mm["ny"])},
        {"quantity": "lattice spacing", "unit": "nm", "paper": 2.0 ** (1 / 6) * 1.833,
         "ours": spacing_nm,
         "note": "paper: r0 = 2^(1/6) sigma with sigma = 1.833 nm, inconsistent with its size and "
                 "atom count; ours: derived from 270 x 280 nm and 86,915 atoms"},
        {"quantity": "molecular mechanics time", "unit": "s", "paper": 2400,
         "ours": mm["lammps_seconds"],
         "note": "LAMMPS serial on this machine, %d load steps, min_style cg, ftol %g"
                 % (len(rows) - 1, mm["force_tolerance"]) + "; `mfstab nanoplate` times the "
                 "meshfree models beside LAMMPS in one run (its rows, tagged [plate])"},
    ],
}
for s, e in energy[1:]:
    if abs(s - 0.01) < 1e-9 or abs(s - 0.012) < 1e-9:
        out["rows"].append({"quantity": "MM strain energy at %.1f %% strain" % (100 * s),
                            "unit": "epsilon", "paper": None, "ours": e,
                            "note": "potential energy minus that of the unloaded plate"})
if broken is not None:
    out["rows"].append({"quantity": "strain at which the crack runs through the plate (MM)",
                        "unit": "1", "paper": None, "ours": broken,
                        "note": "nearest-neighbour LJ cut at 1.5 r0: the crack-tip bonds pass the "
                                "cutoff; the paper reports sigma_yy contours at 2 % and no fracture"})
# the rows `mfstab nanoplate` wrote (their quantity ends in a [plate label]) are kept
old_path = os.path.join(folder, "paper_numbers.json")
if os.path.exists(old_path):
    for r in json.load(open(old_path)).get("rows", []):
        if r.get("quantity", "").endswith("]"):
            out["rows"].append(r)
tmp = os.path.join(folder, "paper_numbers.json.tmp")
with open(tmp, "w") as f:
    json.dump(out, f, indent=2)
    f.write("\n")
os.replace(tmp, os.path.join(folder, "paper_numbers.json"))
print("wrote", os.path.join(folder, "paper_numbers.json"))
