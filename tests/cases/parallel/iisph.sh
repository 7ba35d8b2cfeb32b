#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# iisphSolver -parallel (issue 16): the relaxed Jacobi pressure solve with the ghosts' pressure
# and pressure acceleration exchanged every sweep and its density error summed over the ranks.
# tutorials/iisph/damBreak2D (130 steps to 0.05 s, its function objects and forces on the tank) and the hydrostatic tank
# (0.2 s, with particle shifting) on 2 and 3 ranks against the serial run, matched by id, with
# the same steps and pressure iterations; the same bits twice on 3 ranks; a restart from 2 ranks
# on 3. A pressure of the ghost fluid left stale after a sweep (the walls' extrapolation reads
# it) made the dam break 1.3 mm off. The round-off of the other order of the sums grows as the
# flow develops: 3.7e-16 m at 0.05 s, 1.9e-14 at 0.07 s, 8e-12 at 0.1 s (2 ranks, the same
# pressure iterations in every step), so the comparison stops at 0.05 s. Bounds: 1e-12 m, 1e-10 m/s, 1e-9 of
# the largest pressure; the function objects' rows within 1e-9 of each column's size.
solver=iisph
bounds="1e-12 1e-10 1e-9"
. "$(dirname "$(readlink -f "$0")")/common.sh"
prepare() { # prepare DIR TUTORIAL ENDTIME WRITEINTERVAL [keepFunctions]
    cp -r "$src/tutorials/iisph/$2" "$1"
    (cd "$1" && ./Allclean >/dev/null && particleGen >/dev/null)
    [ "${5:-}" = keepFunctions ] || sed -i '/^functions:/,$d' "$1/system/sphDict"
    sed -i "s/^  endTime: .*/  endTime: $3/; s/^  writeInterval: .*/  writeInterval: $4/" "$1/system/sphDict"
}

prepare "$work/serial" damBreak2D 0.05 0.025 keepFunctions
printf '  floor:\n    type: forces\n    region: tank\n    writeInterval: 0.005\n' >> "$work/serial/system/sphDict"
(cd "$work/serial" && iisphSolver > log 2>&1) || fail "the serial IISPH dam break"
for n in 2 3; do
    cp -r "$work/serial" "$work/np$n" && rm -rf "$work/np$n"/0.* "$work/np$n/postProcessing"
    mpi "$n" "$work/np$n" log || { grep -a "Error" "$work/np$n/log"; tail -5 "$work/np$n/log"; fail "the IISPH dam break on $n ranks"; }
    same "$work/serial/0.05/particles.vtp" "$work/np$n/0.05/particles.pvtp" "IISPH dam break, $n ranks against serial"
    [ "$(grep -c '^Time = ' "$work/np$n/log")" = "$(grep -c '^Time = ' "$work/serial/log")" ] ||
        fail "$n ranks took other steps than the serial run"
    [ "$(grep -o 'pressureIterations = [0-9]*' "$work/np$n/log" | md5sum)" = "$(grep -o 'pressureIterations = [0-9]*' "$work/serial/log" | md5sum)" ] ||
        fail "$n ranks: other pressure iteration counts than the serial run"
    out=$(/usr/bin/python3 "$here/compareRows.py" "$work/serial/postProcessing" "$work/np$n/postProcessing" 1e-9) ||
        { echo "$out"; fail "IISPH function objects on $n ranks"; }
    ok "$n ranks: the same steps and pressure iterations, function objects' rows: $(echo "$out" | tr '\n' ';')"
done
cp -r "$work/np3" "$work/np3again" && rm -rf "$work/np3again"/0.* "$work/np3again/postProcessing"
mpi 3 "$work/np3again" log || fail "the second run on 3 ranks"
for piece in 0 1 2; do
    cmp -s "$work/np3/0.05/particles_$piece.vtp" "$work/np3again/0.05/particles_$piece.vtp" ||
        fail "3 ranks twice: piece $piece differs"
done
ok "IISPH on 3 ranks twice: the same bits in every piece"
cp -r "$work/serial" "$work/split" && rm -rf "$work/split"/0.* "$work/split/postProcessing"
sed -i "s/^  endTime: .*/  endTime: 0.025/" "$work/split/system/sphDict"
mpi 2 "$work/split" log.first || fail "the first half on 2 ranks"
sed -i "s/^  endTime: .*/  endTime: 0.05\n  startFrom: latestTime/" "$work/split/system/sphDict"
mpi 3 "$work/split" log.second || fail "the restart on 3 ranks"
grep -q "restarted from .*0.025/particles.pvtp" "$work/split/log.second" || fail "no restart from 0.025/particles.pvtp"
same "$work/serial/0.05/particles.vtp" "$work/split/0.05/particles.pvtp" "IISPH 2 ranks to 0.025, then 3"

# Implicit viscosity (Adami walls mirrored inside the operator: GMRES on SUNDIALS' MPI vector).
viscousIterations() { grep -o 'viscousIterations = [0-9]*' "$1" | md5sum; }
prepare "$work/implicit" damBreak2D 0.05 0.05
sed -i "s/^  solution: explicit/  solution: implicit/" "$work/implicit/system/sphDict"
cp -r "$work/implicit" "$work/implicit3"
(cd "$work/implicit" && iisphSolver > log 2>&1) || fail "the serial IISPH dam break with implicit viscosity"
mpi 3 "$work/implicit3" log || { tail -5 "$work/implicit3/log"; fail "IISPH implicit viscosity on 3 ranks"; }
same "$work/implicit/0.05/particles.vtp" "$work/implicit3/0.05/particles.pvtp" "IISPH implicit viscosity, 3 ranks against serial"
[ "$(viscousIterations "$work/implicit/log")" = "$(viscousIterations "$work/implicit3/log")" ] ||
    fail "IISPH implicit viscosity: other viscous iteration counts than the serial run"
ok "IISPH implicit viscosity: the serial run's viscous iterations in each of its $(grep -c '^Time = ' "$work/implicit/log") steps"

# The projection of a periodic box without a free surface (GMRES on SUNDIALS' MPI vector): the
# Taylor-Green vortex with particle shifting to 0.05 s (25 steps). At its tutorial's
# relativeTolerance 1e-4 GMRES stops far from the solution, and where it stops depends on the
# round-off of the source: two serial runs at 1e-4 and 1e-5 differ by 0.45 m/s at 0.2 s, and 2
# ranks against serial by 3.3e-13 m/s after 4 steps. At 1e-10 the solve converges and the ranks
# give the serial answer to round-off.
prepare "$work/tgSerial" taylorGreen2D 0.05 0.05
(cd "$work/tgSerial" && /usr/bin/python3 "$src/tutorials/wcsph/taylorGreen2D/setTaylorGreen.py" >/dev/null) || fail "setTaylorGreen.py"
sed -i "s/^  relativeTolerance: 1.0e-4/  relativeTolerance: 1.0e-10/" "$work/tgSerial/system/sphDict"
grep -q "relativeTolerance: 1.0e-10" "$work/tgSerial/system/sphDict" || fail "taylorGreen2D: no relativeTolerance to tighten"
for n in 2 3; do cp -r "$work/tgSerial" "$work/tg$n"; done
(cd "$work/tgSerial" && iisphSolver > log 2>&1) || fail "the serial IISPH Taylor-Green box"
for n in 2 3; do
    mpi "$n" "$work/tg$n" log || { tail -5 "$work/tg$n/log"; fail "the IISPH Taylor-Green box on $n ranks"; }
    same "$work/tgSerial/0.05/particles.vtp" "$work/tg$n/0.05/particles.pvtp" "IISPH projection (Taylor-Green, shifting), $n ranks against serial"
    [ "$(grep -o 'pressureIterations = [0-9]*' "$work/tg$n/log" | md5sum)" = "$(grep -o 'pressureIterations = [0-9]*' "$work/tgSerial/log" | md5sum)" ] ||
        fail "the projection on $n ranks: other iteration counts than the serial run"
done

prepare "$work/tankSerial" hydrostaticTank2D 0.2 0.1
printf 'particleShifting:\n  model: sun\n' >> "$work/tankSerial/system/sphDict"
cp -r "$work/tankSerial" "$work/tank2"
(cd "$work/tankSerial" && iisphSolver > log 2>&1) || fail "the serial IISPH tank"
mpi 2 "$work/tank2" log || { tail -5 "$work/tank2/log"; fail "the IISPH tank on 2 ranks"; }
same "$work/tankSerial/0.2/particles.vtp" "$work/tank2/0.2/particles.pvtp" "IISPH tank with particle shifting, 2 ranks against serial"
echo "$passed passed, 0 failed"
