# A restart from the latest time continues bit-identically: a 3D Taylor-Green run (16^3,
# nu = 0.01) to t = 0.6 written every 0.3, against the same run stopped at 0.3 and restarted;
# fields.h5 (and particles.h5 for vic) of time 0.6 and the diagnostics CSV must be identical.
# Method $1, remeshInterval $2 (2: the restart falls between remeshes on some steps).
set -eu
source "$FIELDKIT_SOURCE/tests/integration/vortex3d/makeCase.sh"
full="$FIELDKIT_SCRATCH/full"
part="$FIELDKIT_SCRATCH/restarted"
makeCase "$full" "16 16 16" "$TWO_PI $TWO_PI $TWO_PI" 0.01 0.6 0.3 taylorGreen3D
printf 'method = %s\nremeshInterval = %s\ndiagnosticsInterval = 2\n' "$1" "$2" \
    > "$full/system/vortex3dDict"
rm -rf "$part"
cp -r "$full" "$part"
"$FIELDKIT_BIN/vortex3d" -case "$full" > "$full/log"
"$FIELDKIT_BIN/vortex3d" -case "$part" --controlDict.endTime=0.3 > "$part/log1"
sed -i 's/^endTime.*/endTime = 0.6/' "$part/system/controlDict"
"$FIELDKIT_BIN/vortex3d" -case "$part" --controlDict.startFrom=latestTime > "$part/log2"
/usr/bin/python3 - "$full" "$part" <<'PY'
import sys, h5py, numpy as np
full, part = sys.argv[1], sys.argv[2]
bad = 0
for name in ["fields.h5", "particles.h5"]:
    try:
        a, b = h5py.File(f"{full}/0.6/{name}", "r"), h5py.File(f"{part}/0.6/{name}", "r")
    except FileNotFoundError:
        continue
    for key in a:
        same = np.array_equal(a[key][...], b[key][...])
        print(f"{name} {key}: {'identical' if same else 'DIFFERENT'}")
        bad += not same
csv = [open(f"{c}/postProcessing/diagnostics.csv").read() for c in (full, part)]
print("diagnostics.csv:", "identical" if csv[0] == csv[1] else "DIFFERENT")
bad += csv[0] != csv[1]
sys.exit(1 if bad else 0)
PY
