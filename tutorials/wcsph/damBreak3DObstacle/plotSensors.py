# SPDX-License-Identifier: Apache-2.0
"""Dam break against a box (SPHERIC Test 2): the pressures P1-P8 on the box (wallPressure
function objects frontFace and topFace) and the water heights H1-H4 (freeSurfaceGauge heights)
over time, and the surge front. Writes sensors.png and prints the first arrival of the water at
the box and the largest pressure of each sensor.

    /usr/bin/python3 plotSensors.py [experiment.csv]

experiment.csv, when given, is the measured data of SPHERIC Test 2 (Kleefsman et al. 2005;
https://www.spheric-sph.org/tests/test-02): columns named Time, P1 ... P8, H1 ... H4 (comma- or
space-separated, '#' lines skipped). The repository does not carry it.

The function objects' rows are those of postProcessing/<name>/<time>/<quantity>.dat, every start
time of a restarted run, in time order."""
import os
import sys

sys.path.insert(0, os.path.join(os.environ.get("SLUICE_DIR", "../../.."), "etc", "python"))
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import sluicecase  # function_object()


def load(name, quantity):
    return sluicecase.function_object(".", name, quantity)


front, top = load("frontFace", "pressure"), load("topFace", "pressure")
heights, surge = load("heights", "elevation"), load("front", "front")
experiment = None
if len(sys.argv) > 1:
    with open(sys.argv[1]) as f:
        lines = [line for line in f if line.strip() and not line.startswith("#")]
    delimiter = "," if "," in lines[0] else None
    names = [n.strip() for n in lines[0].replace(",", " ").split()]
    values = np.loadtxt(lines[1:], delimiter=delimiter)
    experiment = {n: values[:, i] for i, n in enumerate(names)}

t = front[:, 0]
wet = np.nan_to_num(front[:, 1]) > 0
arrival = t[np.argmax(wet)] if wet.any() else float("nan")
print(f"first pressure on P1 (the water reaches the box) at t = {arrival:.3f} s")
for k in range(4):
    print(f"P{k + 1}: largest {np.nanmax(front[:, 1 + k]):.0f} Pa at t = "
          f"{t[np.nanargmax(front[:, 1 + k])]:.3f} s")
for k in range(4):
    print(f"P{k + 5}: largest {np.nanmax(top[:, 1 + k]):.0f} Pa")
print(f"H1-H4 at the end (t = {heights[-1, 0]:g} s): " +
      ", ".join(f"{heights[-1, 1 + k]:.3f} m" for k in range(4)))

fig, axes = plt.subplots(2, 2, figsize=(11, 7))
for k, ax in enumerate(axes[0]):
    for j in range(2):
        s = 2 * k + j
        ax.plot(front[:, 0], front[:, 1 + s] / 1e3, label=f"P{s + 1} Sluice")
        if experiment is not None and f"P{s + 1}" in experiment:
            ax.plot(experiment["Time"], experiment[f"P{s + 1}"] / 1e3, "k:", lw=0.8,
                    label=f"P{s + 1} experiment")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("pressure [kPa]")
    ax.set_title("front face of the box")
    ax.legend(fontsize=8)
ax = axes[1][0]
for k in range(4):
    ax.plot(heights[:, 0], heights[:, 1 + k], label=f"H{k + 1} Sluice")
    if experiment is not None and f"H{k + 1}" in experiment:
        ax.plot(experiment["Time"], experiment[f"H{k + 1}"], "k:", lw=0.8)
ax.set_xlabel("t [s]")
ax.set_ylabel("water height [m]")
ax.set_title("gauges H1-H4 (experiment dotted when given)")
ax.legend(fontsize=8)
ax = axes[1][1]
for k in range(4):
    ax.plot(top[:, 0], top[:, 1 + k] / 1e3, label=f"P{k + 5} Sluice")
ax.set_xlabel("t [s]")
ax.set_ylabel("pressure [kPa]")
ax.set_title("top of the box")
ax.legend(fontsize=8)
fig.suptitle("damBreak3DObstacle (SPHERIC Test 2): Sluice WCSPH")
fig.tight_layout()
fig.savefig("sensors.png", dpi=110)
print("wrote sensors.png")
