#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# What a run must not keep silent: an IISPH pressure solve or an implicit viscous solve that
# stops at its iteration limit unconverged, and a WCSPH Mach number above 0.1, are warnings in
# the log (the first three of each kind, with the time) and counted in the end summary
# ("Warning: <kind> in N of the M steps"). Each is provoked on the small base case of the
# broken-input corpus. And a run from 0 beside an earlier run's results is refused.
set -uo pipefail
here="$(cd "$(dirname "$(readlink -f "$0")")" && pwd)"
base="$here/../brokenInputs/base"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAILED: $1"; fail=1; fi; }

# run NAME SOLVER SOUNDSPEED SPHDICT-LINES: the log of the run in $log
run() {
    local c="$work/$1"
    cp -r "$base" "$c"
    sed -i "s/soundSpeed: auto/soundSpeed: $3/" "$c/constant/fluidProperties"
    sed -i "s/^solver: wcsph/solver: $2/; s/endTime: 0.1/endTime: 0.02/" "$c/system/sphDict"
    printf '%s\n' "$4" >> "$c/system/sphDict"
    (cd "$c" && particleGen > /dev/null 2>&1)
    log=$( (cd "$c" && "${2}Solver" 2>&1) )
    status=$?
}

# 1. A sound speed of 2 m/s for a 0.2 m column: the front reaches sqrt(2 g H) = 2 m/s.
run mach wcsph 2 ""
check "Mach above 0.1 is a warning with its numbers" '[ "$status" -eq 0 ] && [[ "$log" == *"Warning: t = "*" s: max|v| "*" m/s is Mach "*" of soundSpeed 2 m/s"* ]]'
check "... printed three times, then counted" '[ "$(grep -c "is Mach" <<<"$log")" -eq 3 ] && [[ "$log" == *"(further '"'"'Mach number above 0.1'"'"' warnings are counted in the summary)"* ]]'
check "... and in the end summary" '[[ "$log" =~ Warning:\ Mach\ number\ above\ 0.1\ in\ [0-9]+\ of\ the\ [0-9]+\ steps ]]'

# 2. IISPH with at most 2 Jacobi sweeps towards an error of 1e-9.
run pressure iisph 20 "pressureSolver: {minIterations: 1, maxIterations: 2, maxDensityError: 1.0e-9}"
check "an unconverged pressure solve is a warning" '[ "$status" -eq 0 ] && [[ "$log" == *"the pressure solve stopped after 2 iterations (pressureSolver.maxIterations) at density error"* ]]'
check "... counted in the end summary" '[[ "$log" =~ Warning:\ pressure\ solve\ not\ converged\ in\ [0-9]+\ of\ the\ [0-9]+\ steps ]]'

# 3. Implicit viscosity with one Krylov iteration towards 1e-14.
run viscous wcsph 20 "viscosity: {model: morris, solution: implicit, implicit: {tolerance: 1.0e-14, maxIterations: 1}}"
check "an unconverged implicit viscous solve is a warning" '[ "$status" -eq 0 ] && [[ "$log" == *"the implicit viscous solve stopped after 1 iterations (viscosity.implicit.maxIterations) at relative residual"* ]]'
check "... counted in the end summary" '[[ "$log" =~ Warning:\ viscous\ solve\ not\ converged\ in\ [0-9]+\ of\ the\ [0-9]+\ steps ]]'

# 3b. Issue 18, item 7: a probe whose point lies outside every particle (a typo: y = 5 m over
#     a 0.2 m column) is a warning at its first row naming the columns, and a wall sensor's normal
#     that is not a unit vector is a warning; the probe inside the water gives no warning.
run probes wcsph 20 "functions:
  sensors: {type: probes, fields: [pressure], points: [[0.05, 0.05], [0.05, 5]]}
  wall: {type: wallPressure, points: [[0.0, 0.05]], normal: [2, 0]}"
check "a probe outside the particles is a warning naming its columns" '[ "$status" -eq 0 ] && [ "$(grep -c "function object '"'"'sensors'"'"' has no value at t = 0 s in columns (pressure: 1): no fluid is near their points" <<<"$log")" -eq 1 ]'
check "a sensor normal that is not a unit vector is a warning" '[[ "$log" == *"key '"'"'functions.wall.normal'"'"': [2, 0] is not a unit vector (length 2); the sensor uses its direction"* ]]'

# 4. None of them where nothing is wrong.
run quiet wcsph 20 ""
check "a sound case has no such warning" '[ "$status" -eq 0 ] && ! grep -q "Warning:" <<<"$log"'

# 5. Issue 19, item 6: a second run from 0 in the same case, its earlier results still there,
#    is refused (exit 1, one message naming system/sphDict and the key) and changes nothing;
#    startFrom: latestTime continues the earlier run instead.
c="$work/quiet"
before=$(cd "$c" && ls -d [0-9]* | tr '\n' ' ')
pvd=$(md5sum < "$c/quiet.pvd")
again=$( (cd "$c" && wcsphSolver 2>&1) )
status=$?
check "a run from 0 beside an earlier run's time directories is refused" '[ "$status" -eq 1 ] && [[ "$again" == *"Error: ./system/sphDict:"*"key '"'"'time.startFrom'"'"': the case holds "*" time directories after the start time 0 s"*"continue that run with startFrom: latestTime"* ]]'
check "... and leaves the case as it was" '[ "$(cd "$c" && ls -d [0-9]* | tr "\n" " ")" = "$before" ] && [ "$(md5sum < "$c/quiet.pvd")" = "$pvd" ]'
sed -i "s/endTime: 0.02/endTime: 0.03\n  startFrom: latestTime/" "$c/system/sphDict"
(cd "$c" && wcsphSolver > /dev/null 2>&1)
status=$?
check "... where startFrom: latestTime continues it" '[ "$status" -eq 0 ] && [ -d "$c/0.03" ]'

[ "$fail" -eq 0 ] && echo "1 passed, 0 failed" || echo "0 passed, 1 failed"
exit "$fail"
