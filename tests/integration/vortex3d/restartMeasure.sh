# A restart under fftwPlanner = measure continues bit-identically: the first run writes its
# FFTW plans to constant/fftwWisdom, the restart imports them (the file stays byte-identical,
# so it planned nothing new) and so executes the same transforms. vortex3d covector, 3D
# Taylor-Green at 8^3 (nu = 0.01), to t = 0.6 written every 0.3; the run stopped at 0.3 and
# restarted from latestTime must give the same fields.h5 at 0.6 as the uninterrupted run.
# The uninterrupted run is given the first run's wisdom: two fresh MEASURE plannings may time
# different algorithms fastest, whose round-off differs, and that is not what a restart tests.
set -eu
source "$FIELDKIT_SOURCE/tests/integration/vortex3d/makeCase.sh"
fail() { echo "FAIL: $*"; exit 1; }
full="$FIELDKIT_SCRATCH/full"
part="$FIELDKIT_SCRATCH/restarted"
makeCase "$part" "8 8 8" "$TWO_PI $TWO_PI $TWO_PI" 0.01 0.6 0.3 taylorGreen3D
# maxCo = 0.05: 7 adaptive steps on each side of the restart (not 1).
sed -i 's/^fftwPlanner = .*/fftwPlanner = measure/; s/^maxCo = .*/maxCo = 0.05/' \
  "$part/system/controlDict"
printf 'method = covector\n' > "$part/system/vortex3dDict"
rm -rf "$full"
cp -r "$part" "$full"
wisdom=constant/fftwWisdom
[ ! -e "$part/$wisdom" ] || fail "$wisdom exists before the first run"

"$FIELDKIT_BIN/vortex3d" -case "$part" --controlDict.endTime=0.3 > "$part/log1"
[ -s "$part/$wisdom" ] || fail "the first run under measure wrote no $wisdom"
cp "$part/$wisdom" "$FIELDKIT_SCRATCH/wisdom.first"
stamp=$(stat -c '%i %.9Y' "$part/$wisdom") # a rewrite (atomic rename) changes inode and mtime
echo "first run (to 0.3) wrote $wisdom ($(wc -c < "$part/$wisdom") bytes)"

cp "$part/$wisdom" "$full/$wisdom"
"$FIELDKIT_BIN/vortex3d" -case "$full" > "$full/log"
"$FIELDKIT_BIN/vortex3d" -case "$part" --controlDict.startFrom=latestTime > "$part/log2"
grep -q '^Starting from time 0.3' "$part/log2" || fail "the restart did not start from 0.3"
for c in "$part" "$full"; do
  cmp -s "$FIELDKIT_SCRATCH/wisdom.first" "$c/$wisdom" || fail "$c/$wisdom changed: it replanned"
done
[ "$(stat -c '%i %.9Y' "$part/$wisdom")" = "$stamp" ] || fail "the restart rewrote $wisdom"
echo "restart and uninterrupted run reused $wisdom unchanged"

/usr/bin/python3 - "$full" "$part" <<'PY'
import sys, h5py, numpy as np
full, part = sys.argv[1], sys.argv[2]
bad = 0
with h5py.File(f"{full}/0.6/fields.h5", "r") as a, h5py.File(f"{part}/0.6/fields.h5", "r") as b:
    if sorted(a) != sorted(b):
        print("datasets differ:", sorted(a), sorted(b)); sys.exit(1)
    for key in a:
        x, y = a[key][...], b[key][...]
        same = np.array_equal(x, y)
        print(f"fields.h5 {key}:",
              "identical" if same else f"DIFFERENT, max |diff| = {np.max(np.abs(x - y)):g}")
        bad += not same
csv = [open(f"{c}/postProcessing/diagnostics.csv").read() for c in (full, part)]
print("diagnostics.csv:", "identical" if csv[0] == csv[1] else "DIFFERENT")
bad += csv[0] != csv[1]
sys.exit(1 if bad else 0)
PY
