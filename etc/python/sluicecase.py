# SPDX-License-Identifier: Apache-2.0
"""Reading Sluice cases from Python (Debian's python3 with python3-vtk9 and numpy).

    import sys, os; sys.path.insert(0, os.path.join(os.environ["SLUICE_DIR"], "etc", "python"))
    import sluicecase
    for t, p in sluicecase.times("."):          # every time directory, in time order
        x, y = p["x"][:, 0], p["x"][:, 1]
        fluid = p["kind"] == 0

Each particles dict holds numpy arrays: x (n x 3), every point-data array by its name
("velocity", "density", "pressure", "mass", "kind", "id", "acceleration", ...), and "time".
"""
import os

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader


def read_particles(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    if data is None or data.GetPoints() is None:
        raise RuntimeError(f"cannot read {path}")
    out = {"x": vtk_to_numpy(data.GetPoints().GetData()).copy()}
    pd = data.GetPointData()
    for i in range(pd.GetNumberOfArrays()):
        out[pd.GetArrayName(i)] = vtk_to_numpy(pd.GetArray(i)).copy()
    fd = data.GetFieldData()
    for i in range(fd.GetNumberOfArrays()):
        numbers = fd.GetArray(i)  # None for a string array (SluiceVersion)
        out[fd.GetArrayName(i)] = (numbers.GetTuple1(0) if numbers is not None
                                   else fd.GetAbstractArray(i).GetValue(0))
    out["time"] = out.get("TimeValue", 0.0)
    return out


def time_directories(case):
    """(time, name) of every time directory holding particles.vtp, in time order."""
    found = []
    for name in os.listdir(case):
        try:
            t = float(name)
        except ValueError:
            continue
        if os.path.isfile(os.path.join(case, name, "particles.vtp")):
            found.append((t, name))
    return sorted(found)


def pvd_files(path):
    """The particle files a .pvd lists (its part 0 at each time), in its order."""
    import xml.etree.ElementTree as ElementTree
    root = ElementTree.parse(path).getroot()
    return [d.get("file") for d in root.iter("DataSet") if d.get("part", "0") == "0"]


def times(case, start=-np.inf, end=np.inf):
    """Yields (time, particles) for every time directory with start <= time <= end."""
    for t, name in time_directories(case):
        if start - 1e-12 <= t <= end + 1e-12:
            yield t, read_particles(os.path.join(case, name, "particles.vtp"))


def refdata(name):
    """Reads a CSV of the repository's refdata/ (or $SLUICE_REFDATA): the '#' lines skipped,
    then a header row; returns {column: numpy array}, missing values as NaN."""
    here = os.path.dirname(os.path.abspath(__file__))
    candidates = [os.environ.get("SLUICE_REFDATA", ""), os.path.join(here, "..", "..", "refdata")]
    for d in candidates:
        path = os.path.join(d, name)
        if d and os.path.isfile(path):
            with open(path) as f:
                lines = [l.strip() for l in f if l.strip() and not l.startswith("#")]
            header = lines[0].split(",")
            rows = [[float(v) if v else np.nan for v in l.split(",")] for l in lines[1:]]
            rows = [r + [np.nan] * (len(header) - len(r)) for r in rows]
            table = np.array(rows)
            return {h: table[:, i] for i, h in enumerate(header)}
    raise FileNotFoundError(f"reference data {name} not found in {candidates}")


def _segments(case, name, quantity):
    """The <quantity>.dat files of postProcessing/<name>/<startTime>/ that exist, in start-time
    order (a restarted run writes one segment per start). Raises FileNotFoundError when there is
    none."""
    root = os.path.join(case, "postProcessing", name)
    starts = []
    if os.path.isdir(root):
        for d in os.listdir(root):
            try:
                starts.append((float(d), d))
            except ValueError:
                continue
    files = [os.path.join(root, d, quantity + ".dat") for _, d in sorted(starts)]
    files = [f for f in files if os.path.isfile(f)]
    if not files:
        raise FileNotFoundError(f"no {root}/<time>/{quantity}.dat (run the solver first)")
    return files


def function_object(case, name, quantity):
    """The rows of a function object's <quantity>.dat over every segment
    postProcessing/<name>/<startTime>/ (a restarted run writes one per start), in time order:
    a numpy array, time in column 0. Raises FileNotFoundError when there is none."""
    rows = np.vstack([np.loadtxt(f, comments="#", ndmin=2)
                      for f in _segments(case, name, quantity)])
    return rows[np.argsort(rows[:, 0], kind="stable")]


def function_object_header(case, name, quantity):
    """The '#' lines at the top of a function object's <quantity>.dat, without the '# ', from
    its first segment postProcessing/<name>/<startTime>/ (each segment starts with the same
    header): what the object measures (e.g. "Probe 0 (0.2 0.05 0)"), then "Time" and the
    column names. Raises FileNotFoundError when there is none."""
    header = []
    with open(_segments(case, name, quantity)[0]) as f:
        for line in f:
            if not line.startswith("#"):
                break
            header.append(line[1:].strip())
    return header
