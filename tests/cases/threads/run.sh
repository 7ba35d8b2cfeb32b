#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The number of OpenMP threads changes nothing: the dam break run on one thread and on two
# writes the same particles.vtp and function-object rows, byte for byte, for wcsphSolver (the
# default, with particle shifting, with ARKODE, with implicit viscosity) and iisphSolver (the
# default, with implicit viscosity, and the periodic Taylor-Green box's projection). Every other
# test runs on one thread (tests/CMakeLists.txt), so this is the test of the parallel loops'
# answers (ThreadSanitizer, etc/sanitize -thread, is the test of their races).
set -euo pipefail
src="${SLUICE_DIR:?}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(dirname "$(readlink -f "$0")")/../prepareCase.sh"

passed=0
check() { # check SOLVER NAME EXTRA-YAML (as prepareCase takes it)
    local solver=$1 name=$2 extra=$3 threads
    # About 260 steps of each solver: IISPH's steps are ten times WCSPH's.
    local half=0.004 end=0.008
    [ "$solver" = wcsph ] || { half=0.02; end=0.04; }
    for threads in 1 2; do
        local dir="$work/$solver-$name-$threads"
        prepareCase "$dir" "$end" "$half" "$extra"
        (cd "$dir" && OMP_NUM_THREADS=$threads ${solver}Solver > log 2>&1) ||
            { echo "FAILED $name: the run on $threads threads failed:"; tail -5 "$dir/log"; exit 1; }
        grep -q "^Threads : $threads " "$dir/log" ||
            { echo "FAILED $name: the log does not say $threads threads"; exit 1; }
    done
    local one="$work/$solver-$name-1" two="$work/$solver-$name-2" f files=0
    for f in $half/particles.vtp $end/particles.vtp $(cd "$one" && find postProcessing -name '*.dat'); do
        cmp -s "$one/$f" "$two/$f" || { echo "FAILED $solver $name: $f differs between 1 and 2 threads"; exit 1; }
        files=$((files + 1))
    done
    echo "ok   $solver $name: $files files identical on 1 and 2 threads ($(grep -c '^Time = ' "$one/log") steps)"
    passed=$((passed + 1))
}

check wcsph default ""
check wcsph shifting "particleShifting: {model: sun}"
check wcsph arkode "integrator: {type: arkode, arkode: {method: ARKODE_BOGACKI_SHAMPINE_4_2_3}}"
check wcsph implicitViscosity IMPLICIT
check iisph default ""
check iisph implicitViscosity IMPLICIT
tutorial=taylorGreen2D setFields=tutorials/wcsph/taylorGreen2D/setTaylorGreen.py \
    check iisph periodicProjection ""
echo "$passed passed, 0 failed"
