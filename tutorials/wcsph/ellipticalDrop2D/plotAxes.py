# SPDX-License-Identifier: Apache-2.0
"""Elliptical drop: the semi-axes a (along x) and b (along y) of the particles of every time
directory, from their second moments (a = 2 sqrt(<x^2>), b = 2 sqrt(<y^2>), mass-weighted;
exact for a uniform ellipse), against Monaghan's solution (refdata/analytic.py,
elliptical_drop). Writes axes.png (the semi-axes over time, and the drop at the last time with
the exact ellipse) and prints the errors at the last time."""
import os
import sys

sluice = os.environ.get("SLUICE_DIR", "../../..")
sys.path.insert(0, os.path.join(sluice, "etc", "python"))
sys.path.insert(0, os.path.join(sluice, "refdata"))
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import analytic
import sluicecase

t, a, b, last = [], [], [], None
for time, p in sluicecase.times("."):
    x, m = p["x"], p["mass"]
    t.append(time)
    a.append(2 * np.sqrt(np.sum(m * x[:, 0] ** 2) / np.sum(m)))
    b.append(2 * np.sqrt(np.sum(m * x[:, 1] ** 2) / np.sum(m)))
    last = p
exact = analytic.elliptical_drop(t_end=t[-1])
ae = np.interp(t[-1], exact["t"], exact["a"])
be = np.interp(t[-1], exact["t"], exact["b"])
print(f"t = {t[-1]:g} s: a = {a[-1]:.4f} R (exact {ae:.4f}, {100 * (a[-1] / ae - 1):+.2f} %), "
      f"b = {b[-1]:.4f} R (exact {be:.4f}, {100 * (b[-1] / be - 1):+.2f} %)")
fig, (ax, bx) = plt.subplots(1, 2, figsize=(10, 4.5))
ax.plot(exact["t"] * 1e3, exact["a"], "k-", lw=0.8, label="Monaghan (1994), a and b")
ax.plot(exact["t"] * 1e3, exact["b"], "k-", lw=0.8)
ax.plot(np.array(t) * 1e3, a, "bo", ms=4, label="Sluice WCSPH, a")
ax.plot(np.array(t) * 1e3, b, "rs", ms=4, label="Sluice WCSPH, b")
ax.set_xlabel("t [ms]")
ax.set_ylabel("semi-axis / R")
ax.grid(alpha=0.3)
ax.legend()
bx.plot(last["x"][:, 0], last["x"][:, 1], ".", ms=1)
phi = np.linspace(0, 2 * np.pi, 400)
bx.plot(ae * np.cos(phi), be * np.sin(phi), "k-", lw=0.8, label="exact ellipse")
bx.set_aspect("equal")
bx.set_title(f"t = {t[-1] * 1e3:g} ms")
bx.legend(loc="lower left", fontsize=7)
fig.suptitle("ellipticalDrop2D: Sluice WCSPH against Monaghan (1994)")
fig.tight_layout()
fig.savefig("axes.png", dpi=120)
print("wrote axes.png")
