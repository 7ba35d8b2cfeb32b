# SPDX-License-Identifier: Apache-2.0
"""Sets the Taylor-Green vortex of t = 0 on the particles particleGen wrote to 0/particles.vtp:
u = -U cos(kx) sin(ky), v = U sin(kx) cos(ky), p = -rho0 U^2 (cos 2kx + cos 2ky) / 4 (refdata/
analytic.py, taylor_green_fields), the density of that pressure by the Tait equation (gamma 7,
c0 of constant/fluidProperties) and the mass density x dx^2, so that each particle's volume stays
its lattice cell. U = 1 m/s, L = 1 m."""
import os
import sys

sluice = os.environ.get("SLUICE_DIR", "../../..")
sys.path.insert(0, os.path.join(sluice, "refdata"))
import numpy as np
import analytic
import yaml
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

with open("constant/fluidProperties") as f:
    props = yaml.safe_load(f)
rho0, nu, c0 = (float(props[key]) for key in ("density", "kinematicViscosity", "soundSpeed"))
with open("system/particleDict") as f:
    dx = float(yaml.safe_load(f)["particleSpacing"])
reader = vtkXMLPolyDataReader()
reader.SetFileName("0/particles.vtp")
reader.Update()
data = reader.GetOutput()
x = vtk_to_numpy(data.GetPoints().GetData())
u, v, p = analytic.taylor_green_fields(x[:, 0], x[:, 1], 0.0, U=1.0, nu=nu, L=1.0, rho=rho0)
rho = analytic.tait_density(p, rho0, c0, 7.0)
point = data.GetPointData()
for name, values in (("velocity", np.column_stack([u, v, np.zeros_like(u)])), ("pressure", p),
                     ("density", rho), ("mass", rho * dx * dx)):
    array = numpy_to_vtk(np.ascontiguousarray(values, dtype=np.float64), deep=True)
    array.SetName(name)
    point.RemoveArray(name)
    point.AddArray(array)
writer = vtkXMLPolyDataWriter()
writer.SetFileName("0/particles.vtp.tmp")
writer.SetInputData(data)
if not writer.Write():
    sys.exit("setTaylorGreen.py: cannot write 0/particles.vtp.tmp")
os.replace("0/particles.vtp.tmp", "0/particles.vtp")
print(f"set the Taylor-Green vortex on {len(u)} particles of 0/particles.vtp "
      f"(max |v| = {np.max(np.hypot(u, v)):.4f} m/s, p in [{p.min():.3f}, {p.max():.3f}] Pa)")
