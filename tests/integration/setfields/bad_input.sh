# Bad setFieldsDict input exits 1 with one line on stderr naming the file and the key (or
# section), before any time directory is written.
source "$(dirname "$0")/common.sh"
c=$FIELDKIT_SCRATCH/case
makeCase "$c" pic3d "8 8 1" "1 1 0.125"

expectError() { # DESCRIPTION PATTERN DICT-TEXT
    printf '%b' "$3" > "$c/system/setFieldsDict"
    set +e
    "$SETFIELDS" -case "$c" > "$FIELDKIT_SCRATCH/out" 2> "$FIELDKIT_SCRATCH/err"
    local rc=$?
    set -e
    local lines
    lines=$(wc -l < "$FIELDKIT_SCRATCH/err")
    if [ $rc -ne 1 ] || [ "$lines" -ne 1 ] || ! grep -q "setFieldsDict" "$FIELDKIT_SCRATCH/err" ||
        ! grep -qE "$2" "$FIELDKIT_SCRATCH/err"; then
        echo "$1: rc=$rc, expected 1 and one line with setFieldsDict and /$2/:"
        cat "$FIELDKIT_SCRATCH/err"
        exit 1
    fi
    if ls -A "$c" | grep -qvE '^(system|constant)$'; then
        echo "$1: wrote something: $(ls -A "$c")"
        exit 1
    fi
    echo "$1: $(cat "$FIELDKIT_SCRATCH/err")"
}

expectError "unknown type" "initial.type.*taylorGreen3D" '[initial]\ntype = taylorGreen4D\n'
expectError "misspelt key" "unknown key 'initial.UO'" '[initial]\ntype = taylorGreen2D\nUO = 2\n'
expectError "key of another type" "initial.A.*abc" '[initial]\ntype = taylorGreen2D\nA = 2\n'
expectError "bad region shape" "region.r.shape.*box \\| sphere \\| cylinder" \
    '[initial]\ntype = uniform\n[region.r]\nshape = cone\n'
expectError "key of another shape" "region.r.radius" \
    '[initial]\ntype = uniform\n[region.r]\nshape = box\nmin = 0 0 0\nmax = 1 1 1\nradius = 2\n'
expectError "shape without its keys" "region.r.shape.*max" \
    '[initial]\ntype = uniform\n[region.r]\nshape = box\nmin = 0 0 0\n'
expectError "unknown section" "unknown section \\[regoin.r\\]" \
    '[initial]\ntype = uniform\n[regoin.r]\nshape = box\n'
expectError "ring without vortexRing" "initial.type.*vortexRing" \
    '[initial]\ntype = uniform\n[ring.a]\nradius = 0.2\n'
expectError "vortexRing without a ring" "initial.type.*ring" '[initial]\ntype = vortexRing\n'
expectError "bad vector" "initial.velocity.*three numbers" \
    '[initial]\ntype = uniform\nvelocity = 1 2\n'
expectError "core wider than the ring" "ring.a.delta" \
    '[initial]\ntype = vortexRing\n[ring.a]\nradius = 0.1\ndelta = 0.2\n'
expectError "nothing seeded" "initial.seedParticles" \
    '[initial]\ntype = uniform\nseedParticles = false\n'
echo "setfields_bad_input: OK"
