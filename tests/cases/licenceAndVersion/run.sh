#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Licence, version and the options every application shares: LICENSE is the Apache License 2.0 and every source file (C++, CMake,
# shell and Python) says so in an SPDX line near its top; every application's -version prints
# the one version of CMakeLists.txt (and, built from a checkout, the commit git reports), its
# banner (OpenFOAM's: Build, Exec, Date, Time, Host, PID, Case, nProcs, Threads) starts with the
# same, and particleGen records it in particles.vtp's field data
# (SluiceVersion, read back with VTK's Python reader); -case without a directory is an error
# that says so.
set -uo pipefail
src="${SLUICE_DIR:?}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAILED: $1"; fail=1; fi; }

check "LICENSE is the Apache License 2.0" 'head -3 "$src/LICENSE" | grep -q "Apache License" && head -3 "$src/LICENSE" | grep -q "Version 2.0"'

if git -C "$src" rev-parse --is-inside-work-tree > /dev/null 2>&1; then
    sources=$(git -C "$src" ls-files | grep -E '\.(cpp|hpp|cpp\.in|cmake|py|sh)$|CMakeLists\.txt$|(^|/)(Allrun|Allclean|Allwmake|Alltest|bashrc|RunFunctions|CleanFunctions|pvpython|makeReport|run)$')
else
    sources=$(cd "$src" && find . -path ./build -prune -o -type f \( -name '*.cpp' -o -name '*.hpp' -o -name CMakeLists.txt -o -name '*.py' -o -name '*.sh' \) -print)
fi
missing=""
count=0
for f in $sources; do
    count=$((count + 1))
    head -n 3 "$src/$f" | grep -q "SPDX-License-Identifier: Apache-2.0" || missing="$missing $f"
done
check "an SPDX line in each of the $count source files" '[ -z "$missing" ] && [ "$count" -gt 200 ]'
[ -z "$missing" ] || echo "  without one:$missing"

version=$(sed -n 's/^project(Sluice VERSION \([0-9.]*\).*/\1/p' "$src/CMakeLists.txt")
expected="Sluice $version"
if git -C "$src" rev-parse HEAD > /dev/null 2>&1; then
    expected="$expected, commit $(git -C "$src" rev-parse --short=12 HEAD)"
fi
for app in particleGen checkCase wcsphSolver iisphSolver postProcess listTimes reconstructCase; do
    out=$("$app" -version 2>&1)
    status=$?
    check "$app -version prints '$app ($expected)'" '[ "$status" -eq 0 ] && [ "$out" = "$app ($expected)" ]'
    err=$("$app" -case 2>&1)
    status=$?
    check "$app -case without a directory says so" '[ "$status" -eq 1 ] && [[ "$err" == "Error: $app: -case needs the case directory after it"* ]]'
    help=$("$app" -help 2>&1)
    check "$app -help lists -case, -version and -help" '[[ "$help" == *"-case <dir>"* ]] && [[ "$help" == *"-version"* ]] && [[ "$help" == *"-help"* ]]'
done

c="$work/case"
cp -r "$src/tests/cases/brokenInputs/base" "$c"
banner=$( (cd "$c" && OMP_NUM_THREADS=2 particleGen) | head -n 10)
check "the banner names the version" '[ "$(sed -n 1p <<< "$banner")" = "Build   : $expected" ]'
check "the banner names the case, the host, the PID and the threads" '[ "$(sed -n 2p <<< "$banner")" = "Exec    : particleGen" ] && [ "$(sed -n 7p <<< "$banner")" = "Case    : $(cd "$c" && pwd -P)" ] && [ "$(sed -n 5p <<< "$banner")" = "Host    : $(hostname)" ] && [[ "$(sed -n 6p <<< "$banner")" =~ ^PID\ \ \ \ \ :\ [0-9]+$ ]] && [[ "$(sed -n 9p <<< "$banner")" == "Threads : 2 "* ]]'
recorded=$(/usr/bin/python3 -c "
import sys, vtk
r = vtk.vtkXMLPolyDataReader(); r.SetFileName(sys.argv[1]); r.Update()
a = r.GetOutput().GetFieldData().GetAbstractArray('SluiceVersion')
print(a.GetValue(0) if a else 'none')" "$c/0/particles.vtp" 2>&1)
check "particles.vtp records '$expected'" '[ "$recorded" = "$expected" ]'

[ "$fail" -eq 0 ] && echo "1 passed, 0 failed" || echo "0 passed, 1 failed"
exit "$fail"
