"""The stable domain of the Eulerian kernel against the material's own, drawn with matplotlib.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/plot_map.py eulerian_map.png
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.colors import ListedColormap

import mfstab

out = sys.argv[1] if len(sys.argv) > 1 else "eulerian_map.png"
m = mfstab.map(kernel="eulerian", lambda1="0.5:3:26", lambda2="0.5:3:26", k_samples=8)

fig, ax = plt.subplots(figsize=(5.5, 5))
colours = ListedColormap(["#9fd89f", "#d8d89f", "#e8a0a0", "#b0b0b0"])  # verdict codes 0..3
ax.pcolormesh(m["lambda1"], m["lambda2"], m["verdict_code"], cmap=colours, vmin=-0.5, vmax=3.5,
              shading="nearest")
for seg in m["boundary"]:
    ax.plot(seg[:, 0], seg[:, 1], "k-", lw=1.5)
for seg in m["exact_boundary"]:
    ax.plot(seg[:, 0], seg[:, 1], "b--", lw=1)
for code, name in enumerate(m["verdict_codes"]):
    ax.fill_between([], [], color=colours(code), label=name)
ax.plot([], [], "k-", label="method boundary")
ax.plot([], [], "b--", label="material (exact) boundary")
ax.set_xlabel("$\\lambda_1$")
ax.set_ylabel("$\\lambda_2$")
ax.set_aspect("equal")
ax.set_title(f"Eulerian kernel: {m['counts']['unstable']} of {m['verdict'].size} states unstable\n"
             f"misclassified area {m['misclassified_area_vs_exact']:.3f}")
ax.legend(loc="upper right", fontsize=8, framealpha=0.9)
fig.tight_layout()
fig.savefig(out, dpi=110)
print("wrote", out)
