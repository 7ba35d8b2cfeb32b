# SPDX-License-Identifier: Apache-2.0
"""Hydrostatic tank: the pressure the function objects of system/sphDict measured, averaged
over 1 s <= t <= 1.5 s, against p = rho0 g (H - y): the probes down the middle of the tank
(postProcessing/profile/0/pressure.dat) and the floor sensor (postProcessing/floor/0/
pressure.dat). Writes pressure.png and prints the errors."""
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

with open("system/sphDict") as f:
    solver = next(line.split()[1] for line in f if line.startswith("solver:")).upper()
rho0, g, H = 1000.0, 9.81, 0.4


def settled(file):
    rows = np.atleast_2d(np.loadtxt(file))
    return rows[rows[:, 0] >= 1.0 - 1e-9, 1:].mean(axis=0)


heights = []
with open("postProcessing/profile/0/pressure.dat") as f:
    for line in f:
        if line.startswith("# Probe"):
            heights.append(float(line.split("(")[1].split()[1]))
heights = np.array(heights)
probes = settled("postProcessing/profile/0/pressure.dat")
floor = settled("postProcessing/floor/0/pressure.dat")[0]
exact = rho0 * g * (H - heights)
errors = (probes - exact) / exact
print(f"probes, y = {heights[0]:g} ... {heights[-1]:g} m: largest error {100 * np.max(np.abs(errors)):.2f} %")
print(f"floor sensor: {floor:.1f} Pa, rho0 g H = {rho0 * g * H:.1f} Pa, error "
      f"{100 * (floor / (rho0 * g * H) - 1):+.2f} %")

fig, ax = plt.subplots(figsize=(5, 5))
yy = np.linspace(0, H, 50)
ax.plot(rho0 * g * (H - yy), yy, "k-", label=r"$\rho_0 g (H - y)$")
ax.plot(probes, heights, "o", label=f"Sluice {solver}: probes, mean over 1-1.5 s")
ax.plot([floor], [0], "s", label="floor sensor (wallPressure)")
ax.set_xlabel("pressure [Pa]")
ax.set_ylabel("y [m]")
ax.set_title(f"hydrostaticTank2D: floor {100 * (floor / (rho0 * g * H) - 1):+.2f} %")
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig("pressure.png", dpi=120)
print("wrote pressure.png")
