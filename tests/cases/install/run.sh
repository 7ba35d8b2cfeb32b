#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The install (issue 18, item 5): `cmake --install` of the components applications, data and
# development into a prefix, which is then moved elsewhere (a prefix must work when copied):
# its etc/bashrc puts its own bin/ on PATH, and a tutorial copied from its tutorials/ runs
# there with Allrun (particleGen, the solver, the plot script) and Allclean leaves exactly the
# tutorial's files. A downstream CMake project (tests/consumer) finds the libraries with
# find_package(Sluice) in the moved prefix, builds, and steps a case: its times are those of
# wcsphSolver's log on the same case.
#   run.sh <build dir>
set -uo pipefail
src="${SLUICE_DIR:?}"
build="${1:?the build directory}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
passed=0
check() { if eval "$2"; then echo "ok: $1"; passed=$((passed + 1)); else echo "FAILED: $1"; fail=1; fi; }

for c in applications data development; do
    cmake --install "$build" --prefix "$work/prefix" --component "$c" > "$work/install.$c.log" 2>&1
    check "cmake --install --component $c" '[ $? -eq 0 ]'
done
mv "$work/prefix" "$work/moved"
check "the moved prefix has bin, etc, tutorials, doc, include, lib/cmake/Sluice" '( for d in bin etc tutorials doc include/sluice lib/cmake/Sluice; do [ -d "$work/moved/$d" ] || exit 1; done )'

# A clean environment: only the moved prefix's etc/bashrc, no source tree on PATH; the settings
# of the build's runtimes pass (threads, sanitizer options, the tsan build's OpenMP tool, without
# which ThreadSanitizer takes OpenMP's barriers for races).
keep=()
for v in OMP_NUM_THREADS OMP_TOOL_LIBRARIES ASAN_OPTIONS LSAN_OPTIONS UBSAN_OPTIONS TSAN_OPTIONS; do
    if [ -n "${!v:-}" ]; then keep+=("$v=${!v}"); fi
done
# The tutorial runs its solver on 2 MPI ranks (runParallel). Open MPI leaves allocations at
# MPI_Finalize in the components it has unloaded by then, which LeakSanitizer can neither name
# nor suppress (etc/sanitizers/lsan.supp), so under the sanitizers this Allrun is checked for
# memory errors and undefined behaviour, not for leaks; every other test keeps the leak check.
# (A build without AddressSanitizer does not read ASAN_OPTIONS.)
keep+=("ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0")
env -i HOME="$work" PATH=/usr/bin:/bin "${keep[@]}" bash -c '
    . "'"$work"'/moved/etc/bashrc"
    [ "$(command -v wcsphSolver)" = "'"$work"'/moved/bin/wcsphSolver" ] || { echo "wcsphSolver is $(command -v wcsphSolver)"; exit 1; }
    [ "$SLUICE_DIR" = "'"$work"'/moved" ] || { echo "SLUICE_DIR is $SLUICE_DIR"; exit 1; }
    cp -r "$SLUICE_DIR/tutorials/wcsph/hydrostaticTank2D" "'"$work"'/tank"
    cd "'"$work"'/tank" && find . -type f | sort > ../committed
    sed -i "s/^  endTime: .*/  endTime: 0.05/" system/sphDict
    ./Allrun > ../allrun.log 2>&1 || { tail -n 5 ../allrun.log; exit 1; }
    ./Allclean > /dev/null 2>&1
    find . -type f | sort > ../cleaned
' > "$work/tutorial.log" 2>&1
check "a tutorial from the moved prefix runs with its bin/ (Allrun: particleGen, solver, plot)" '[ $? -eq 0 ] && grep -q "^Results: " "$work/allrun.log"'
[ "$fail" -eq 0 ] || cat "$work/tutorial.log"
check "Allclean leaves exactly the tutorial's files" 'diff "$work/committed" "$work/cleaned"'

# The consumer is built as the installed libraries were: the build's compilers, build type and
# its flags (in the sanitize build, clang-14 with ASan and UBSan, which the consumer links).
cache() { sed -n "s/^$1:[A-Z]*=//p" "$build/CMakeCache.txt"; }
type=$(cache CMAKE_BUILD_TYPE)
TYPE=${type^^}
cmake -S "$src/tests/consumer" -B "$work/consumer" -G Ninja -DCMAKE_BUILD_TYPE="$type" \
      -DCMAKE_C_COMPILER="$(cache CMAKE_C_COMPILER)" -DCMAKE_CXX_COMPILER="$(cache CMAKE_CXX_COMPILER)" \
      -DCMAKE_CXX_FLAGS_"$TYPE"="$(cache CMAKE_CXX_FLAGS_"$TYPE")" \
      -DCMAKE_EXE_LINKER_FLAGS_"$TYPE"="$(cache CMAKE_EXE_LINKER_FLAGS_"$TYPE")" \
      -DCMAKE_PREFIX_PATH="$work/moved" > "$work/consumer.log" 2>&1 &&
    cmake --build "$work/consumer" >> "$work/consumer.log" 2>&1
check "a downstream project builds with find_package(Sluice) from the moved prefix" '[ $? -eq 0 ]'
[ "$fail" -eq 0 ] || tail -n 20 "$work/consumer.log"
check "... with no path of the source tree or the build in its compile commands" '! grep -q -e "$src/src" -e "$build" "$work/consumer/build.ninja"'

c="$work/case"
cp -r "$src/tests/cases/brokenInputs/base" "$c"
(cd "$c" && "$work/moved/bin/particleGen" > /dev/null 2>&1)
"$work/consumer/stepCase" "$c" 20 > "$work/consumer.times" 2> "$work/consumer.err"
(cd "$c" && "$work/moved/bin/wcsphSolver" > log 2>&1)
check "the consumer steps the case as wcsphSolver does (20 steps, the same times)" '[ "$(wc -l < "$work/consumer.times")" -eq 20 ] && diff "$work/consumer.times" <(grep "^Time = " "$c/log" | head -n 20) > /dev/null'

echo "$passed checks passed"
[ "$fail" -eq 0 ] && echo "1 passed, 0 failed" || echo "0 passed, 1 failed"
exit "$fail"
