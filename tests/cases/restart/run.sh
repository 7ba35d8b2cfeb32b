#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Restart is bitwise: the dam break run 0 -> T in one go writes the same T/particles.vtp, byte
# for byte, as 0 -> T/2 followed by startFrom: latestTime -> T. Checked for the default
# (leapfrog, Adami walls) and for symplecticEuler with dynamic boundary particles, whose wall
# density is carried state, with wcsphSolver; for ARKODE, fixed and adaptive (whose carried
# state is the step its error control proposes next); for implicit viscosity (its warm start);
# and for iisphSolver, whose carried state is the last pressure (the warm start of the next
# pressure solve), with implicit viscosity too, and in the periodic Taylor-Green box, where that
# pressure is the warm start of the projection's GMRES (pressureSolver.freeSurface: false).
set -euo pipefail
src="${SLUICE_DIR:?}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

. "$(dirname "$(readlink -f "$0")")/../prepareCase.sh"
prepare() { prepareCase "$1" "$2" 0.004 "$3"; } # prepare DIR ENDTIME EXTRA-YAML

check() { # check SOLVER NAME EXTRA-YAML
    local solver=$1
    shift
    local app=${solver}Solver
    local once="$work/$1-once" split="$work/$1-split"
    prepare "$once" 0.016 "$2"
    (cd "$once" && $app > log.once 2>&1) || { echo "FAILED $1: the run failed:"; tail -5 "$once/log.once"; exit 1; }
    prepare "$split" 0.008 "$2"
    (cd "$split" && $app > log.first 2>&1)
    sed -i "s/^  endTime: .*/  endTime: 0.016\n  startFrom: latestTime/" "$split/system/sphDict"
    (cd "$split" && $app > log.second 2>&1)
    grep -q "restarted from" "$split/log.second" || { echo "FAILED $1: the second run did not restart"; exit 1; }
    for t in 0.012 0.016; do
        if cmp -s "$once/$t/particles.vtp" "$split/$t/particles.vtp"; then
            echo "ok   $solver $1: $t/particles.vtp identical after a restart at 0.008"
        else
            echo "FAILED $solver $1: $t/particles.vtp differs after a restart"
            exit 1
        fi
    done
    local steps
    steps=$(grep -c '^Time = ' "$once/log.once")
    echo "     ($steps steps in one go)"
}

check wcsph default ""
check wcsph symplecticDynamic "integrator: {type: symplecticEuler}
boundary: {type: dynamic}"
check wcsph arkodeFixed "integrator: {type: arkode, arkode: {method: ARKODE_BOGACKI_SHAMPINE_4_2_3}}"
check wcsph arkodeAdaptive "integrator: {type: arkode, arkode: {method: ARKODE_BOGACKI_SHAMPINE_4_2_3, adaptive: true, relativeTolerance: 1.0e-5}}"
check wcsph implicitViscosity IMPLICIT
check iisph iisph ""
check iisph iisphImplicitViscosity IMPLICIT
tutorial=taylorGreen2D setFields=tutorials/wcsph/taylorGreen2D/setTaylorGreen.py \
    check iisph iisphPeriodicProjection ""
echo "8 passed, 0 failed"
