# SPDX-License-Identifier: Apache-2.0
"""Viscous Poiseuille flow: the steady profile of the implicit run (this case) and of the
explicit one (explicitRun/) against u = F y (L - y) / (2 nu) (refdata/analytic.py), with the
steps, mean time steps and wall times their logs report. Writes profile.png."""
import os
import re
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

F, nu, L = 0.2, 1.0e-3, 1.0e-3
umax = F * L**2 / (8 * nu)


def summary(case):
    """(steps, mean deltaT, the time loop's wall time) from the solver's End: line."""
    log = open(os.path.join(case, "log.wcsphSolver")).read()
    m = re.search(r"End: (\d+) steps .* mean deltaT = ([0-9.e+-]+) s, .* time loop ([0-9.e+-]+) s wall", log)
    return int(m.group(1)), float(m.group(2)), float(m.group(3))


fig, ax = plt.subplots(figsize=(6, 4))
yy = np.linspace(0, L, 200)
ax.plot(analytic.poiseuille_steady(yy, F, nu, L) * 1e6, yy * 1e3, "k-", label="steady solution")
runs = {}
for name, case, marker in (("implicit", ".", "o"), ("explicit", "explicitRun", "x")):
    t, p = list(sluicecase.times(case))[-1]
    f = p["kind"] == 0
    y, u = p["x"][f, 1], p["velocity"][f, 0]
    error = np.max(np.abs(u - analytic.poiseuille_steady(y, F, nu, L))) / umax
    steps, dt, seconds = summary(case)
    runs[name] = (steps, dt, seconds)
    print(f"{name}: t = {t:g} s: max |u - u_steady| = {100 * error:.2f} % of u_max; "
          f"{steps} steps, mean deltaT = {dt:.3g} s, time loop {seconds:.3g} s wall")
    ax.plot(u * 1e6, y * 1e3, marker, ms=3, mfc="none", label=f"{name} ({steps} steps)")
print(f"time step ratio implicit / explicit = {runs['implicit'][1] / runs['explicit'][1]:.0f}, "
      f"wall time ratio explicit / implicit = {runs['explicit'][2] / runs['implicit'][2]:.1f}")
ax.set_xlabel(r"$u$ [$\mu$m/s]")
ax.set_ylabel("y [mm]")
ax.set_title("viscousPoiseuille2D: WCSPH, implicit and explicit viscosity")
ax.legend()
fig.tight_layout()
fig.savefig("profile.png", dpi=120)
print("wrote profile.png")
