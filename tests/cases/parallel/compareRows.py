# SPDX-License-Identifier: Apache-2.0
# compareRows.py A B TOLERANCE: two runs' postProcessing/ directories hold the same .dat files
# with the same rows: the same times, every value within TOLERANCE times the largest magnitude
# of its column (nan where the other has nan). Prints one line per file; exit 1 on a difference.
import pathlib
import sys

import numpy as np

a, b, tolerance = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2]), float(sys.argv[3])
files = sorted(p.relative_to(a) for p in a.rglob("*.dat"))
if not files or files != sorted(p.relative_to(b) for p in b.rglob("*.dat")):
    sys.exit(f"compareRows.py: other files: {files}")
failed = False
for name in files:
    x, y = np.loadtxt(a / name, ndmin=2), np.loadtxt(b / name, ndmin=2)
    if x.shape != y.shape or (x[:, 0] != y[:, 0]).any():
        print(f"{name}: other rows ({x.shape} and {y.shape})")
        failed = True
        continue
    scale = np.nanmax(np.abs(x), axis=0)
    scale[scale == 0] = 1.0
    same_nan = (np.isnan(x) == np.isnan(y)).all()
    difference = np.nanmax(np.abs(x - y) / scale) if x.size else 0.0
    failed |= not (same_nan and difference <= tolerance)
    print(f"{name}: {x.shape[0]} rows, largest difference {difference:.2g} of the column's size"
          + ("" if same_nan else ", nan in other places"))
sys.exit(1 if failed else 0)
