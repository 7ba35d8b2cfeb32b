#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# A splash must not end a run (doc/case-format.md, "Particles that leave the allowed region"):
# tests/cases/outflow/jet throws a 4 x 4 block of water out of an open-top tank at 4 m/s. With
# WCSPH and with IISPH the run finishes (exit 0) and every particle of the block is removed
# once it passes the allowed region's top: the log says so, postProcessing/removedParticles/
# lists each (its row beyond the region), the summary's mass + removedMass stays the start's
# mass, and the last time directory holds the fluid less the block. A restart from t = 0.04,
# before the first removal, keeps the start's region (recorded in the time directory's field
# data; the restart's own particles would give a higher top) and removes the same particles at
# the same times as the run from 0, row for row.
set -uo pipefail
here="$(cd "$(dirname "$(readlink -f "$0")")" && pwd)"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAILED: $1"; fail=1; fi; }

rows() { grep -v '^#' "$1" 2>/dev/null; }

# The checks of one finished run of case $1: the block's 16 particles removed, mass balanced.
balance() {
    /usr/bin/python3 - "$1" <<'PY'
import os, sys
sys.path.insert(0, os.path.join(os.environ["SLUICE_DIR"], "etc", "python"))
import sluicecase
case = sys.argv[1]
s = sluicecase.function_object(case, "run", "summary")
mass, removed, count = s[:, 2], s[:, 6], s[:, 5]
removedRows = sluicecase.function_object(case, "removedParticles", "removedParticles")
last = sluicecase.read_particles(os.path.join(case, "0.12", "particles.vtp"))
fluid = int((last["kind"] == 0).sum())
top = float(open(os.path.join(case, "postProcessing/removedParticles",
                             sorted(os.listdir(os.path.join(case, "postProcessing/removedParticles")))[0],
                             "removedParticles.dat")).readline().split(" to (")[1].split(",")[1].split(")")[0])
drift = abs(mass[-1] + removed[-1] - mass[0]) / mass[0]
ok = (len(removedRows) == 16 and removed[-1] == removedRows[:, 6].sum() and drift < 1e-12
      and fluid == count[0] - 16 and (removedRows[:, 3] > top).all())
print(f"{len(removedRows)} removed, {fluid} of {int(count[0])} fluid left, mass + removedMass "
      f"differs from the start's by {drift:.1e}, removed above y = {top}: {(removedRows[:, 3] > top).all()}")
sys.exit(0 if ok else 1)
PY
}

for solver in wcsph iisph; do
    c="$work/$solver"
    cp -r "$here/jet" "$c"
    sed -i "s/^solver: wcsph/solver: $solver/" "$c/system/sphDict"
    (cd "$c" && particleGen > log.particleGen 2>&1)
    (cd "$c" && "${solver}Solver" > log.run 2>&1)
    status=$?
    check "$solver: the run with a splash finishes" '[ "$status" -eq 0 ] && [ -d "$c/0.12" ]'
    check "$solver: the log says what was removed" 'grep -q "fluid particles left the allowed region and were removed (id " "$c/log.run" && grep -q "^Removed 16 fluid particles since t = 0 for leaving the allowed region" "$c/log.run"'
    if out=$(balance "$c"); then echo "ok: $solver: $out"; else echo "FAILED: $solver: $out"; fail=1; fi

    # The restart from 0.04.
    r="$work/$solver-restart"
    mkdir "$r"
    cp -r "$c/constant" "$c/system" "$c/0" "$c/0.02" "$c/0.04" "$r/"
    mkdir -p "$r/postProcessing" && cp -r "$c/postProcessing/run" "$r/postProcessing/"
    sed -i "s/^  endTime: 0.12/  endTime: 0.12\n  startFrom: latestTime/" "$r/system/sphDict"
    (cd "$r" && "${solver}Solver" > log.run 2>&1)
    status=$?
    check "$solver: the restart from 0.04 keeps the start's region" '[ "$status" -eq 0 ] && grep -q "allowed region .* (as recorded in the start file)" "$r/log.run" && [ "$(grep -o "allowed region ([^)]*) to ([^)]*)" "$r/log.run")" = "$(grep -o "allowed region ([^)]*) to ([^)]*)" "$c/log.run")" ]'
    check "$solver: ... and removes the same particles at the same times" 'rows "$c/postProcessing/removedParticles/0/removedParticles.dat" > "$work/a" && rows "$r/postProcessing/removedParticles/0.04/removedParticles.dat" > "$work/b" && [ -s "$work/a" ] && cmp -s "$work/a" "$work/b"'
done
[ $fail -eq 0 ] && echo "all passed"
exit $fail
