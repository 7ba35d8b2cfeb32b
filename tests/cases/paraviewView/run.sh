#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Every tutorial opens in ParaView with a sensible view (issue 18, item 4): each tutorial with an
# Allrun has a view.py that runs etc/paraview/viewCase.py on its own directory. On copies:
# - damBreak2D run to t = 0.05 s: `etc/paraview/pvpython view.py --screenshot` (headless, the
#   last time) and view.py in the ParaView GUI itself (`paraview --script`, under Xvfb, where
#   ParaView 5.11 gives the script no __file__ and sys.argv ['']), each frame checked: not blank
#   (at least 2 % of the pixels drawn, in at least 20 colours), the fluid coloured (not only grey),
#   nothing cut off at the edges (the whole tank in view) and the tank filling the frame;
# - slosh3DCylinder after particleGen alone (its 0/ time; 3D, z up, a placed surface): the same
#   headless frame, the same checks;
# - view.py without SLUICE_DIR exits 1, its traceback saying to source etc/bashrc;
# - no X server of these runs is left running (after a failed connection xvfb-run was seen to
#   leave its Xvfb running, holding the test's output open; the test takes the xvfb resource
#   lock, so any new Xvfb is its own).
set -uo pipefail
src="${SLUICE_DIR:?}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
xvfbs() { ps -C Xvfb -o pid=,stat= | awk '$2 !~ /Z/ {print $1}' | sort; }
xvfbsBefore=$(xvfbs)
passed=0
failed=0
check() {
    if eval "$2"; then echo "ok: $1"; passed=$((passed + 1))
    else echo "FAILED: $1"; failed=$((failed + 1)); fail=1; fi
}

# A frame is a view of the case: drawn (not the white background) on at least 2 % of its pixels
# in at least 20 colours; at least 0.5 % of them coloured (saturated: the fluid, not the grey walls
# and text); no pixel drawn within 2 pixels of an edge (nothing cut off); and the drawn area at
# least 60 % of the width or of the height (the camera is on the tank, not on a corner of it).
cat > "$work/frame.py" <<'PY'
import sys
import matplotlib.image
import numpy as np
image = matplotlib.image.imread(sys.argv[1])[:, :, :3]
drawn = np.any(image < 0.95, axis=2)
colours = len(np.unique((image[drawn] * 255).astype(int), axis=0))
coloured = (image.max(axis=2) - image.min(axis=2) > 0.2).mean()
edge = drawn[:2].any() or drawn[-2:].any() or drawn[:, :2].any() or drawn[:, -2:].any()
rows, cols = np.nonzero(drawn)
span = max((cols.max() - cols.min() + 1) / image.shape[1], (rows.max() - rows.min() + 1) / image.shape[0]) if drawn.any() else 0
print(f"  {sys.argv[1].rsplit('/', 1)[-1]} {image.shape[1]}x{image.shape[0]}: {100 * drawn.mean():.1f} % drawn, "
      f"{colours} colours, {100 * coloured:.1f} % coloured, drawn at an edge: {'yes' if edge else 'no'}, "
      f"spans {100 * span:.0f} %")
sys.exit(0 if drawn.mean() >= 0.02 and colours >= 20 and coloured >= 0.005 and not edge and span >= 0.6 else 1)
PY
frame() { /usr/bin/python3 "$work/frame.py" "$1"; }

# Every tutorial has its view.py.
missing=""
count=0
for allrun in "$src"/tutorials/*/*/Allrun; do
    t=$(dirname "$allrun")
    count=$((count + 1))
    grep -q "viewCase.run_tutorial(globals()" "$t/view.py" 2>/dev/null && grep -q "paraview --script=view.py" "$t/view.py" || missing="$missing ${t#"$src"/}"
done
check "each of the $count tutorials has a view.py that runs viewCase.py" '[ -z "$missing" ] && [ "$count" -ge 18 ]'
[ -z "$missing" ] || echo "  without one:$missing"

# damBreak2D to t = 0.05 s.
c="$work/damBreak2D"
cp -r "$src/tutorials/wcsph/damBreak2D" "$c"
(cd "$c" && ./Allclean > /dev/null)
sed -i 's/^  endTime: .*/  endTime: 0.05/' "$c/system/sphDict"
(cd "$c" && particleGen > log.particleGen 2>&1 && wcsphSolver > log.solver 2>&1)
check "damBreak2D runs to 0.05 s" '[ $? -eq 0 ] && [ -d "$c/0.05" ]'

out=$(cd "$c" && timeout 300 "$src/etc/paraview/pvpython" view.py --screenshot view.png 2> "$work/err")
status=$?
echo "$out" | sed 's/^/  /'
check "damBreak2D: pvpython view.py --screenshot exits 0 and writes the PNG" '[ "$status" -eq 0 ] && [ -s "$c/view.png" ]'
[ "$status" -eq 0 ] || grep -vE '^ *[0-9]+ +0x' "$work/err" | tail -n 25
check "damBreak2D: the view is at the last time, 0.05 s, over all 11 times" '[[ "$out" == *"11 written time(s) from 0 to 0.05 s, shown at 0.05 s"* ]]'
check "damBreak2D: the frame is a view of the case" 'frame "$c/view.png"'

# The same view.py in the ParaView GUI: paraview --script runs gui.py, put beside view.py, which
# executes view.py as ParaView runs a --script (its text in __main__: no __file__, sys.argv
# ['']), saves the active view and exits. ParaView starts in another folder: view.py must find
# the case from the --script path. A private HOME keeps the welcome dialog (modal: the script
# would wait on it) off, and ParaView's settings out of the user's.
modules="$src/build/paraview-python/usr/lib/python3/dist-packages"
[ -d "$modules/paraview" ] || modules="$src/lib/paraview-python/usr/lib/python3/dist-packages"
if command -v paraview > /dev/null && command -v xvfb-run > /dev/null && [ -d "$modules/paraview" ]; then
    mkdir -p "$work/home/.config/ParaView"
    printf '[General]\nGeneralSettings.ShowWelcomeDialog=false\n' > "$work/home/.config/ParaView/ParaView5.11.0.ini"
    cat > "$c/gui.py" <<PY
import os, sys
log = open("$work/gui.log", "w")
sys.stdout = sys.stderr = log
try:
    print("in the GUI: sys.argv", getattr(sys, "argv", None), "__file__" in globals())
    exec(compile(open("$c/view.py").read(), "view.py", "exec"), {"__name__": __name__})
    from paraview.simple import GetActiveView, SaveScreenshot
    SaveScreenshot("$work/gui.png", GetActiveView())
except BaseException:
    import traceback
    traceback.print_exc()
log.close()
os._exit(0)
PY
    (cd "$work" && HOME="$work/home" PYTHONPATH="$modules" timeout 120 xvfb-run -a -n "$((100 + RANDOM % 800))" \
        -s "-screen 0 1280x1024x24 -noreset" paraview --script="$c/gui.py" > "$work/gui.out" 2>&1)
    sed 's/^/  /' "$work/gui.log" 2> /dev/null
    check "damBreak2D in the GUI: paraview --script runs view.py at the last time" 'grep -q "shown at 0.05 s" "$work/gui.log" && ! grep -q Traceback "$work/gui.log" && [ -s "$work/gui.png" ]'
    check "damBreak2D in the GUI: the frame, at the size of the window, is a view of the case" 'frame "$work/gui.png"'
else
    echo "  (no ParaView GUI, xvfb-run or ParaView's Python modules: the GUI is not tried)"
fi

# slosh3DCylinder, particleGen only: its 0/ time.
s="$work/slosh3DCylinder"
cp -r "$src/tutorials/wcsph/slosh3DCylinder" "$s"
(cd "$s" && ./Allclean > /dev/null && particleGen > log.particleGen 2>&1)
out=$(cd "$s" && timeout 300 "$src/etc/paraview/pvpython" view.py --screenshot view.png 2> "$work/err")
status=$?
echo "$out" | sed 's/^/  /'
check "slosh3DCylinder (0/ only): view.py --screenshot exits 0 and writes the PNG" '[ "$status" -eq 0 ] && [ -s "$s/view.png" ]'
[ "$status" -eq 0 ] || grep -vE '^ *[0-9]+ +0x' "$work/err" | tail -n 25
check "slosh3DCylinder: the frame is a view of the case" 'frame "$s/view.png"'

# Without SLUICE_DIR.
err=$(cd "$c" && env -u SLUICE_DIR /usr/bin/python3 view.py --screenshot none.png 2>&1)
status=$?
check "view.py without SLUICE_DIR exits 1 and says to source etc/bashrc" '[ "$status" -eq 1 ] && [[ "$err" == *"No module named '"'"'viewCase'"'"'"* ]] && [[ "$err" == *"source Sluice'"'"'s etc/bashrc"* ]] && [ ! -e "$c/none.png" ]'

# The servers of these runs are gone (xvfb-run stops its own; allow them 5 s to exit).
for _ in $(seq 50); do
    left=$(comm -13 <(echo "$xvfbsBefore") <(xvfbs) | tr '\n' ' ')
    [ -z "${left// /}" ] && break
    sleep 0.1
done
check "no X server of these runs is left running" '[ -z "${left// /}" ]'
[ -z "${left// /}" ] || { ps -o pid,args -p "$(echo $left | tr " " ,)" | sed 's/^/  /'; kill $left 2>/dev/null; }

echo "$passed passed, $failed failed"
exit "$fail"
