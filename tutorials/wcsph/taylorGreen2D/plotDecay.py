# SPDX-License-Identifier: Apache-2.0
"""Taylor-Green vortex: the kinetic energy per unit mass (postProcessing/run/<time>/summary.dat,
every start time of a restarted run, in time order) and the largest speed (the time
directories) against the exact decay, refdata/analytic.py (taylor_green_kinetic_energy:
KE = U^2/4 exp(-4 nu k^2 t), max|v| = U exp(-2 nu k^2 t)). The solver is the one system/sphDict
names. Writes decay.png and prints the errors at the last time."""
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
import yaml

with open("system/sphDict") as f:
    solver = str(yaml.safe_load(f)["solver"]).upper()
with open("constant/fluidProperties") as f:
    nu = float(yaml.safe_load(f)["kinematicViscosity"])
names = [line.split() for line in sluicecase.function_object_header(".", "run", "summary")
         if line.startswith("Time")][0]
s = sluicecase.function_object(".", "run", "summary")
t, ke, mass = s[:, 0], s[:, names.index("kineticEnergy")], s[:, names.index("mass")]
ke = ke / mass
exact, _, umax_exact = analytic.taylor_green_kinetic_energy(t, U=1.0, nu=nu, L=1.0)
tt, umax = [], []
for time, p in sluicecase.times("."):
    tt.append(time)
    umax.append(np.max(np.linalg.norm(p["velocity"], axis=1)))
_, _, umax_at = analytic.taylor_green_kinetic_energy(np.array(tt), U=1.0, nu=nu, L=1.0)
print(f"t = {t[-1]:g} s: kinetic energy {100 * (ke[-1] / exact[-1] - 1):+.2f} % of the exact "
      f"decay, max|v| {100 * (umax[-1] / umax_at[-1] - 1):+.2f} %")
fig, ax = plt.subplots(figsize=(6, 4.5))
ax.semilogy(t, exact / exact[0], "k-", label=r"exact $e^{-4\nu k^2 t}$")
ax.semilogy(t, ke / ke[0], "b--", label=f"Sluice {solver}: kinetic energy / KE(0)")
ax.semilogy(np.array(tt), umax_at, "k:", label=r"exact $e^{-2\nu k^2 t}$")
ax.semilogy(np.array(tt), np.array(umax), "ro", ms=4, label=f"Sluice {solver}: max|v| / U")
ax.set_xlabel("t U / L")
ax.grid(alpha=0.3, which="both")
ax.legend()
ax.set_title(f"taylorGreen2D ({solver}): Re = {1 / nu:g}")
fig.tight_layout()
fig.savefig("decay.png", dpi=120)
print("wrote decay.png")
