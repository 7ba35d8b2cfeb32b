# SPDX-License-Identifier: Apache-2.0
"""Start-up Couette flow: u(y) at t = 0.1, 0.3 and 1 s against the series solution
(refdata/analytic.py, couette_transient), from the particles of the time directories, and the
probes' velocity at five heights over time (postProcessing/profile/<time>/velocity.dat, every
start time of a restarted run, in time order). Writes profile.png and prints the errors relative
to the plate speed U."""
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

U, nu, L = 2.5e-5, 1.0e-6, 1.0e-3
fig, (ax, bx) = plt.subplots(1, 2, figsize=(10, 4))
yy = np.linspace(0, L, 200)
for t, p in sluicecase.times("."):
    if not any(abs(t - s) < 1e-9 for s in (0.1, 0.3, 1.0)):
        continue
    f = p["kind"] == 0
    y, u = p["x"][f, 1], p["velocity"][f, 0]
    error = np.max(np.abs(u - analytic.couette_transient(y, t, U, nu, L))) / U
    print(f"t = {t:g} s: max |u - u_exact| = {100 * error:.2f} % of U")
    ax.plot(analytic.couette_transient(yy, t, U, nu, L) * 1e6, yy * 1e3, "k-")
    ax.plot(u * 1e6, y * 1e3, ".", ms=3, label=f"t = {t:g} s")
ax.set_xlabel(r"$u$ [$\mu$m/s]")
ax.set_ylabel("y [mm]")
ax.set_title("particles (dots), series solution (lines)")
ax.legend()

probes = sluicecase.function_object(".", "profile", "velocity")
heights = [1.25e-4, 2.5e-4, 5.0e-4, 7.5e-4, 8.75e-4]
t = probes[:, 0]
for k, y in enumerate(heights):
    bx.plot(t, probes[:, 1 + 3 * k] * 1e6, label=f"probe y = {y * 1e3:g} mm")
    bx.plot(t, analytic.couette_transient(y, t, U, nu, L) * 1e6, "k--", lw=0.8)
error = max(np.max(np.abs(probes[:, 1 + 3 * k] - analytic.couette_transient(y, t, U, nu, L)))
            for k, y in enumerate(heights)) / U
print(f"probes: max |u - u_exact| over the run = {100 * error:.2f} % of U")
bx.set_xlabel("t [s]")
bx.set_ylabel(r"$u$ [$\mu$m/s]")
bx.set_title("probes (lines), series solution (dashed)")
bx.legend(fontsize=7)
fig.suptitle("couette2D: Sluice WCSPH")
fig.tight_layout()
fig.savefig("profile.png", dpi=120)
print("wrote profile.png")
