#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Kills and full disks lose nothing (doc/case-format.md, "Kills and full disks").
#
# 1. SIGKILL at 20 moments: the small case of the broken-input corpus runs with a time
#    directory every 0.001 s and a summary row every step; each of 20 runs is killed with
#    SIGKILL, the odd ones at a random moment, the even ones the moment a time directory's
#    staging copy appears (while a particles.vtp is being written), and then continued with
#    startFrom: latestTime. After each kill every time directory present opens with all its
#    particles, and the .pvd lists exactly those (or all but the newest, when the kill fell
#    between the two renames that publish a directory; the next start lists it). Each restart
#    says it continued from the newest time. A last run finishes: every directory whole, the
#    .pvd exact, no staging copy left, and summary.dat's rows, over all the restarts, complete
#    and in time order.
# 2. A full disk: a run whose file size limit (prlimit --fsize) is lowered to half a
#    particles.vtp after it wrote a few time directories ends with exit 3 and a message that
#    names the file and the last complete time directory, which is intact (VTK's writer
#    returned success on the file it cut short; ParticleFile.cpp checks its closing tag); with
#    the limit at two particles.vtp, the same for the function object's summary.dat, which
#    grows past it. Either run then continues once the limit is lifted.
set -uo pipefail
here="$(cd "$(dirname "$(readlink -f "$0")")" && pwd)"
base="$here/../brokenInputs/base"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAILED: $1"; fail=1; fi; }

# whole CASE [exact]: every time directory opens with the same particle count; the .pvd lists
# exactly the time directories (or, without "exact", may lack the newest); with "exact" no
# staging copy is left and summary.dat's rows are complete and in order. Prints what it found.
whole() {
    /usr/bin/python3 - "$@" <<'PY'
import os, sys
sys.path.insert(0, os.path.join(os.environ["SLUICE_DIR"], "etc", "python"))
import sluicecase
import numpy as np
case, exact = sys.argv[1], len(sys.argv) > 2
names = [name for _, name in sluicecase.time_directories(case)]
counts = {n: len(sluicecase.read_particles(os.path.join(case, n, "particles.vtp"))["id"]) for n in names}
pvd = [os.path.dirname(f) for f in sluicecase.pvd_files(os.path.join(case, os.path.basename(case) + ".pvd"))]
staging = [n for n in os.listdir(case) if n.startswith(".") and ".tmp-" in n]
ok = len(set(counts.values())) == 1
window = pvd == names[:-1]
ok = ok and (pvd == names or (window and not exact))
if exact:
    ok = ok and not staging
    rows = sluicecase.function_object(case, "run", "summary")
    ok = ok and rows.shape[1] == 7 and bool(np.all(np.diff(rows[:, 0]) > 0))
    print(f"{len(rows)} summary rows, complete and in time order: {ok}; ", end="")
print(f"{len(names)} time directories up to {names[-1]}, all with {sorted(set(counts.values()))} "
      f"particles; .pvd lists {'all' if pvd == names else 'all but the newest' if window else 'OTHERS'}; "
      f"{len(staging)} staging copies left")
sys.exit(0 if ok else 1)
PY
}

c="$work/kill"
cp -r "$base" "$c"
sed -i "s/^  endTime: .*/  endTime: 2.0/; s/^  writeInterval: .*/  writeInterval: 0.001/" "$c/system/sphDict"
printf 'functions:\n  run:\n    type: summary\n' >> "$c/system/sphDict"
(cd "$c" && particleGen > /dev/null 2>&1)
windows=0
duringWrite=0
latest() { (cd "$1" && ls -d [0-9]* | sort -g | tail -n 1); }
before=0
for k in $(seq 1 20); do
    (cd "$c" && exec wcsphSolver > "log.$k" 2>&1) &
    pid=$!
    if [ $((k % 2)) -eq 1 ]; then
        sleep "0.$((RANDOM % 40 + 10))"
    else
        # The moment a staging copy appears (within 5 s).
        end=$((SECONDS + 5))
        while ! compgen -G "$c/.[0-9]*.tmp-*" > /dev/null && [ $SECONDS -lt $end ]; do :; done
    fi
    kill -KILL "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
    compgen -G "$c/.[0-9]*.tmp-*" > /dev/null && duringWrite=$((duringWrite + 1))
    if out=$(whole "$c"); then
        [[ "$out" == *"all but the newest"* ]] && windows=$((windows + 1))
        if [ "$k" -eq 1 ] || [ "$k" -eq 20 ]; then echo "ok: kill $k: $out"; fi
    else
        echo "FAILED: kill $k: $out"; fail=1
    fi
    now=$(latest "$c")
    if ! awk -v a="$now" -v b="$before" 'BEGIN {exit !(a + 0 >= b + 0)}'; then
        echo "FAILED: kill $k: the latest time went back from $before to $now"; fail=1
    fi
    before=$now
    if [ "$k" -eq 1 ]; then
        sed -i "s/^  endTime: 2.0/  endTime: 2.0\n  startFrom: latestTime/" "$c/system/sphDict"
    fi
done
echo "ok: 20 SIGKILLs: $duringWrite left a staging copy (killed while writing), $windows between the two renames"
sed -i "s/^  endTime: 2.0/  endTime: $(latest "$c" | awk '{printf "%.3f", $1 + 0.02}')/" "$c/system/sphDict"
(cd "$c" && wcsphSolver > log.final 2>&1)
status=$?
check "after the kills a run continues to its end" '[ "$status" -eq 0 ] && grep -q "restarted from" "$c/log.final"'
if out=$(whole "$c" exact); then echo "ok: after the final run: $out"; else echo "FAILED: after the final run: $out"; fail=1; fi

# 2. Full disks.
for what in particles summary; do
    d="$work/$what"
    cp -r "$base" "$d"
    sed -i "s/^  endTime: .*/  endTime: 1.0/; s/^  writeInterval: .*/  writeInterval: 0.005/" "$d/system/sphDict"
    # The particles' case has no function object, so that its particles.vtp meets the limit.
    if [ "$what" = summary ]; then printf 'functions:\n  run:\n    type: summary\n' >> "$d/system/sphDict"; fi
    (cd "$d" && particleGen > /dev/null 2>&1)
    # The log goes through a pipe, so that the limit does not reach it.
    (cd "$d" && wcsphSolver 2> err | cat > log; echo "${PIPESTATUS[0]}" > status) &
    runner=$!
    for _ in $(seq 1000); do [ -d "$d/0.015" ] && break; sleep 0.01; done
    # This run's solver, the child of its subshell: the newest wcsphSolver on the machine may be
    # another test's (under ctest -j, case.postProcessOnSavedTimes's got this limit once).
    pid=$(pgrep -P "$runner" -x wcsphSolver)
    check "$what: the run's solver found" '[ -n "$pid" ]'
    if [ "$what" = particles ]; then
        limit=$(( $(stat -c %s "$d/0.015/particles.vtp") / 2 ))
        expected="particles.vtp: the disk is full or a file size limit was reached"
    else
        # Room for two particles.vtp, so that summary.dat, which grows by a row a step, is the
        # file that meets the limit (a limit under a particles.vtp raced with the next write).
        limit=$(( $(stat -c %s "$d/0.015/particles.vtp") * 2 ))
        expected="summary.dat: the disk is full or a file size limit was reached"
    fi
    prlimit --pid "$pid" --fsize="$limit"
    wait
    status=$(cat "$d/status")
    last=$(cd "$d" && ls -d [0-9]* | sort -g | tail -n 1)
    check "$what: a full disk ends the run with exit 3 and a clear message" '[ "$status" -eq 3 ] && grep -q "$expected" "$d/err" && grep -q "The last complete time directory is .*/$last/" "$d/err"'
    if out=$(whole "$d"); then echo "ok: $what: the last complete time directory ($last) is intact: $out"; else echo "FAILED: $what: $out"; fail=1; fi
    head -2 "$d/err"
    sed -i "s/^  endTime: 1.0/  endTime: $(awk -v t="$last" 'BEGIN {printf "%.3f", t + 0.01}')\n  startFrom: latestTime/" "$d/system/sphDict"
    (cd "$d" && wcsphSolver > log.more 2>&1)
    check "$what: ... and continues once there is room" '[ $? -eq 0 ] && grep -q "restarted from" "$d/log.more"'
done
[ $fail -eq 0 ] && echo "all passed"
exit $fail
