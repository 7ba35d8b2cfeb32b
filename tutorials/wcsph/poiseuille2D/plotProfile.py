# SPDX-License-Identifier: Apache-2.0
"""Start-up Poiseuille flow: u(y) at t = 0.0225, 0.1125 and 1 s against the series solution of
Morris, Fox & Zhu (1997) (refdata/analytic.py). Writes profile.png and prints the errors
relative to u_max, averaged along x."""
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

F, nu, L = 2.0e-4, 1.0e-6, 1.0e-3
umax = F * L**2 / (8 * nu)
fig, ax = plt.subplots(figsize=(6, 4))
for t, p in sluicecase.times("."):
    if not any(abs(t - s) < 1e-9 for s in (0.0225, 0.1125, 1.0)):
        continue
    f = p["kind"] == 0
    y, u = p["x"][f, 1], p["velocity"][f, 0]
    exact = analytic.poiseuille_transient(y, t, F, nu, L)
    error = np.max(np.abs(u - exact)) / umax
    print(f"t = {t:g} s: max |u - u_exact| = {100 * error:.2f} % of u_max")
    yy = np.linspace(0, L, 200)
    ax.plot(analytic.poiseuille_transient(yy, t, F, nu, L) * 1e6, yy * 1e3, "k-")
    ax.plot(u * 1e6, y * 1e3, ".", ms=3, label=f"t = {t:g} s")
ax.set_xlabel(r"$u$ [$\mu$m/s]")
ax.set_ylabel("y [mm]")
ax.set_title("poiseuille2D: Sluice WCSPH (dots), Morris et al. 1997 (lines)")
ax.legend()
fig.tight_layout()
fig.savefig("profile.png", dpi=120)
print("wrote profile.png")
