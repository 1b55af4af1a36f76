#!/usr/bin/env bash
# scripts/check-layers holds on the tree, and fails on a copy of it with one planted breach of
# docs/ARCHITECTURE.md at a time, naming the file, the line and the rule: an include the table
# forbids (lbm -> io), an include of a folder above (core -> run), a solver name in libfield, and
# an absolute path of a machine in a doc, a libfield file including a solver's case library, one
# solver's case library including another's, and a case library including a solver's steps.
set -euo pipefail
: "${FIELDKIT_SOURCE:?}" "${FIELDKIT_SCRATCH:?}"
check="$FIELDKIT_SOURCE/scripts/check-layers"
"$check" --root "$FIELDKIT_SOURCE"

fresh() {
    rm -rf "$FIELDKIT_SCRATCH/tree" && mkdir -p "$FIELDKIT_SCRATCH/tree"
    (cd "$FIELDKIT_SOURCE" && git ls-files -co --exclude-standard libfield applications solvers utilities docs scripts) |
        (cd "$FIELDKIT_SOURCE" && xargs cp --parents -t "$FIELDKIT_SCRATCH/tree")
}
# expect_failure FILE LINE_TEXT PATTERN: plant LINE_TEXT at the top of FILE; the check must fail
# with a line naming FILE and matching PATTERN.
expect_failure() {
    local file=$1 text=$2 pattern=$3
    fresh
    local tree=$FIELDKIT_SCRATCH/tree
    printf '%s\n' "$text" | cat - "$tree/$file" > "$tree/$file.new" && mv "$tree/$file.new" "$tree/$file"
    if out=$("$check" --root "$tree"); then
        echo "FAIL: check-layers passed with '$text' planted in $file"
        exit 1
    fi
    grep -q "^$file:1: .*$pattern" <<< "$out" || {
        echo "FAIL: no finding for $file matching '$pattern' in:"
        echo "$out"
        exit 1
    }
    echo "planted in $file: $(grep "^$file:1:" <<< "$out")"
}
expect_failure libfield/lbm/Units.cpp '#include "io/Csv.hpp"' 'includes io/Csv.hpp .*lbm -> io'
expect_failure libfield/core/Grid.cpp '#include "run/Log.hpp"' 'core -> run'
expect_failure libfield/core/Grid.cpp 'const char* planted = "lbm3d";' 'no solver names in libfield'
expect_failure docs/PERFORMANCE.md "Built in /ho""me/someone/fieldkit/build." 'no absolute paths'
expect_failure libfield/initial/StartState.cpp '#include "applications/Registry.hpp"' 'initial -> applications'
expect_failure applications/lbm3d/Lbm3dStart.cpp '#include "applications/pic3d/Pic3dCase.hpp"' 'lbm3d case library -> pic3d'
expect_failure applications/pic3d/Pic3dStart.cpp '#include "solvers/pic3d/PicSteps.hpp"' 'applications -> solvers'
echo "check-layers: every planted breach found"
