# Bad input is one clear line naming the file, key, value and what was expected, exit code 1,
# before any time directory is written.
set -u
source "$FIELDKIT_SOURCE/tests/integration/vortex3d/makeCase.sh"
dir="$FIELDKIT_SCRATCH/bad"
makeCase "$dir" "8 8 8" "$TWO_PI $TWO_PI $TWO_PI" 0 0.1 0.1 abc
fail=0
expectError() { # expectError PATTERN ARGS...: the run fails with one stderr line matching
    local pattern=$1
    shift
    "$FIELDKIT_BIN/vortex3d" -case "$dir" "$@" > "$dir/out" 2> "$dir/err"
    local rc=$?
    if [ $rc -ne 1 ] || ! grep -q "$pattern" "$dir/err" || [ "$(wc -l < "$dir/err")" -ne 1 ]; then
        echo "FAILED: $* (rc $rc):"; cat "$dir/err"; fail=1
    else
        echo "ok: $(cat "$dir/err")"
    fi
}
printf 'method = vortexSheet\n' > "$dir/system/vortex3dDict"
expectError "vortex3dDict.*method.*vortexSheet.*vic"
printf 'method = covector\ndiffusion = pse\n' > "$dir/system/vortex3dDict"
expectError "vortex3dDict.*diffusion.*spectral or none"
: > "$dir/system/vortex3dDict"
expectError "remeshInterval" --vortex3dDict.remeshInterval=0
[ -d "$dir/0.1" ] && { echo "FAILED: a time directory was written"; fail=1; }
exit $fail
