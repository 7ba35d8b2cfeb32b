# SPDX-License-Identifier: Apache-2.0
"""Dam break against a wall (H = 0.6 m, column 2H long, tank 5.366 H): the pressure on the
downstream wall, T = t sqrt(g/H), p / (rho g H), against refdata/ (digitised):

- Buchner (2002), experiment, P1 at 160 mm and P2 at 584 mm, and Marrone et al.'s (2011) delta-SPH
  on the same plots at H/dx 40 and 320 (pressure.png);
- De Courcy et al.'s (2024) delta-SPH at H/dx 400 at 6, 30, 60 and 160 mm (pressureDeCourcy.png).

For each sensor it prints four figures (the validation test tests/validation/test_damBreakImpact.cpp
computes the same ones):

- arrival: the first T at which the 0.1-T running mean reaches 0.1 rho g H;
- peak: the largest running mean before T = 3.5;
- plateau: the mean over T in [4.5, 5.7];
- oscillation: the RMS about the running mean over T in [2.6, 5.7].

The sensors are the wallPressure function object `wall` of system/sphDict
(postProcessing/wall/<time>/pressure.dat, every start time of a restarted run, in time order)."""
import os
import sys

sys.path.insert(0, os.path.join(os.environ.get("SLUICE_DIR", "../../.."), "etc", "python"))
import numpy as np
import sluicecase  # function_object(), refdata()
import yaml

H, G, RHO0 = 0.6, 9.81, 1000.0
WINDOW = 0.1  # the running mean's width in T
# The columns of the function object: height above the floor [mm], name, reference files.
SENSORS = [
    (6, "De Courcy P1", ["dambreak2d_decourcy2024_deltaSPH_pressure_P1.csv"]),
    (30, "De Courcy P2", ["dambreak2d_decourcy2024_deltaSPH_pressure_P2.csv"]),
    (60, "De Courcy P3", ["dambreak2d_decourcy2024_deltaSPH_pressure_P3.csv"]),
    (160, "Buchner P1, De Courcy P4", ["dambreak2d_buchner2002_pressure_P1_trixi.csv",
                                       "dambreak2d_marrone2011_deltaSPH_pressure_P1_numerical.csv",
                                       "dambreak2d_decourcy2024_deltaSPH_pressure_P4.csv"]),
    (584, "Buchner P2", ["dambreak2d_buchner2002_pressure_P2_trixi.csv",
                         "dambreak2d_marrone2011_deltaSPH_pressure_P2_numerical.csv"]),
]


def read_sensors(case=".", name="wall"):
    """T and p / (rho g H) of each sensor (a column each); nan (no fluid near) as 0."""
    rows = sluicecase.function_object(case, name, "pressure")
    return rows[:, 0] * np.sqrt(G / H), np.nan_to_num(rows[:, 1:]) / (RHO0 * G * H)


def running_mean(T, p, width=WINDOW):
    """The mean of the samples in [T - width/2, T + width/2], at each sample."""
    c = np.concatenate([[0.0], np.cumsum(p)])
    lo = np.searchsorted(T, T - width / 2, side="left")
    hi = np.searchsorted(T, T + width / 2, side="right")
    return (c[hi] - c[lo]) / (hi - lo)


def figures(T, p):
    m = running_mean(T, p)
    k = int(np.argmax(m >= 0.1))
    if m[k] < 0.1:
        arrival = np.nan  # never
    elif k == 0:
        arrival = T[0]  # a digitised curve that starts at the impact
    else:
        arrival = T[k - 1] + (0.1 - m[k - 1]) * (T[k] - T[k - 1]) / (m[k] - m[k - 1])
    after = (T >= 2.6) & (T <= 5.7)
    return {"arrival": arrival, "peak": m[T < 3.5].max(),
            "plateau": p[(T >= 4.5) & (T <= 5.7)].mean(),
            "oscillation": np.sqrt(np.mean((p[after] - m[after]) ** 2))}


def reference(name):
    """(label, T, p) of a reference file: its first curve, or Marrone's H/dx 40."""
    ref = sluicecase.refdata(name)
    column = "h40" if "marrone" in name else "p_over_rhogH"
    order = np.argsort(ref["T"], kind="stable")
    T, p = ref["T"][order], ref[column][order]
    ok = ~np.isnan(p)
    label = ("Buchner (2002), experiment" if "buchner" in name else
             "Marrone et al. (2011), H/dx 40" if "marrone" in name else
             "De Courcy et al. (2024), H/dx 400")
    return label, T[ok], p[ok]


def describe(f):
    return (f"arrival T {f['arrival']:.3f}, peak {f['peak']:.3f}, plateau {f['plateau']:.3f}, "
            f"oscillation {f['oscillation']:.3f}")


def plot(T, p, solver):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    for out, columns in (("pressure.png", (3, 4)), ("pressureDeCourcy.png", (0, 1, 2, 3))):
        fig, axes = plt.subplots(len(columns), 1, figsize=(7, 2.6 * len(columns)), sharex=True)
        for ax, s in zip(axes, columns):
            y, name, files = SENSORS[s]
            ax.plot(T, p[:, s], "-", color="0.75", lw=0.5, label=f"Sluice {solver}, raw")
            ax.plot(T, running_mean(T, p[:, s]), "b-", label=f"Sluice, {WINDOW}-T running mean")
            for f in files:
                if out == "pressureDeCourcy.png" and "decourcy" not in f:
                    continue
                label, Tr, pr = reference(f)
                style = "ks" if "buchner" in f else "g-" if "marrone" in f else "r-"
                ax.plot(Tr, pr, style, ms=2.5, lw=1, label=label)
            ax.set_ylabel(f"{y} mm: p / (rho g H)")
            ax.set_title(name, fontsize=8)
            top = np.percentile(running_mean(T, p[:, s]), 99.5)
            ax.set_ylim(-0.2, max(1.0, 1.3 * top))
            ax.legend(fontsize=6)
        axes[-1].set_xlabel(r"$T = t\sqrt{g/H}$")
        axes[-1].set_xlim(2, 7)
        fig.tight_layout()
        fig.savefig(out, dpi=110)


if __name__ == "__main__":
    with open("system/sphDict") as f:
        solver = str(yaml.safe_load(f)["solver"]).upper()
    T, p = read_sensors()
    for s, (y, name, files) in enumerate(SENSORS):
        print(f"{y} mm ({name}): Sluice {describe(figures(T, p[:, s]))}")
        for f in files:
            label, Tr, pr = reference(f)
            print(f"    {label}: {describe(figures(Tr, pr))}")
    plot(T, p, solver)
