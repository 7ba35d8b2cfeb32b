#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# postProcess and listTimes on saved times (issue 18, item 3). The dam break of each solver runs
# to 0.016 s, writing every 0.004 s, with one function object of each type evaluated at the
# same times; its postProcessing/ is put aside and `postProcess -func <name>` evaluates each
# object again on the five time directories: the rows must be the run's rows exactly (the same
# times, the same values: the solver is set up on each time's state as a restart from it is,
# and a restart is bitwise). -time 0.008:0.012 writes two rows into postProcessing/<name>/0.008/,
# -latestTime one at 0.016; an unknown -func names the ones there are, a malformed -time says
# what is expected, both exit 1. The function objects change nothing of the run (the same
# particles without them, bit for bit). listTimes prints the times after 0, -rm removes the selected
# ones and rewrites the .pvd, and a run from latestTime then continues from what is left.
set -uo pipefail
src="${SLUICE_DIR:?}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
passed=0
check() { if eval "$2"; then echo "ok: $1"; passed=$((passed + 1)); else echo "FAILED: $1"; fail=1; fi; }

functions='functions:
  run: {type: summary, writeInterval: 0.004}
  sensors: {type: probes, points: [[0.05, 0.01], [0.3, 0.01]], writeInterval: 0.004}
  front: {type: surgeFront, writeInterval: 0.004}
  column: {type: freeSurfaceGauge, points: [[0.0028575, 0]], writeInterval: 0.004}
  wall: {type: wallPressure, points: [[0.0, 0.01]], normal: [1, 0], writeInterval: 0.004}
  floor: {type: forces, region: tank, writeInterval: 0.004}'
objects="run/summary sensors/pressure sensors/velocity front/front column/elevation wall/pressure"

rows() { grep -hv '^#' "$@"; }

for solver in wcsph iisph; do
    c="$work/$solver"
    cp -r "$src/tutorials/$solver/damBreak2D" "$c"
    (cd "$c" && ./Allclean > /dev/null && particleGen > /dev/null)
    sed -i "s/^  endTime: .*/  endTime: 0.016/; s/^  writeInterval: .*/  writeInterval: 0.004/" "$c/system/sphDict"
    sed -i '/^functions:/,$d' "$c/system/sphDict"
    printf '%s\n' "$functions" >> "$c/system/sphDict"
    (cd "$c" && "${solver}Solver" > log.run 2>&1)
    check "$solver runs" '[ $? -eq 0 ]'
    mv "$c/postProcessing" "$c/runTime"
    for f in $objects; do
        name=${f%/*} q=${f#*/}
        (cd "$c" && postProcess -func "$name" > "log.$name" 2>&1)
        check "$solver $f: postProcess gives the run's $(rows "$c/runTime/$name/0/$q.dat" | wc -l) rows exactly" 'diff <(rows "$c/runTime/$name/0/$q.dat") <(rows "$c/postProcessing/$name/0/$q.dat") > "$work/diff" && [ "$(rows "$c/postProcessing/$name/0/$q.dat" | wc -l)" -eq 5 ]'
        [ "$fail" -eq 0 ] || head -n 6 "$work/diff"
        check "$solver $f: the same header" 'diff <(grep "^#" "$c/runTime/$name/0/$q.dat") <(grep "^#" "$c/postProcessing/$name/0/$q.dat") > /dev/null'
    done
    (cd "$c" && postProcess -func floor > log.floor 2>&1)
    check "$solver floor/force: total and pressure within 0.5 % of the run's total, t = 0 exactly" 'paste -d " " <(rows "$c/runTime/floor/0/force.dat") <(rows "$c/postProcessing/floor/0/force.dat") | awk "{ n++; F = sqrt(\$2 * \$2 + \$3 * \$3 + \$4 * \$4); for (k = 1; k <= 7; k++) { d = \$k - \$(k + 10); if (d < 0) d = -d; if (d > 0.005 * F || (n == 1 && d > 0)) bad = 1 } } END { exit bad || n != 5 }"'
    check "$solver floor/force at t = 0 is the water's weight within 1 % (rho g a 2a = 64.09 N/m)" 'rows "$c/postProcessing/floor/0/force.dat" | head -n 1 | awk "{ w = 1000 * 9.81 * 0.05715 * 0.1143; d = -\$3 - w; if (d < 0) d = -d; exit d > 0.01 * w }"'
    (cd "$c" && postProcess -func front -time 0.008:0.012 > log.range 2>&1)
    check "$solver -time 0.008:0.012: rows at 0.008 and 0.012 in front/0.008/" '[ "$(rows "$c/postProcessing/front/0.008/front.dat" | awk "{ print \$1 }" | tr "\n" " ")" = "0.008 0.012 " ] && diff <(rows "$c/postProcessing/front/0.008/front.dat") <(rows "$c/runTime/front/0/front.dat" | sed -n "3,4p") > /dev/null'
    (cd "$c" && postProcess -func front -latestTime > log.latest 2>&1)
    check "$solver -latestTime: the row at 0.016 in front/0.016/" '[ "$(rows "$c/postProcessing/front/0.016/front.dat")" = "$(rows "$c/runTime/front/0/front.dat" | tail -n 1)" ]'
done

# The start row's preparation (IISPH: the walls' pressure and no-slip velocity at the start)
# changes nothing of the run: without function objects it writes the same particles, bit for bit.
for solver in wcsph iisph; do
    c="$work/$solver-nofunctions"
    cp -r "$src/tutorials/$solver/damBreak2D" "$c"
    (cd "$c" && ./Allclean > /dev/null && particleGen > /dev/null)
    sed -i "s/^  endTime: .*/  endTime: 0.016/; s/^  writeInterval: .*/  writeInterval: 0.004/" "$c/system/sphDict"
    sed -i '/^functions:/,$d' "$c/system/sphDict"
    (cd "$c" && "${solver}Solver" > log.run 2>&1)
    check "$solver runs without function objects" '[ $? -eq 0 ]'
    check "$solver: the run with function objects writes the particles of the run without, bit for bit" 'cmp -s "$c/0.016/particles.vtp" "$work/$solver/0.016/particles.vtp"'
done

c="$work/wcsph"
err=$(cd "$c" && postProcess -func nothing 2>&1)
check "an unknown -func is an error naming the objects there are" '[ $? -eq 1 ] && [[ "$err" == *"-func nothing: no function object of that name; the case has: "*"front"* ]]'
err=$(cd "$c" && postProcess -func front -time 0.1:x 2>&1)
check "a malformed -time says what is expected" '[ $? -eq 1 ] && [[ "$err" == *"-time '"'"'0.1:x'"'"': cannot read '"'"'0.1:x'"'"'; expected times and ranges"* ]]'
err=$(cd "$c" && postProcess 2>&1)
check "postProcess without -func says it is required" '[ $? -eq 1 ] && [[ "$err" == *"-func <name> is required"* ]]'

check "listTimes prints the times after 0 and nothing else" '[ "$(cd "$c" && listTimes | tr "\n" " ")" = "0.004 0.008 0.012 0.016 " ]'
check "listTimes -time :0.008 -withZero" '[ "$(cd "$c" && listTimes -time :0.008 -withZero | tr "\n" " ")" = "0 0.004 0.008 " ]'
(cd "$c" && listTimes -time 0.01: -rm > /dev/null)
check "listTimes -time 0.01: -rm removes 0.012 and 0.016 and rewrites the .pvd" '[ ! -d "$c/0.012" ] && [ ! -d "$c/0.016" ] && [ -d "$c/0.008" ] && ! grep -q "0.012/" "$c"/*.pvd && grep -q "0.008/" "$c"/*.pvd'
sed -i "s/^  endTime: .*/  endTime: 0.016\n  startFrom: latestTime/" "$c/system/sphDict"
(cd "$c" && wcsphSolver > log.continue 2>&1)
check "the run continues from 0.008 and writes 0.012 and 0.016 again" '[ $? -eq 0 ] && grep -q "restarted from .*0.008" "$c/log.continue" && [ -d "$c/0.016" ]'

echo "$passed checks passed"
[ "$fail" -eq 0 ] && echo "1 passed, 0 failed" || echo "0 passed, 1 failed"
exit "$fail"
