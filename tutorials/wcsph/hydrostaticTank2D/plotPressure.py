# SPDX-License-Identifier: Apache-2.0
"""Hydrostatic tank: the pressure the function objects of system/sphDict measured, averaged
over 1 s <= t <= 1.5 s, against p = rho0 g (H - y): the probes down the middle of the tank
(postProcessing/profile/<time>/pressure.dat) and the floor sensor (postProcessing/floor/<time>/
pressure.dat), every start time of a restarted run, in time order. The solver is the one
system/sphDict names. Writes pressure.png and prints the errors."""
import os
import sys

sys.path.insert(0, os.path.join(os.environ.get("SLUICE_DIR", "../../.."), "etc", "python"))
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import sluicecase  # function_object(), function_object_header()
import yaml

with open("system/sphDict") as f:
    solver = str(yaml.safe_load(f)["solver"]).upper()
rho0, g, H = 1000.0, 9.81, 0.4


def settled(name):
    rows = sluicecase.function_object(".", name, "pressure")
    return rows[rows[:, 0] >= 1.0 - 1e-9, 1:].mean(axis=0)


# The probes' points, "Probe <i> (x y z)", from the header of their file.
heights = np.array([float(line.split("(")[1].split()[1])
                    for line in sluicecase.function_object_header(".", "profile", "pressure")
                    if line.startswith("Probe")])
probes = settled("profile")
floor = settled("floor")[0]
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
