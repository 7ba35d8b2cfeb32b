#!/usr/bin/env bash
# Runs the damBreak2D tutorial's Allrun on a copy (to t = 0.01 s), then opens its
# 0/particles.vtp and .pvd in ParaView (etc/paraview/pvpython under Xvfb) and checks the point
# count against the lattice counts of system/particleDict, the contract's array names, and that
# the .pvd lists exactly the time directories written.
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
