#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Parallel runs (issue 16): mpirun --oversubscribe -np 2, 3 and 4 wcsphSolver -parallel on the
# dam break (damBreak2D without its function objects, 0.01 s, 327 steps), on the 3D dam break
# of SPHERIC Test 2 (50 steps, 3 ranks, its sensors' rows too), on Couette flow with a moving
# plate and on the periodic Taylor-Green box with particle shifting (0.02 s) give the serial
# run's particles, matched by
# id, to round-off (bounds: 1e-13 m, 1e-11 m/s, 1e-10 of the largest pressure; measured when
# written: 1.7e-16 m, 4.9e-14 m/s, 1.8e-13 on the dam break); the same bits twice on 3 ranks;
# restarts that change the number of ranks (2 -> 3, 2 -> serial, serial -> 4) give the same
# answer; particles migrate between ranks; particles that leave the allowed region (the jet of
# tests/cases/outflow, both solvers) are removed as in the serial run, listed in the same rows;
# the function objects (surge front, column gauge,
# summary, probes, wall pressure, and forces, which each rank sums over its own walls) write the
# serial run's rows; a case with bad input fails once,
# from rank 0, with exit status 1; integrator arkode with fixed steps on 2 ranks and with
# adaptive steps across a restart from 2 to 3 gives the serial answer and steps, and an ARKODE
# stage that moves a particle beyond the ghosts' reach ends the run as a blow-up; implicit
# viscosity (SUNDIALS' MPI vector) on 2 and 3 ranks and across a restart from 2 to 3, with
# mirrored (GMRES) and dynamic (PCG) walls, gives the serial answer;
# SIGTERM to the ranks writes the state as a complete parallel time directory; ParaView opens
# the .pvd of a parallel run (Xvfb: the test takes the xvfb lock); reconstructCase merges the
# pieces into the serial particles.vtp.
solver=wcsph
bounds="1e-13 1e-11 1e-10"
. "$(dirname "$(readlink -f "$0")")/common.sh"

# prepare DIR TUTORIAL ENDTIME WRITEINTERVAL: the tutorial without its function objects.
prepare() {
    cp -r "$src/tutorials/wcsph/$2" "$1"
    (cd "$1" && ./Allclean >/dev/null && particleGen >/dev/null)
    if [ "$2" = taylorGreen2D ]; then
        (cd "$1" && /usr/bin/python3 "$src/tutorials/wcsph/taylorGreen2D/setTaylorGreen.py" >/dev/null)
    fi
    sed -i '/^functions:/,$d' "$1/system/sphDict"
    sed -i "s/^  endTime: .*/  endTime: $3/; s/^  writeInterval: .*/  writeInterval: $4/" "$1/system/sphDict"
}

# --- the dam break on 1, 2, 3, 4 ranks --------------------------------------------------------
prepare "$work/serial" damBreak2D 0.01 0.005
(cd "$work/serial" && wcsphSolver > log 2>&1) || fail "the serial dam break"
for n in 2 3 4; do
    cp -r "$work/serial" "$work/np$n" && rm -rf "$work/np$n"/0.0*
    mpi "$n" "$work/np$n" log || { tail -5 "$work/np$n/log"; fail "the dam break on $n ranks"; }
    [ -f "$work/np$n/0.01/particles_$((n - 1)).vtp" ] || fail "no piece $((n - 1)) in 0.01/"
    grep -q 'file="0.01/particles.pvtp"' "$work/np$n/np$n.pvd" || fail "the .pvd does not list 0.01/particles.pvtp"
    same "$work/serial/0.01/particles.vtp" "$work/np$n/0.01/particles.pvtp" "dam break, $n ranks against serial"
done
grep -q "nProcs  : 4" "$work/np4/log" || fail "the banner does not say nProcs 4"
migrated=$(grep -o 'migrated = [0-9]*' "$work/np4/log" | tail -1 | cut -d' ' -f3)
[ "${migrated:-0}" -gt 0 ] || fail "no particle changed rank on 4 ranks"
ok "particles changed rank on 4 ranks: $migrated"
[ "$(grep -c '^Time = ' "$work/np4/log")" = "$(grep -c '^Time = ' "$work/serial/log")" ] || fail "4 ranks took other steps than the serial run"

cp -r "$work/np3" "$work/np3again" && rm -rf "$work/np3again"/0.0*
mpi 3 "$work/np3again" log || fail "the second run on 3 ranks"
for piece in 0 1 2; do
    cmp -s "$work/np3/0.01/particles_$piece.vtp" "$work/np3again/0.01/particles_$piece.vtp" ||
        fail "3 ranks twice: piece $piece differs"
done
ok "3 ranks twice: the same bits in every piece"

# --- restarts that change the number of ranks -------------------------------------------------
restart() { # restart DIR: from its latest time to 0.01
    sed -i "s/^  endTime: .*/  endTime: 0.01\n  startFrom: latestTime/" "$1/system/sphDict"
}
cp -r "$work/serial" "$work/split" && rm -rf "$work/split"/0.0*
sed -i "s/^  endTime: .*/  endTime: 0.005/" "$work/split/system/sphDict"
mpi 2 "$work/split" log.first || fail "the first half on 2 ranks"
restart "$work/split"
cp -r "$work/split" "$work/splitSerial"
mpi 3 "$work/split" log.second || fail "the restart on 3 ranks"
grep -q "restarted from .*0.005/particles.pvtp" "$work/split/log.second" || fail "3 ranks did not restart from 0.005/particles.pvtp"
same "$work/serial/0.01/particles.vtp" "$work/split/0.01/particles.pvtp" "2 ranks to 0.005, then 3"
(cd "$work/splitSerial" && wcsphSolver > log.second 2>&1) || fail "the serial restart from 2 ranks' pieces"
same "$work/serial/0.01/particles.vtp" "$work/splitSerial/0.01/particles.vtp" "2 ranks to 0.005, then serial"
cp -r "$work/serial" "$work/fromSerial" && rm -rf "$work/fromSerial/0.01"
restart "$work/fromSerial"
mpi 4 "$work/fromSerial" log || fail "4 ranks from the serial 0.005/"
same "$work/serial/0.01/particles.vtp" "$work/fromSerial/0.01/particles.pvtp" "serial to 0.005, then 4 ranks"

# --- the 3D dam break (SPHERIC Test 2), 50 steps, with its wall pressure sensors and gauges ------
cp -r "$src/tutorials/wcsph/damBreak3DObstacle" "$work/d3Serial"
(cd "$work/d3Serial" && ./Allclean >/dev/null && particleGen >/dev/null)
sed -i "s/^  endTime: .*/  endTime: 0.0195/; s/^  writeInterval: .*/  writeInterval: 0.0195/" "$work/d3Serial/system/sphDict"
cp -r "$work/d3Serial" "$work/d3np3"
(cd "$work/d3Serial" && wcsphSolver > log 2>&1) || fail "the serial 3D dam break"
steps=$(grep -c '^Time = ' "$work/d3Serial/log")
mpi 3 "$work/d3np3" log || { tail -5 "$work/d3np3/log"; fail "the 3D dam break on 3 ranks"; }
same "$work/d3Serial/0.0195/particles.vtp" "$work/d3np3/0.0195/particles.pvtp" "3D dam break, $steps steps, 3 ranks against serial"
out=$(/usr/bin/python3 "$here/compareRows.py" "$work/d3Serial/postProcessing" "$work/d3np3/postProcessing" 1e-10) ||
    { echo "$out"; fail "the 3D dam break's sensors on 3 ranks"; }
ok "3D dam break's wall pressure sensors and gauges on 3 ranks: $(echo "$out" | tr '\n' ';')"

# --- a moving wall: Couette flow between a fixed and a moving plate, periodic along them ------
prepare "$work/couetteSerial" couette2D 0.02 0.01
cp -r "$work/couetteSerial" "$work/couette3"
(cd "$work/couetteSerial" && wcsphSolver > log 2>&1) || fail "the serial Couette flow"
mpi 3 "$work/couette3" log || { tail -5 "$work/couette3/log"; fail "the Couette flow on 3 ranks"; }
same "$work/couetteSerial/0.02/particles.vtp" "$work/couette3/0.02/particles.pvtp" "moving plate (couette2D), 3 ranks against serial"

# --- a splash: particles leaving the allowed region are removed on their ranks, listed by rank 0 -
for jet in wcsph iisph; do
    cp -r "$src/tests/cases/outflow/jet" "$work/jet-$jet"
    sed -i "s/^solver: wcsph/solver: $jet/" "$work/jet-$jet/system/sphDict"
    (cd "$work/jet-$jet" && particleGen > /dev/null 2>&1)
    cp -r "$work/jet-$jet" "$work/jet-$jet-2"
    (cd "$work/jet-$jet" && "${jet}Solver" > log 2>&1) || fail "the serial $jet jet"
    (cd "$work/jet-$jet-2" && timeout 300 mpirun --oversubscribe -np 2 "${jet}Solver" -parallel > log 2>&1) ||
        { tail -5 "$work/jet-$jet-2/log"; fail "the $jet jet on 2 ranks"; }
    grep -aq "^Removed 16 fluid particles since t = 0" "$work/jet-$jet-2/log" || fail "$jet jet on 2 ranks: not 16 removed"
    out=$(/usr/bin/python3 "$here/compareRows.py" "$work/jet-$jet/postProcessing" "$work/jet-$jet-2/postProcessing" 1e-10) ||
        { echo "$out"; fail "$jet jet on 2 ranks: other rows"; }
    same "$work/jet-$jet/0.12/particles.vtp" "$work/jet-$jet-2/0.12/particles.pvtp" \
        "$jet jet, 16 of its particles removed, 2 ranks against serial ($(echo "$out" | tr '\n' ';'))"
done

# --- reconstructCase: one serial particles.vtp of the pieces ----------------------------------
(cd "$work/np3" && reconstructCase > log.reconstruct 2>&1) || fail "reconstructCase"
for t in 0.005 0.01; do
    [ -f "$work/np3/$t/particles.vtp" ] || fail "reconstructCase wrote no $t/particles.vtp"
    out=$(/usr/bin/python3 "$here/compare.py" "$work/np3/$t/particles.pvtp" "$work/np3/$t/particles.vtp" 0 0 0) ||
        fail "reconstructCase: $t/particles.vtp is not its pieces: $out"
done
grep -q 'file="0.01/particles.vtp"' "$work/np3/np3.pvd" || fail "after reconstructCase the .pvd does not list 0.01/particles.vtp"
(cd "$work/np3" && reconstructCase -latestTime -rmPieces > /dev/null 2>&1) || fail "reconstructCase -rmPieces"
[ ! -e "$work/np3/0.01/particles.pvtp" ] && [ ! -e "$work/np3/0.01/particles_0.vtp" ] && [ -e "$work/np3/0.005/particles_0.vtp" ] ||
    fail "reconstructCase -latestTime -rmPieces removed the wrong files"
ok "reconstructCase: 0.005/ and 0.01/particles.vtp hold their pieces' particles exactly, the .pvd lists them; -latestTime -rmPieces"

# --- periodic, with particle shifting ---------------------------------------------------------
prepare "$work/tgSerial" taylorGreen2D 0.02 0.01
cp -r "$work/tgSerial" "$work/tg3"
(cd "$work/tgSerial" && wcsphSolver > log 2>&1) || fail "the serial Taylor-Green box"
mpi 3 "$work/tg3" log || { tail -5 "$work/tg3/log"; fail "the Taylor-Green box on 3 ranks"; }
same "$work/tgSerial/0.02/particles.vtp" "$work/tg3/0.02/particles.pvtp" "periodic Taylor-Green with shifting, 3 ranks against serial"

# --- function objects: rank 0 evaluates them on every rank's particles -----------------------
cp -r "$src/tutorials/wcsph/damBreak2D" "$work/foSerial"
(cd "$work/foSerial" && ./Allclean >/dev/null && particleGen >/dev/null)
sed -i "s/^  endTime: .*/  endTime: 0.03/" "$work/foSerial/system/sphDict"
cat >> "$work/foSerial/system/sphDict" <<'YAML'
  run:
    type: summary
    writeInterval: 0.002
  sensors:
    type: probes
    fields: [pressure, velocity, density]
    points: [[0.02, 0.01], [0.05, 0.02], [0.1, 0.005]]
    writeInterval: 0.002
  wall:
    type: wallPressure
    points: [[0.03, 0]]
    normal: [0, 1]
    radius: 0.005
  floor:
    type: forces
    region: tank
    writeInterval: 0.002
YAML
cp -r "$work/foSerial" "$work/fo3"
(cd "$work/foSerial" && wcsphSolver > log 2>&1) || fail "the serial dam break with function objects"
mpi 3 "$work/fo3" log || { tail -5 "$work/fo3/log"; fail "function objects on 3 ranks"; }
out=$(/usr/bin/python3 "$here/compareRows.py" "$work/foSerial/postProcessing" "$work/fo3/postProcessing" 1e-10) ||
    { echo "$out"; fail "function objects on 3 ranks: other rows than serial"; }
ok "function objects on 3 ranks give the serial rows (front, column, summary, probes, forces, wallPressure every step):"
echo "$out" | sed 's/^/       /'

# --- ParaView opens a parallel run's .pvd: every particle at every time ------------------------
cat > "$work/openInParaView.py" <<'PY'
import sys
from paraview import simple
reader = simple.OpenDataFile(sys.argv[1])
times = list(reader.TimestepValues)
counts = []
for t in times:
    reader.UpdatePipeline(t)
    counts.append(reader.GetDataInformation().GetNumberOfPoints())
print("times", " ".join(f"{t:g}" for t in times), "points", " ".join(str(c) for c in counts))
PY
out=$(timeout 300 "$src/etc/paraview/pvpython" "$work/openInParaView.py" "$work/np4/np4.pvd" 2>&1 | tail -1)
[ "$out" = "times 0 0.005 0.01 points 4658 4658 4658" ] || fail "ParaView on the 4 ranks' .pvd: $out"
ok "ParaView opens the 4 ranks' .pvd (0/particles.vtp, then 0.005/ and 0.01/particles.pvtp): $out"

# --- bad input ---------------------------------------------------------------------------------
cp -r "$work/serial" "$work/broken" && rm -rf "$work/broken"/0.0*
sed -i "s/^  endTime: .*/  endTime: -1/" "$work/broken/system/sphDict"
status=0
mpi 2 "$work/broken" log || status=$?
[ "$status" = 1 ] || fail "bad input on 2 ranks: exit status $status, expected 1"
[ "$(grep -c '^Error' "$work/broken/log")" = 1 ] || { cat "$work/broken/log"; fail "bad input on 2 ranks: not one message"; }
grep -q "endTime" "$work/broken/log" || fail "bad input: the message does not name endTime"
ok "bad input on 2 ranks: exit 1, one message: $(grep '^Error' "$work/broken/log" | head -c 120)"

# --- integrator arkode: each rank integrates its owned particles and its ghosts, ARKODE's norms
# over the owned ones of every rank. Fixed steps on 2 ranks; adaptive steps on 2 ranks to 0.005 s,
# then 3, against the serial runs, with the serial run's ARKODE steps and rejections.
arkodeSteps() { cat "$@" | grep -o 'arkodeSteps = [0-9]*  rejectedSteps = [0-9]*' | md5sum; }
for adaptive in false true; do
    dir="$work/arkode-$adaptive"
    cp -r "$work/serial" "$dir" && rm -rf "$dir"/0.0* "$dir"/*.pvd "$dir/log"
    printf 'integrator:\n  type: arkode\n  arkode:\n    adaptive: %s\n' "$adaptive" >> "$dir/system/sphDict" # damBreak2D has none
    cp -r "$dir" "$dir-parallel"
    (cd "$dir" && wcsphSolver > log 2>&1) || fail "the serial dam break with arkode (adaptive $adaptive)"
    if [ "$adaptive" = false ]; then
        mpi 2 "$dir-parallel" log || { tail -5 "$dir-parallel/log"; fail "arkode on 2 ranks"; }
        same "$dir/0.01/particles.vtp" "$dir-parallel/0.01/particles.pvtp" "arkode (fixed steps), 2 ranks against serial"
        [ "$(grep -c '^Time = ' "$dir-parallel/log")" = "$(grep -c '^Time = ' "$dir/log")" ] || fail "arkode on 2 ranks took other steps"
    else
        sed -i "s/^  endTime: .*/  endTime: 0.005/" "$dir-parallel/system/sphDict"
        mpi 2 "$dir-parallel" log.first || { tail -5 "$dir-parallel/log.first"; fail "adaptive arkode on 2 ranks"; }
        restart "$dir-parallel"
        mpi 3 "$dir-parallel" log.second || { tail -5 "$dir-parallel/log.second"; fail "adaptive arkode on 3 ranks"; }
        same "$dir/0.01/particles.vtp" "$dir-parallel/0.01/particles.pvtp" "arkode (adaptive): 2 ranks to 0.005, then 3, against serial"
        [ "$(arkodeSteps "$dir/log")" = "$(arkodeSteps "$dir-parallel/log.first" "$dir-parallel/log.second")" ] ||
            fail "adaptive arkode in parallel: other ARKODE steps or rejections than the serial run"
        ok "adaptive arkode: the serial run's ARKODE steps and rejections in each of its $(grep -c '^Time = ' "$dir/log") steps"
    fi
done

# A stage that moves a particle further than the ghosts reach (fixedDeltaT 0.02 s, 645 times the
# stable step) ends the run as a blow-up of the step: exit 2, one message, from rank 0, naming
# fixedDeltaT, and the last good state (t = 0) written as a parallel time directory. (Before, every
# rank printed it and called MPI_Abort, and no state was written.)
dir="$work/arkodeReach"
cp -r "$work/serial" "$dir" && rm -rf "$dir"/0.0* "$dir"/*.pvd "$dir/log"
sed -i "s/^time:/time:\n  fixedDeltaT: 0.02/" "$dir/system/sphDict"
printf 'integrator:\n  type: arkode\n' >> "$dir/system/sphDict"
status=0
mpi 2 "$dir" log || status=$?
[ "$status" = 2 ] || { tail -5 "$dir/log"; fail "a stage beyond the ghosts' reach: exit status $status, expected 2"; }
[ "$(grep -c '^Error' "$dir/log")" = 1 ] || { cat "$dir/log"; fail "a stage beyond the ghosts' reach: not one message"; }
grep -q "^Error: the simulation blew up in the step from t = 0 s.*a stage of the ARKODE step moved a particle.*time.fixedDeltaT" "$dir/log" ||
    { cat "$dir/log"; fail "a stage beyond the ghosts' reach: not the blow-up message naming fixedDeltaT"; }
grep -q "The last good state (t = 0 s)" "$dir/log" && [ -s "$dir/0/particles.pvtp" ] ||
    fail "a stage beyond the ghosts' reach: the last good state was not written"
ok "a stage beyond the ghosts' reach on 2 ranks: exit 2, one message, the state of t = 0 written: $(grep '^Error' "$dir/log" | cut -c1-110)"

# --- implicit viscosity: SUNDIALS' MPI vector over the owned particles, the ghosts' iterate -----
# refreshed in every product. The dam break (Adami walls mirrored inside the operator: GMRES)
# from 2 ranks to 0.005 s, then 3, against the serial run; plane Poiseuille flow, periodic along
# the plates, on 3 ranks (GMRES) and with dynamic walls on 2 (PCG). Each with the serial run's
# viscous iteration count in every step. Poiseuille's tolerance is 1e-12, not its tutorial's
# 1e-6: near the steady state the warm start's residual sits at the tolerance, and the other
# order of the sums then decides between 0 and 1 iteration (5.5e-12 m/s apart at 1e-6).
viscousIterations() { cat "$@" | grep -o 'viscousIterations = [0-9]*' | md5sum; }
cp -r "$work/serial" "$work/implicit" && rm -rf "$work/implicit"/0.0* "$work/implicit"/*.pvd "$work/implicit/log"
sed -i "s/^  solution: explicit/  solution: implicit/" "$work/implicit/system/sphDict"
cp -r "$work/implicit" "$work/implicitSplit"
(cd "$work/implicit" && wcsphSolver > log 2>&1) || fail "the serial dam break with implicit viscosity"
sed -i "s/^  endTime: .*/  endTime: 0.005/" "$work/implicitSplit/system/sphDict"
mpi 2 "$work/implicitSplit" log.first || { tail -5 "$work/implicitSplit/log.first"; fail "implicit viscosity on 2 ranks"; }
restart "$work/implicitSplit"
mpi 3 "$work/implicitSplit" log.second || { tail -5 "$work/implicitSplit/log.second"; fail "implicit viscosity on 3 ranks"; }
same "$work/implicit/0.01/particles.vtp" "$work/implicitSplit/0.01/particles.pvtp" "implicit viscosity (GMRES): 2 ranks to 0.005, then 3"
[ "$(viscousIterations "$work/implicit/log")" = "$(viscousIterations "$work/implicitSplit/log.first" "$work/implicitSplit/log.second")" ] ||
    fail "implicit viscosity: other viscous iteration counts than the serial run"
ok "implicit viscosity: the serial run's viscous iterations in each of its $(grep -c '^Time = ' "$work/implicit/log") steps"
prepare "$work/poiseuille" viscousPoiseuille2D 0.005 0.005
sed -i "s/^    tolerance: 1.0e-6 /    tolerance: 1.0e-12/" "$work/poiseuille/system/sphDict"
grep -q "tolerance: 1.0e-12" "$work/poiseuille/system/sphDict" || fail "viscousPoiseuille2D: no tolerance to tighten"
cp -r "$work/poiseuille" "$work/poiseuilleDynamic"
sed -i "s/^  type: adami .*/  type: dynamic/" "$work/poiseuilleDynamic/system/sphDict"
for walls in poiseuille poiseuilleDynamic; do
    n=3 && [ "$walls" = poiseuilleDynamic ] && n=2
    cp -r "$work/$walls" "$work/${walls}Np$n"
    (cd "$work/$walls" && wcsphSolver > log 2>&1) || fail "the serial $walls"
    mpi "$n" "$work/${walls}Np$n" log || { tail -5 "$work/${walls}Np$n/log"; fail "$walls on $n ranks"; }
    same "$work/$walls/0.005/particles.vtp" "$work/${walls}Np$n/0.005/particles.pvtp" "implicit $walls, $n ranks against serial"
    [ "$(viscousIterations "$work/$walls/log")" = "$(viscousIterations "$work/${walls}Np$n/log")" ] ||
        fail "$walls: other viscous iteration counts than the serial run"
done

# --- SIGTERM to the ranks ---------------------------------------------------------------------
cp -r "$work/serial" "$work/signal" && rm -rf "$work/signal"/0.0*
sed -i "s/^  endTime: .*/  endTime: 5/" "$work/signal/system/sphDict"
(cd "$work/signal" && timeout 300 mpirun --oversubscribe -np 2 wcsphSolver -parallel > log 2>&1) &
runner=$!
# The ranks of this run (descendants of $runner), not mpirun, which would kill them at once, and
# not the solvers of other tests. Wait (up to 120 s: ctest -j runs other tests beside, and a rank
# that waits for another spins) until they run and have written 0.005/: a signal before the time
# loop starts finds no handler of ours (the full suite once ran on to t = 5 s after one at 20 s).
descendants() { local c; for c in $(pgrep -P "$1"); do echo "$c"; descendants "$c"; done; }
solverRanks() { local pid; for pid in $(descendants "$runner"); do [ "$(cat "/proc/$pid/comm" 2>/dev/null)" = wcsphSolver ] && echo "$pid"; done; true; }
ranks=""
for _ in $(seq 1 600); do
    ranks=$(solverRanks)
    [ -n "$ranks" ] && grep -q "Wrote 0.005/" "$work/signal/log" 2>/dev/null && break
    sleep 0.2
done
[ -n "$ranks" ] || { kill "$runner" 2>/dev/null; fail "SIGTERM: the solver's ranks were not found"; }
for pid in $ranks; do kill -TERM "$pid" 2>/dev/null || true; done
wait "$runner" || true
stopped=$(grep -a -o 'Signal 15 received: wrote the state at t = [0-9.e-]* s to [0-9.e-]*/' "$work/signal/log" | sed 's/.* to //; s/\/$//' || true)
[ -n "$stopped" ] || { tail -5 "$work/signal/log"; fail "SIGTERM: no state written"; }
[ -f "$work/signal/$stopped/particles.pvtp" ] && [ -f "$work/signal/$stopped/particles_1.vtp" ] ||
    fail "SIGTERM: $stopped/ is not a complete parallel time directory"
if ls -a "$work/signal" | grep -q '\.tmp-'; then fail "SIGTERM: a staging directory was left"; fi
/usr/bin/python3 "$here/compare.py" "$work/signal/$stopped/particles.pvtp" "$work/signal/$stopped/particles.pvtp" 0 0 0 >/dev/null ||
    fail "SIGTERM: $stopped/particles.pvtp cannot be read"
ok "SIGTERM to the ranks: the state at t = $stopped written whole"
echo "$passed passed, 0 failed"
