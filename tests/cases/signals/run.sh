#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# SIGTERM and SIGINT during a run: the solver writes the current state as a time directory and
# exits with 128 + the signal; every time directory is whole (ParaView's reader opens each with
# all particles), and the run then restarts from the newest one and finishes. A blow-up (here a
# fixed step far above the stable one) exits with 2 after writing the last good state.
set -uo pipefail
src="${SLUICE_DIR:?}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
say() { echo "$1"; [[ "$1" == FAILED* ]] && fail=1; }

allWhole() { # every time directory opens with the full particle count
    /usr/bin/python3 - "$1" <<'PY'
import os, sys
sys.path.insert(0, os.path.join(os.environ["SLUICE_DIR"], "etc", "python"))
import sluicecase
case = sys.argv[1]
counts = {name: len(sluicecase.read_particles(os.path.join(case, name, "particles.vtp"))["id"])
          for _, name in sluicecase.time_directories(case)}
leftovers = [n for n in os.listdir(case) if n.startswith(".")]
print(f"{len(counts)} time directories, particle counts {sorted(set(counts.values()))}, leftovers {leftovers}")
sys.exit(0 if len(set(counts.values())) == 1 and not leftovers else 1)
PY
}

for signal in TERM INT; do
    c="$work/$signal"
    cp -r "$src/tutorials/wcsph/damBreak2D" "$c"
    (cd "$c" && ./Allclean >/dev/null && particleGen >/dev/null)
    sed -i "s/^  endTime: .*/  endTime: 0.2/; s/^  writeInterval: .*/  writeInterval: 0.002/" "$c/system/sphDict"
    (cd "$c" && exec wcsphSolver > log.run 2>&1) &
    pid=$!
    # Signal it once it is stepping (its handlers are installed by then), however loaded the
    # machine is.
    for _ in $(seq 600); do
        [ "$(grep -c '^Time = ' "$c/log.run" 2>/dev/null)" -ge 200 ] && break
        sleep 0.1
    done
    kill -"$signal" "$pid"
    wait "$pid"
    status=$?
    expected=$((128 + $(kill -l "$signal")))
    if [ "$status" -eq "$expected" ] && grep -q "Signal .* received: wrote the state" "$c/log.run"; then
        say "ok   SIG$signal: exit $status, $(grep 'Signal' "$c/log.run")"
    else
        say "FAILED SIG$signal: exit $status (expected $expected)"; tail -3 "$c/log.run"
    fi
    if out=$(allWhole "$c"); then say "ok   SIG$signal: $out"; else say "FAILED SIG$signal: $out"; fi
    sed -i "s/^  endTime: .*/  endTime: 0.08\n  startFrom: latestTime/" "$c/system/sphDict"
    latest=$(ls -d "$c"/[0-9]* | xargs -n1 basename | sort -g | tail -n 1)
    if (cd "$c" && wcsphSolver > log.restart 2>&1) && grep -q "restarted from" "$c/log.restart" && [ -d "$c/0.08" ]; then
        say "ok   SIG$signal: restarted from $latest and finished at 0.08"
    else
        say "FAILED SIG$signal: the restart from $latest did not finish"; tail -3 "$c/log.restart"
    fi
done

c="$work/blowup"
cp -r "$src/tutorials/wcsph/damBreak2D" "$c"
(cd "$c" && ./Allclean >/dev/null && particleGen >/dev/null)
sed -i "s/^  endTime: .*/  endTime: 0.2\n  fixedDeltaT: 0.002/; s/^  writeInterval: .*/  writeInterval: 0.1/" "$c/system/sphDict"
(cd "$c" && wcsphSolver > log.run 2> log.err)
status=$?
last=$(ls -d "$c"/[0-9]* | xargs -n1 basename | sort -g | tail -n 1)
if [ "$status" -eq 2 ] && grep -q "blew up.*particle id" "$c/log.err" && [ "$last" != 0 ] && allWhole "$c" >/dev/null; then
    say "ok   blow-up: exit 2, last good state in $last/: $(head -c 160 "$c/log.err")"
else
    say "FAILED blow-up: exit $status, last $last"; cat "$c/log.err"
fi
[ $fail -eq 0 ] && echo "7 passed, 0 failed"
exit $fail
