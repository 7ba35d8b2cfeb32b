# SPDX-License-Identifier: Apache-2.0
# This case in ParaView (velocity, walls grey, the whole tank; etc/paraview/viewCase.py):
#   paraview --script=view.py        or a PNG:   $SLUICE_DIR/etc/paraview/pvpython view.py --screenshot view.png
import os
import sys

sys.path.insert(0, os.path.join(os.environ.get("SLUICE_DIR", ""), "etc", "paraview"))
import viewCase  # noqa: E402  No module named 'viewCase': source Sluice's etc/bashrc (SLUICE_DIR)
viewCase.run_tutorial(globals())
