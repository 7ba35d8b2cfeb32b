#!/usr/bin/env bash
# Runs the damBreak2D tutorial's Allrun on a copy, then opens its 0/particles.vtp and .pvd in
# ParaView (etc/paraview/pvpython under Xvfb) and checks the point count against the lattice
# counts of system/particleDict and the contract's array names.
set -euo pipefail
src="${SLUICE_DIR:?}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$src/tutorials/wcsph/damBreak2D" "$work/"
case="$work/damBreak2D"
(cd "$case" && ./Allclean && ./Allrun)
test -f "$case/0/particles.vtp"
test -f "$case/damBreak2D.pvd"
"$src/etc/paraview/pvpython" "$(dirname "$(readlink -f "$0")")/checkInParaView.py" "$case"
