# SPDX-License-Identifier: Apache-2.0
# Sourced by the parallel case tests (run.sh, iisph.sh): the environment of mpirun as root on
# one OMP thread per rank, a scratch directory, and
#   mpi N DIR LOG [ARGS...]   $solver -parallel on N ranks in DIR (--oversubscribe), into LOG
#   same A B WHAT             A's and B's particles within $bounds (compare.py), else fail
#   ok WHAT / fail WHAT       a passed check (counted in $passed) / a failure (exit 1)
set -euo pipefail
src="${SLUICE_DIR:?}"
here="$(dirname "$(readlink -f "$0")")"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
fail() { echo "FAILED: $*"; exit 1; }
passed=0
ok() { echo "ok   $*"; passed=$((passed + 1)); }
mpi() {
    local n=$1 dir=$2 log=$3
    shift 3
    (cd "$dir" && timeout 300 mpirun --oversubscribe -np "$n" "${solver}Solver" -parallel "$@" > "$log" 2>&1)
}
same() {
    local out
    out=$(/usr/bin/python3 "$here/compare.py" "$1" "$2" $bounds) || fail "$3: $out"
    ok "$3: $out"
}
