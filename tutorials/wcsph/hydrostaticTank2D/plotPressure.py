"""Hydrostatic tank: pressure against depth, averaged over 1 s <= t <= 1.5 s, against
p = rho0 g (H - y). Writes pressure.png and prints the error at the bottom."""
import os
import sys

sys.path.insert(0, os.path.join(os.environ.get("SLUICE_DIR", "../../.."), "etc", "python"))
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import sluicecase

with open("system/sphDict") as f:
    solver = next(line.split()[1] for line in f if line.startswith("solver:")).upper()
rho0, g, H, dx = 1000.0, 9.81, 0.4, 0.01
rows = np.arange(0.5 * dx, H, dx)
sums = np.zeros_like(rows)
counts = np.zeros_like(rows)
for t, p in sluicecase.times(".", start=1.0):
    fluid = (p["kind"] == 0) & (np.abs(p["x"][:, 0] - 0.2) < 0.1)   # away from the side walls
    row = np.clip(np.round(p["x"][fluid, 1] / dx - 0.5).astype(int), 0, len(rows) - 1)
    np.add.at(sums, row, p["pressure"][fluid])
    np.add.at(counts, row, 1)
mean = sums / np.maximum(counts, 1)
exact = rho0 * g * (H - rows)
bottom = (mean[0] - exact[0]) / exact[0]
print(f"bottom row (y = {rows[0]:.3f} m): {mean[0]:.1f} Pa, rho0 g (H - y) = {exact[0]:.1f} Pa, "
      f"error {100 * bottom:+.2f} %")
print(f"largest error below half depth: {100 * np.max(np.abs(mean - exact)[rows < H / 2] / exact[rows < H / 2]):.2f} %")

fig, ax = plt.subplots(figsize=(5, 5))
ax.plot(exact, rows, "k-", label=r"$\rho_0 g (H - y)$")
ax.plot(mean, rows, "o", ms=3, label=f"Sluice {solver}, mean over 1-1.5 s")
ax.set_xlabel("pressure [Pa]")
ax.set_ylabel("y [m]")
ax.set_title(f"hydrostaticTank2D: bottom error {100 * bottom:+.2f} %")
ax.legend()
fig.tight_layout()
fig.savefig("pressure.png", dpi=120)
print("wrote pressure.png")
