#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Runs the damBreak2D tutorial's Allrun on a copy (to t = 0.01 s), then opens its
# 0/particles.vtp and .pvd in ParaView (etc/paraview/pvpython under Xvfb) and checks the point
# count against the lattice counts of system/particleDict, the contract's array names, and that
# the .pvd lists exactly the time directories written; then renders a frame with
# etc/paraview/renderCase.py and checks it is not blank.
set -euo pipefail
src="${SLUICE_DIR:?}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$src/tutorials/wcsph/damBreak2D" "$work/"
case="$work/damBreak2D"
sed -i 's/^  endTime: .*/  endTime: 0.01/' "$case/system/sphDict"
(cd "$case" && ./Allclean && ./Allrun)
test -f "$case/0/particles.vtp"
test -f "$case/damBreak2D.pvd"
"$src/etc/paraview/pvpython" "$(dirname "$(readlink -f "$0")")/checkInParaView.py" "$case"

# etc/paraview/renderCase.py: one frame of the last time, which must not be blank: at least 2 %
# of its pixels drawn (not the white background) in at least 20 different colours.
"$src/etc/paraview/pvpython" "$src/etc/paraview/renderCase.py" "$case" --output "$work/frames"
/usr/bin/python3 - "$work/frames/velocity_0.01.png" <<'PY'
import sys
import matplotlib.image
import numpy as np
image = matplotlib.image.imread(sys.argv[1])[:, :, :3]
drawn = np.any(image < 0.95, axis=2)
colours = len(np.unique((image[drawn] * 255).astype(int), axis=0))
print(f"renderCase frame {image.shape[1]}x{image.shape[0]}: {100 * drawn.mean():.1f} % of the pixels drawn, {colours} colours")
if drawn.mean() < 0.02 or colours < 20:
    sys.exit("FAILED: the rendered frame is blank")
PY
