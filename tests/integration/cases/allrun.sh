#!/usr/bin/env bash
# A case's Allrun passes at its tiny size: on a copy of cases/CASE (its committed files) in the
# scratch folder, `Allrun --tiny` exits 0 and leaves time directories beyond the start, a
# postProcessing CSV and a PNG in every case it runs (the case or its sub-cases SUBCASE...);
# then Allclean leaves exactly the committed files, byte for byte.
# Usage: allrun.sh CASE [SUBCASE...]
set -euo pipefail
: "${FIELDKIT_BIN:?}" "${FIELDKIT_SOURCE:?}" "${FIELDKIT_SCRATCH:?}"
name=$1
shift
runDirs=("$@")
[ ${#runDirs[@]} -gt 0 ] || runDirs=(.)

export PATH="$FIELDKIT_BIN:$PATH"
export FIELDKIT_REFERENCE="$FIELDKIT_SOURCE/../shared/reference"
# The tiny grids are too small for threads: on the shared cores an OpenMP barrier per loop
# costs more than the work (measured: 54 s with 2 threads, 3 s with 1, for leapfrogRings).
export OMP_NUM_THREADS=1

rm -rf "$FIELDKIT_SCRATCH"
mkdir -p "$FIELDKIT_SCRATCH/cases"
cp "$FIELDKIT_SOURCE/cases/RunFunctions" "$FIELDKIT_SCRATCH/cases/"
# The committed files only, without what a run in the source tree may have left.
if git -C "$FIELDKIT_SOURCE" rev-parse --git-dir > /dev/null 2>&1; then
    (cd "$FIELDKIT_SOURCE" && git ls-files -co --exclude-standard "cases/$name") |
        (cd "$FIELDKIT_SOURCE" && xargs cp --parents -t "$FIELDKIT_SCRATCH")
else
    cp -r "$FIELDKIT_SOURCE/cases/$name" "$FIELDKIT_SCRATCH/cases/"
fi
case=$FIELDKIT_SCRATCH/cases/$name
manifest() { (cd "$case" && find . -type f -print0 | sort -z | xargs -0 sha256sum); }
manifest > "$FIELDKIT_SCRATCH/committed.txt"

fail() {
    echo "FAIL: $name: $*"
    exit 1
}
"$case/Allrun" --tiny || fail "Allrun --tiny exited with $?"

for dir in "${runDirs[@]}"; do
    d=$case/$dir
    times=$(find "$d" -mindepth 1 -maxdepth 1 -type d -regextype posix-extended -regex '.*/[0-9.e+-]+' | wc -l)
    [ "$times" -ge 2 ] || fail "$dir: $times time directories, expected the start and at least one more"
    ls "$d"/postProcessing/*.csv > /dev/null 2>&1 || fail "$dir: no postProcessing CSV"
    rows=$(grep -vc '^#' "$d/postProcessing/diagnostics.csv" || true)
    [ "$rows" -ge 3 ] || fail "$dir: diagnostics.csv has $rows lines (header and rows), expected >= 3"
    ls "$d"/log.* > /dev/null 2>&1 || fail "$dir: no log.<application> files"
done
pngs=$(find "$case" -name '*.png' -size +1k | wc -l)
[ "$pngs" -ge 1 ] || fail "no PNG picture of the result"
# A PNG starts with its 8-byte signature.
while IFS= read -r png; do
    [ "$(head -c 8 "$png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || fail "$png is not a PNG"
done < <(find "$case" -name '*.png')
echo "$name: Allrun --tiny wrote $pngs PNG files"

"$case/Allclean"
manifest > "$FIELDKIT_SCRATCH/cleaned.txt"
diff "$FIELDKIT_SCRATCH/committed.txt" "$FIELDKIT_SCRATCH/cleaned.txt" ||
    fail "Allclean did not restore the committed case (diff above: < committed, > after Allclean)"
echo "$name: Allclean restored the committed files"
