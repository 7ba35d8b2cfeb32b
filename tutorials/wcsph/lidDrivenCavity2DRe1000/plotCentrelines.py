# SPDX-License-Identifier: Apache-2.0
"""Lid-driven cavity: u on the vertical centreline x = 0.5 and v on the horizontal one y = 0.5,
from the probes function objects (postProcessing/{vertical,horizontal}Centreline/<time>/
velocity.dat, every start time of a restarted run: their last row), against Ghia, Ghia & Shin
(1982), Tables I and II (refdata/). The Reynolds number is U L / nu with U = 1 m/s, L = 1 m and
nu from constant/fluidProperties; the solver is the one system/sphDict names. Writes
centrelines.png and prints the RMS and largest differences at Ghia's points, in % of U."""
import os
import sys

sluice = os.environ.get("SLUICE_DIR", "../../..")
sys.path.insert(0, os.path.join(sluice, "etc", "python"))
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import sluicecase
import yaml

with open("system/sphDict") as f:
    solver = str(yaml.safe_load(f)["solver"]).upper()
with open("constant/fluidProperties") as f:
    nu = float(yaml.safe_load(f)["kinematicViscosity"])
Re = int(round(1.0 / nu))
u = sluicecase.function_object(".", "verticalCentreline", "velocity")
v = sluicecase.function_object(".", "horizontalCentreline", "velocity")
t = u[-1, 0]
along = np.arange(1, (u.shape[1] - 1) // 3 + 1) / ((u.shape[1] - 1) // 3 + 1)
uc, vc = u[-1, 1::3], v[-1, 2::3]
gu = sluicecase.refdata("ghia1982_cavity_u_vertical_centreline.csv")
gv = sluicecase.refdata("ghia1982_cavity_v_horizontal_centreline.csv")
fig, (ax, bx) = plt.subplots(1, 2, figsize=(10, 4.5))
for axis, x, f, gx, gf, name in ((ax, along, uc, gu["y"], gu[f"u_Re{Re}"], "u"),
                                (bx, along, vc, gv["x"], gv[f"v_Re{Re}"], "v")):
    inside = (gx > along[0]) & (gx < along[-1])
    d = np.interp(gx[inside], x, f) - gf[inside]
    print(f"Re {Re}, t = {t:g} s: {name} on the centreline, RMS {100 * np.sqrt(np.mean(d**2)):.2f} %"
          f" of U, largest {100 * np.max(np.abs(d)):.2f} % ({inside.sum()} of Ghia's points)")
    if name == "u":
        axis.plot(f, x, "b-", label=f"Sluice {solver} (probes)")
        axis.plot(gf, gx, "ko", mfc="none", label="Ghia et al. (1982)")
        axis.set_xlabel("u / U on x = 0.5")
        axis.set_ylabel("y / L")
    else:
        axis.plot(x, f, "b-", label=f"Sluice {solver} (probes)")
        axis.plot(gx, gf, "ko", mfc="none", label="Ghia et al. (1982)")
        axis.set_xlabel("x / L")
        axis.set_ylabel("v / U on y = 0.5")
    axis.grid(alpha=0.3)
    axis.legend()
fig.suptitle(f"{os.path.basename(os.getcwd())}: Re = {Re}, t = {t:g} L/U")
fig.tight_layout()
fig.savefig("centrelines.png", dpi=120)
print("wrote centrelines.png")
