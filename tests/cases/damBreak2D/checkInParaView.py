# SPDX-License-Identifier: Apache-2.0
"""Opens a case's .pvd and 0/particles.vtp with ParaView and checks them against the case format.

The expected particle count is computed here from system/particleDict by counting the lattice
sites (i + 1/2) dx of each region, independently of particleGen (box and boxWalls only).
"""
import math
import os
import sys

import yaml
from paraview import servermanager
from paraview.simple import OpenDataFile, UpdatePipeline

case = sys.argv[1]
name = os.path.basename(os.path.normpath(case))
with open(os.path.join(case, "system", "particleDict")) as f:
    pdict = yaml.safe_load(f)
dx = pdict["particleSpacing"]


def sites(lo, hi):
    """Lattice indices i with lo <= (i + 1/2) dx < hi."""
    return set(range(math.ceil(lo / dx - 0.5 - 1e-9), math.ceil(hi / dx - 0.5 - 1e-9)))


taken = set()
expected = {}
for region in pdict["regions"]:
    if "box" in region:
        b = region["box"]
        cells = {(i, j) for i in sites(b["min"][0], b["max"][0]) for j in sites(b["min"][1], b["max"][1])}
    else:
        w = region["boxWalls"]
        n = w.get("layers", 3) * dx
        opened = set(w.get("open", []))
        lo = [w["min"][k] - (0 if ("xmin", "ymin")[k] in opened else n) for k in range(2)]
        hi = [w["max"][k] + (0 if ("xmax", "ymax")[k] in opened else n) for k in range(2)]
        outer = {(i, j) for i in sites(lo[0], hi[0]) for j in sites(lo[1], hi[1])}
        inner = {(i, j) for i in sites(w["min"][0], w["max"][0]) for j in sites(w["min"][1], w["max"][1])}
        cells = outer - inner
    cells -= taken
    taken |= cells
    expected[region["name"]] = len(cells)
total = sum(expected.values())

failures = []
for label, path in (("vtp", os.path.join(case, "0", "particles.vtp")), ("pvd", os.path.join(case, name + ".pvd"))):
    reader = OpenDataFile(path)
    if reader is None:
        failures.append(f"{label}: ParaView cannot open {path}")
        continue
    UpdatePipeline(time=0.0, proxy=reader)
    data = servermanager.Fetch(reader)
    points = data.GetNumberOfPoints()
    arrays = {}
    pd = data.GetPointData()
    for i in range(pd.GetNumberOfArrays()):
        arrays[pd.GetArrayName(i)] = pd.GetArray(i).GetNumberOfComponents()
    print(f"{label}: {points} points (expected {total} = {expected}), arrays {arrays}")
    if points != total:
        failures.append(f"{label}: {points} points, expected {total}")
    for array, comps in {"velocity": 3, "density": 1, "pressure": 1, "mass": 1, "kind": 1, "id": 1}.items():
        if arrays.get(array) != comps:
            failures.append(f"{label}: array {array} has {arrays.get(array)} components, expected {comps}")
    if data.GetNumberOfCells() != points:
        failures.append(f"{label}: {data.GetNumberOfCells()} cells, expected one vertex per particle")
    if label == "pvd":
        steps = list(reader.TimestepValues) if hasattr(reader.TimestepValues, "__len__") else [reader.TimestepValues]
        written = sorted(float(d) for d in os.listdir(case)
                         if os.path.isfile(os.path.join(case, d, "particles.vtp")))
        print(f"pvd: time steps {steps}, time directories {written}")
        if [round(s, 9) for s in steps] != [round(w, 9) for w in written] or len(written) < 2:
            failures.append(f"pvd: time steps {steps}, expected the time directories {written}")
        for t in steps:
            UpdatePipeline(time=t, proxy=reader)
            n = servermanager.Fetch(reader).GetNumberOfPoints()
            if n != total:
                failures.append(f"pvd: {n} points at t = {t}, expected {total}")

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("ParaView reads the case as the case format describes")
