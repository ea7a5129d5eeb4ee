"""Dispersion branches omega^2(k) along G-X-M-Y-G for both kernels at one stretched state.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/plot_dispersion.py branches.png
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import mfstab

out = sys.argv[1] if len(sys.argv) > 1 else "branches.png"
F = np.diag([1.2, 1.0])
fig, ax = plt.subplots(figsize=(6, 4))
for kernel, style in (("lagrangian", "-"), ("eulerian", "--")):
    d = mfstab.dispersion(F, kernel=kernel, points_per_leg=40)
    w2 = d["omega2_rad2_per_s2"].real
    for b in range(2):
        ax.plot(d["s_pi_over_h"], w2[:, b], style, color=f"C{b}",
                label=f"{kernel}, branch {b + 1}")
for s, name in d["ticks"]:
    ax.axvline(s, color="0.8", lw=0.8)
ax.set_xticks([s for s, _ in d["ticks"]], [n.replace("G", "$\\Gamma$") for _, n in d["ticks"]])
ax.axhline(0.0, color="k", lw=0.8)
ax.set_ylabel("Re $\\omega^2$ (rad$^2$/s$^2$)")
ax.set_title("F = diag(1.2, 1.0): Re $\\omega^2 < 0$ is an instability")
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(out, dpi=110)
print("wrote", out)
