# Rerunning setFields replaces the start directory whole (as OpenFOAM's setFields overwrites),
# says so in the log, and leaves other times alone.
source "$(dirname "$0")/common.sh"
c=$FIELDKIT_SCRATCH/case
L=6.283185307179586
makeCase "$c" vortex3d "8 8 8" "$L $L $L"
printf '[initial]\ntype = taylorGreen3D\n' > "$c/system/setFieldsDict"
"$SETFIELDS" -case "$c" > "$c/log.1"
if grep -q "Replacing" "$c/log.1"; then echo "first run claims to replace"; exit 1; fi
touch "$c/0/stray" && mkdir -p "$c/0.5" && touch "$c/0.5/keep"
printf '[initial]\ntype = abc\n' > "$c/system/setFieldsDict"
sed -i 's/vortex3d/lbm3d/' "$c/system/controlDict"
"$SETFIELDS" -case "$c" > "$c/log.2"
grep -q "Replacing the existing time directory 0 whole" "$c/log.2"
[ ! -e "$c/0/stray" ] || { echo "0/stray survived the rerun"; exit 1; }
[ ! -e "$c/0/particles.h5" ] || { echo "vortex3d particles.h5 survived the rerun"; exit 1; }
[ -e "$c/0.5/keep" ] || { echo "the rerun touched time 0.5"; exit 1; }
ls -A "$c" | grep -q '^\.0\.tmp' && { echo "a temporary was left"; exit 1; }
/usr/bin/python3 "$HERE/check_start.py" "$c" 0 lbm3d energy=1.5

# A rerun whose writes fail (FIELDKIT_FAIL_WRITE: the k-th write fails as on a full disk) exits 1
# and leaves the previous start directory as it was, whatever write fails.
before=$(md5sum "$c/0/fields.h5")
printf '[initial]\ntype = taylorGreen3D\n' > "$c/system/setFieldsDict"
for k in 1 2 3 4 5; do # header, U, p, solid, commit
    if FIELDKIT_FAIL_WRITE=$k "$SETFIELDS" -case "$c" > "$c/log.fail" 2> "$c/err.fail"; then
        echo "write $k failed but setFields succeeded"; exit 1
    fi
    grep -q "No space left on device" "$c/err.fail"
    [ "$(md5sum "$c/0/fields.h5")" = "$before" ] || { echo "failed write $k changed 0/"; exit 1; }
    [ "$(ls -A "$c/0")" = "fields.h5" ] || { echo "failed write $k: 0/ holds $(ls -A "$c/0")"; exit 1; }
done
ls -A "$c" | grep -q '^\.0\.tmp' && { echo "a failed write left a temporary"; exit 1; }
echo "setfields_rerun_replaces_start: OK"
