# SPDX-License-Identifier: Apache-2.0
"""Martin & Moyce (1952) dam break: surge front Z = x/a against T = t sqrt(2g/a) (Table 2) and
column height h/(2a) at the back wall against tau = t sqrt(g/a) (Table 6). Writes front.png and
columnHeight.png and prints the errors the validation test checks.

Both come from the function objects of system/sphDict, written during the run: the front is
surgeFront's (the largest x of the largest connected body of fluid, plus dx/2, so a lone splash
ahead of the surge does not count), the column height freeSurfaceGauge's at 2 dx from the back
wall (postProcessing/front/<time>/front.dat, postProcessing/column/<time>/elevation.dat, every
start time of a restarted run, in time order). The solver is the one system/sphDict names."""
import os
import sys

sys.path.insert(0, os.path.join(os.environ.get("SLUICE_DIR", "../../.."), "etc", "python"))
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import sluicecase  # function_object(), refdata()
import yaml

with open("system/sphDict") as f:
    solver = str(yaml.safe_load(f)["solver"]).upper()
a, g = 0.05715, 9.81
# The function objects of system/sphDict: the surge front and the column gauge.
front_rows = sluicecase.function_object(".", "front", "front")
column_rows = sluicecase.function_object(".", "column", "elevation")
T, Z = front_rows[:, 0] * np.sqrt(2 * g / a), front_rows[:, 1] / a
tau, Hc = column_rows[:, 0] * np.sqrt(g / a), np.nan_to_num(column_rows[:, 1]) / (2 * a)

front = sluicecase.refdata("dambreak2d_surge_front_martin_moyce1952_table2.csv")
column = sluicecase.refdata("dambreak2d_column_height_martin_moyce1952_table6.csv")
Tm, Zm = front["T_ocellaris"], front["Z_ocellaris"]
taum, Hm = column["tau"], column["eta"]


def rms_front(shift):
    sel = (Tm >= 1.0) & (Tm <= 3.0)
    Zs = np.interp(Tm[sel] - shift, T, Z)   # simulation at the experiment's time, shifted
    return np.sqrt(np.mean(((Zs - Zm[sel]) / Zm[sel]) ** 2))


shifts = np.arange(0.0, 0.2001, 0.01)
errors = np.array([rms_front(s) for s in shifts])
best = shifts[np.argmin(errors)]
sel = (taum >= 0.5) & (taum <= 2.5)
Hs = np.interp(taum[sel], tau, Hc)
column_error = np.max(np.abs(Hs - Hm[sel]) / Hm[sel])
print(f"surge front RMS relative error over T in [1, 3]: {100 * errors[0]:.2f} % unshifted, "
      f"{100 * errors.min():.2f} % with the gate shift T + {best:.2f}")
print(f"column height max relative error over tau in [0.5, 2.5]: {100 * column_error:.2f} %")

fig, ax = plt.subplots(figsize=(6, 4))
ax.plot(Tm, Zm, "ks", label="Martin & Moyce (1952), Table 2")
ax.plot(T, Z, "b-", label=f"Sluice {solver}")
ax.plot(T + best, Z, "b--", label=f"Sluice, T + {best:.2f} (gate)")
ax.set_xlabel(r"$T = t\sqrt{2g/a}$")
ax.set_ylabel(r"$Z = x_{front}/a$")
ax.set_xlim(0, 3.5)
ax.set_ylim(1, 4.5)
ax.legend()
fig.tight_layout()
fig.savefig("front.png", dpi=120)
fig, ax = plt.subplots(figsize=(6, 4))
ax.plot(taum, Hm, "ks", label="Martin & Moyce (1952), Table 6")
ax.plot(tau, Hc, "b-", label=f"Sluice {solver}")
ax.set_xlabel(r"$\tau = t\sqrt{g/a}$")
ax.set_ylabel(r"$h / 2a$")
ax.set_xlim(0, 3)
ax.legend()
fig.tight_layout()
fig.savefig("columnHeight.png", dpi=120)
print("wrote front.png and columnHeight.png")
