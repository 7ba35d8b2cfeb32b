# SPDX-License-Identifier: Apache-2.0
# compare.py A B POSITION VELOCITY PRESSURE: the particles of two particle files (.vtp or a
# parallel run's .pvtp), matched by id, must agree: positions within POSITION [m], velocities
# within VELOCITY [m/s], pressures within PRESSURE times the largest pressure. Prints the
# differences; exit status 1 when one is over its bound or the ids differ.
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy


def read(name):
    reader = vtk.vtkXMLPPolyDataReader() if name.endswith(".pvtp") else vtk.vtkXMLPolyDataReader()
    reader.SetFileName(name)
    reader.Update()
    data = reader.GetOutput()
    if data.GetNumberOfPoints() == 0:
        sys.exit(f"compare.py: {name} holds no particles")
    ids = vtk_to_numpy(data.GetPointData().GetArray("id"))
    order = np.argsort(ids)
    fields = {"id": ids[order], "position": vtk_to_numpy(data.GetPoints().GetData())[order]}
    for name in ("velocity", "pressure"):
        fields[name] = vtk_to_numpy(data.GetPointData().GetArray(name))[order]
    return fields


a, b = read(sys.argv[1]), read(sys.argv[2])
if a["id"].shape != b["id"].shape or (a["id"] != b["id"]).any():
    sys.exit(f"compare.py: the files hold different particles ({a['id'].size}, {b['id'].size})")
bounds = {"position": float(sys.argv[3]), "velocity": float(sys.argv[4]),
          "pressure": float(sys.argv[5]) * np.abs(a["pressure"]).max()}
failed = False
text = []
for name, bound in bounds.items():
    difference = np.abs(a[name] - b[name]).max()
    text.append(f"{name} {difference:.2g}")
    failed |= not difference <= bound
print(", ".join(text) + f" ({a['id'].size} particles)")
sys.exit(1 if failed else 0)
