#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Function objects across a restart: the WCSPH dam break with a summary (every step), probes
# (every 2 ms) and a surge front, run 0 -> 0.016 s in one go, and run 0 -> 0.012 s, its 0.012
# directory then removed (as if the run had died after its last rows but before writing that
# time) and restarted from 0.008 with startFrom: latestTime. The rows of postProcessing/<name>/0/
# and postProcessing/<name>/0.008/ read in order must be the one-go rows exactly: no row lost,
# none repeated (the dead run's rows after 0.008 are trimmed), the same values (restart is
# bitwise). The same for iisphSolver.
set -euo pipefail
src="${SLUICE_DIR:?}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

functions='functions:
  run: {type: summary}
  sensors: {type: probes, points: [[0.05, 0.01], [0.3, 0.01]], writeInterval: 0.002}
  front: {type: surgeFront}'

prepare() { # prepare SOLVER DIR ENDTIME
    cp -r "$src/tutorials/$1/damBreak2D" "$2"
    (cd "$2" && ./Allclean >/dev/null && particleGen >/dev/null)
    sed -i "s/^  endTime: .*/  endTime: $3/; s/^  writeInterval: .*/  writeInterval: 0.004/" "$2/system/sphDict"
    sed -i '/^functions:/,$d' "$2/system/sphDict" # the tutorial's own (the last block)
    printf '%s\n' "$functions" >> "$2/system/sphDict"
}

rows() { # rows FILE...: the data rows of the files, in order
    grep -hv '^#' "$@"
}

for solver in wcsph iisph; do
    once="$work/$solver-once" split="$work/$solver-split"
    prepare $solver "$once" 0.016
    (cd "$once" && ${solver}Solver > log 2>&1) || { echo "FAILED $solver: the run failed:"; tail -3 "$once/log"; exit 1; }
    prepare $solver "$split" 0.012
    (cd "$split" && ${solver}Solver > log.first 2>&1)
    rm -rf "$split/0.012"
    sed -i "s/^  endTime: .*/  endTime: 0.016\n  startFrom: latestTime/" "$split/system/sphDict"
    (cd "$split" && ${solver}Solver > log.second 2>&1)
    grep -q "restarted from .*0.008" "$split/log.second" || { echo "FAILED $solver: did not restart from 0.008"; exit 1; }
    for f in run/summary sensors/pressure sensors/velocity front/front; do
        name=${f%/*} q=${f#*/}
        [ -f "$split/postProcessing/$name/0.008/$q.dat" ] || { echo "FAILED $solver $f: no 0.008/ directory"; exit 1; }
        if diff <(rows "$once/postProcessing/$name/0/$q.dat") \
                <(rows "$split/postProcessing/$name/0/$q.dat" "$split/postProcessing/$name/0.008/$q.dat") > "$work/diff"; then
            echo "ok   $solver $f: $(rows "$once/postProcessing/$name/0/$q.dat" | wc -l) rows, the same across the restart"
        else
            echo "FAILED $solver $f: the rows differ across the restart:"
            head -n 10 "$work/diff"
            exit 1
        fi
    done
done
echo "8 passed, 0 failed"
