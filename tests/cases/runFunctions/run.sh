#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# etc/RunFunctions and etc/CleanFunctions behave as OpenFOAM's do: runApplication writes
# log.<app> and does not run an application whose log exists; cleanCase removes results only.
set -uo pipefail
src="${SLUICE_DIR:?}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
. "$src/etc/RunFunctions"
. "$src/etc/CleanFunctions"
fail=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAILED: $1"; fail=1; fi; }

counter="$work/counter"
cat >"$work/app" <<'APP'
#!/usr/bin/env bash
echo "run $(( $(cat "$(dirname "$0")/counter" 2>/dev/null || echo 0) + 1 ))" | tee /dev/stderr
echo $(( $(cat "$(dirname "$0")/counter" 2>/dev/null || echo 0) + 1 )) > "$(dirname "$0")/counter"
exit "${APP_STATUS:-0}"
APP
chmod +x "$work/app"

runApplication "$work/app" >/dev/null
check "runApplication writes log.app" '[ -f log.app ] && grep -q "run 1" log.app'
out=$(runApplication "$work/app")
check "a second run is refused while log.app exists" '[ "$(cat "$counter")" = 1 ] && [[ "$out" == *"already run"* ]]'
check "the first log is kept" 'grep -q "run 1" log.app && ! grep -q "run 2" log.app'
runApplication -s second "$work/app" >/dev/null
check "-s writes log.app.second" '[ -f log.app.second ] && [ "$(cat "$counter")" = 2 ]'
APP_STATUS=3 runApplication -o "$work/app" >/dev/null 2>&1
status=$?
check "runApplication returns the application's status" '[ "$status" = 3 ]'
check "getApplication reads the solver" 'mkdir -p system && echo "solver: iisph" > system/sphDict && [ "$(getApplication)" = iisphSolver ]'

# runParallel: OpenFOAM's, mpirun -np N <app> -parallel, N from -np or decomposeDict's
# numberOfSubdomains (else 2), into log.<app> as runApplication, each rank given cores / N
# OpenMP threads (at least 1).
cat >"$work/rankApp" <<'APP'
#!/usr/bin/env bash
echo "rank ${OMPI_COMM_WORLD_RANK:-?} of ${OMPI_COMM_WORLD_SIZE:-?}, threads ${OMP_NUM_THREADS:-unset}, arguments $*"
APP
chmod +x "$work/rankApp"
printf 'method: rcb\nnumberOfSubdomains: 3\n' > system/decomposeDict
(unset OMP_NUM_THREADS; runParallel "$work/rankApp" extra >/dev/null 2>&1)
check "runParallel runs numberOfSubdomains ranks with -parallel" '[ "$(grep -c "of 3, .*arguments -parallel extra" log.rankApp)" = 3 ]'
check "runParallel gives each rank at least one thread" 'grep -q "threads [1-9]" log.rankApp && ! grep -q "threads unset" log.rankApp'
out=$(runParallel "$work/rankApp")
check "runParallel refuses a second run while log.rankApp exists" '[[ "$out" == *"already run"* ]]'
runParallel -np 2 -s two "$work/rankApp" >/dev/null 2>&1
check "runParallel -np 2 -s two writes log.rankApp.two from 2 ranks" '[ "$(grep -c "of 2," log.rankApp.two)" = 2 ]'
rm system/decomposeDict

# OpenMP's waiting (etc/config.sh/openmp): 300 spins from etc/bashrc and etc/RunFunctions,
# unless the user chose GOMP_SPINCOUNT or OMP_WAIT_POLICY.
spinsAfter() { # spinsAfter <file> [VAR=value]: GOMP_SPINCOUNT after sourcing <file>
    local file="$1"; shift
    env -u GOMP_SPINCOUNT -u OMP_WAIT_POLICY "$@" bash -c '. "$0"; echo "${GOMP_SPINCOUNT:-unset}"' "$src/etc/$file"
}
for file in bashrc RunFunctions; do
    check "etc/$file sets GOMP_SPINCOUNT=300" '[ "$(spinsAfter $file)" = 300 ]'
    check "etc/$file keeps the user's GOMP_SPINCOUNT" '[ "$(spinsAfter $file GOMP_SPINCOUNT=5000)" = 5000 ]'
    check "etc/$file sets none under OMP_WAIT_POLICY" '[ "$(spinsAfter $file OMP_WAIT_POLICY=passive)" = unset ]'
done

mkdir -p 0 0.05 0.1 1e-05 .0.2.tmp-123 constant system postProcessing/probes
touch 0/particles.vtp 0.05/particles.vtp case.pvd constant/fluidProperties
cleanCase
check "cleanCase removes time directories, logs, .pvd, postProcessing" '[ ! -e 0.05 ] && [ ! -e 0.1 ] && [ ! -e 1e-05 ] && [ ! -e .0.2.tmp-123 ] && [ ! -e log.app ] && [ ! -e case.pvd ] && [ ! -e postProcessing ]'
check "cleanCase keeps 0, constant and system" '[ -f 0/particles.vtp ] && [ -f constant/fluidProperties ] && [ -d system ]'
cleanCase0
check "cleanCase0 removes 0 as well" '[ ! -e 0 ] && [ -d constant ]'
exit $fail
