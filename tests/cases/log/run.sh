#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The solvers' log reads as an OpenFOAM log (issue 18, item 2): a foamLog-style extraction,
# with foamLog's own patterns (a "Time = " line opens a step; "deltaT = ", "Courant Number
# mean: <m> max: <M>", "ExecutionTime = <cpu> s  ClockTime = <wall> s" inside it), gives for
# both solvers one row per step that adds up: the deltaT column sums to endTime, the Time column
# is the running sum (to the 6 digits printed), the rows count the End line's steps, the Courant number is
# maxSpeed deltaT / h, the times never decrease; IISPH's blocks carry their pressure iterations.
# time.logInterval N shows every Nth step and the last, and the End line stays; 0 is refused.
set -uo pipefail
src="${SLUICE_DIR:?}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAILED: $1"; fail=1; fi; }

# extract LOG DIR: foamLog's way, one file per quantity, each row "time value".
extract() {
    mkdir -p "$2"
    awk -v dir="$2" '
        /^Time = / { t = $3; next }
        /^deltaT = / { print t, $3 > (dir "/deltaT"); print t, $6 > (dir "/limitedBy") }
        /^Courant Number mean:/ { print t, $4, $6 > (dir "/Courant") }
        /^particles = / { print t, $9 > (dir "/maxSpeed") }
        /^pressureIterations = / { print t, $3 > (dir "/pressureIterations") }
        /^ExecutionTime = / { print t, $3, $7 > (dir "/executionTime") }
    ' "$1"
    grep '^Time = ' "$1" | awk '{ print $3 }' > "$2/Time"
}

for solver in wcsph iisph; do
    c="$work/$solver"
    cp -r "$src/tests/cases/brokenInputs/base" "$c"
    sed -i "s/^solver: .*/solver: $solver/; s/^  endTime: .*/  endTime: 0.02/" "$c/system/sphDict"
    (cd "$c" && particleGen > log.particleGen 2>&1 && "${solver}Solver" > log.all 2>&1)
    check "$solver runs" '[ $? -eq 0 ]'
    extract "$c/log.all" "$c/logs"
    steps=$(sed -n 's/^End: \([0-9]*\) steps.*/\1/p' "$c/log.all")
    h=$(sed -n 's/.* h = \([0-9.e+-]*\) m.*/\1/p' "$c/log.all" | head -n 1)
    rows=$(wc -l < "$c/logs/Time")
    check "$solver: one Time row per step ($rows rows, End says $steps steps)" '[ -n "$steps" ] && [ "$rows" -eq "$steps" ] && [ "$(wc -l < "$c/logs/deltaT")" -eq "$steps" ] && [ "$(wc -l < "$c/logs/Courant")" -eq "$steps" ] && [ "$(wc -l < "$c/logs/executionTime")" -eq "$steps" ]'
    check "$solver: the deltaT column sums to endTime and Time is its running sum" 'awk "{ s += \$2; if (s - \$1 > 1e-5 * \$1 || \$1 - s > 1e-5 * \$1) bad = 1 } END { exit bad || s < 0.02 * (1 - 1e-5) || s > 0.02 * (1 + 1e-5) }" "$c/logs/deltaT"'
    check "$solver: Courant max = maxSpeed deltaT / h (h = $h m), mean <= max" 'paste "$c/logs/Courant" "$c/logs/deltaT" "$c/logs/maxSpeed" | awk -v h="$h" "{ c = \$5 * \$7 / h; if (\$3 > c * 1.01 + 1e-6 || \$3 < c * 0.99 - 1e-6 || \$2 > \$3) bad = 1 } END { exit bad }"'
    check "$solver: ExecutionTime and ClockTime never decrease" 'awk "{ if (\$2 < e || \$3 < w) bad = 1; e = \$2; w = \$3 } END { exit bad }" "$c/logs/executionTime"'
    check "$solver: each step names what limited it" '! awk "{ print \$2 }" "$c/logs/limitedBy" | grep -v -x -E "acoustic|force|viscous|velocity|maxDeltaT|writeTime"'
done
for solver in wcsph iisph; do
    c="$work/$solver"
    h=$(sed -n 's/.* h = \([0-9.e+-]*\) m.*/\1/p' "$c/log.all" | head -n 1)
    fields=$(/usr/bin/python3 -c "
import sys, vtk
r = vtk.vtkXMLPolyDataReader(); r.SetFileName(sys.argv[1]); r.Update()
o = r.GetOutput(); fd = o.GetFieldData(); pd = o.GetPointData()
names = fd.GetAbstractArray('regionNames'); region = pd.GetArray('region')
counts = [sum(1 for i in range(o.GetNumberOfPoints()) if region.GetValue(i) == k) for k in range(names.GetNumberOfValues())]
recorded = [int(fd.GetArray('region:' + names.GetValue(k)).GetValue(1)) for k in range(names.GetNumberOfValues())]
print(fd.GetArray('smoothingLength').GetValue(0), fd.GetAbstractArray('kernel').GetValue(0), counts == recorded and min(counts) > 0)
" "$c/0.02/particles.vtp" 2>&1)
    check "$solver: particles.vtp gives ParaView the smoothing length ($h m), the kernel and a region array ($fields)" '[ "$(awk -v h="$h" "{ d = \$1 - h; if (d < 0) d = -d; print (d <= 1e-6 * h) \" \" \$2 \" \" \$3 }" <<< "$fields")" = "1 wendlandC2 True" ]'
done
check "iisph: every block has its pressure iterations" '[ "$(wc -l < "$work/iisph/logs/pressureIterations")" -eq "$(wc -l < "$work/iisph/logs/Time")" ]'
check "wcsph: no pressure iterations" '[ ! -s "$work/wcsph/logs/pressureIterations" ]'

c="$work/thin"
cp -r "$work/wcsph" "$c"
rm -rf "$c"/0.0* "$c"/*.pvd "$c/logs"
sed -i 's/^  endTime: .*/  endTime: 0.02\n  logInterval: 10/' "$c/system/sphDict"
(cd "$c" && wcsphSolver > log.thin 2>&1)
check "logInterval 10 runs" '[ $? -eq 0 ]'
extract "$c/log.thin" "$c/logs"
steps=$(sed -n 's/^End: \([0-9]*\) steps.*/\1/p' "$c/log.thin")
check "logInterval 10: every 10th step and the last ($(wc -l < "$c/logs/Time") of $steps)" '[ "$(wc -l < "$c/logs/Time")" -eq $(( (steps + 9) / 10 )) ] && [ "$(tail -n 1 "$c/logs/Time")" = "0.02" ] && [ "$steps" = "$(sed -n "s/^End: \([0-9]*\) steps.*/\1/p" "$work/wcsph/log.all")" ]'
check "logInterval 10: the 10th step is the first shown, at the 10th time of the full log" '[ "$(head -n 1 "$c/logs/Time")" = "$(sed -n 10p "$work/wcsph/logs/Time")" ]'
sed -i 's/^  logInterval: .*/  logInterval: 0/' "$c/system/sphDict"
err=$(cd "$c" && wcsphSolver 2>&1 >/dev/null)
check "logInterval 0 is refused, naming the key" '[[ "$err" == *"logInterval"* ]] && [[ "$err" == *"expected"* ]]'

[ "$fail" -eq 0 ] && echo "1 passed, 0 failed" || echo "0 passed, 1 failed"
exit "$fail"
