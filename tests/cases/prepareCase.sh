# SPDX-License-Identifier: Apache-2.0
# Sourced by case tests (restart, threads). prepareCase DIR ENDTIME WRITEINTERVAL EXTRA-YAML:
# copies tutorials/$solver/${tutorial:-damBreak2D} from $src into DIR, cleans it, generates its
# particles (then runs $setFields, a script of the source tree, if set), sets time.endTime and
# time.writeInterval, and either appends EXTRA-YAML to system/sphDict or, for the word IMPLICIT,
# sets viscosity.solution implicit.
prepareCase() {
    cp -r "$src/tutorials/$solver/${tutorial:-damBreak2D}" "$1"
    (cd "$1" && ./Allclean >/dev/null && particleGen >/dev/null)
    if [ -n "${setFields:-}" ]; then
        (cd "$1" && /usr/bin/python3 "$src/$setFields" >/dev/null)
    fi
    sed -i "s/^  endTime: .*/  endTime: $2/; s/^  writeInterval: .*/  writeInterval: $3/" "$1/system/sphDict"
    if [ "$4" = IMPLICIT ]; then
        sed -i "s/^  solution: explicit/  solution: implicit/" "$1/system/sphDict"
        grep -q "solution: implicit" "$1/system/sphDict" || { echo "FAILED: no viscosity.solution to set"; exit 1; }
    else
        printf '%s\n' "$4" >> "$1/system/sphDict"
    fi
}
