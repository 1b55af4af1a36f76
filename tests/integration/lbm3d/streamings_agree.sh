#!/bin/bash
# The two streamings compute the same values (tests/unit/test_lbm.cpp LbmStreaming), also
# through the solver and with threads: a lid-driven cube with an obstacle block, 40^3 (rows of
# 40 nodes and spans of 10 and 20 beside the block, so whole and partial packs), 42 steps,
# two lattices on one thread against in place on two threads: f, rho, U, stress and the
# diagnostics and forces rows agree bit for bit, and the in-place run holds half the memory.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$FIELDKIT_SCRATCH" && mkdir -p "$FIELDKIT_SCRATCH" && cd "$FIELDKIT_SCRATCH"
/usr/bin/python3 "$here/make_case.py" two 40 1 0.01 0.05 0.05 0.00119047619047619 solid
cp -r two aa
OMP_NUM_THREADS=1 "$FIELDKIT_BIN/lbm3d" -case two --lbm3dDict.streaming=twoLattice > two.log
OMP_NUM_THREADS=2 "$FIELDKIT_BIN/lbm3d" -case aa --lbm3dDict.streaming=inPlace > aa.log
grep -q "in-place (AA) streaming" aa.log
/usr/bin/python3 - <<'PY'
import h5py, re, sys
a, b = h5py.File("two/0.05/fields.h5"), h5py.File("aa/0.05/fields.h5")
for name in ("f", "rho", "U", "stress"):
    if a[name][...].tobytes() != b[name][...].tobytes():
        sys.exit(f"dataset {name} differs between the streamings")
for csv in ("diagnostics.csv", "forces.csv"):
    if open(f"two/postProcessing/{csv}").read() != open(f"aa/postProcessing/{csv}").read():
        sys.exit(f"{csv} differs between the streamings")
mib = [float(re.search(r"Populations take ([0-9.e+]+) MiB", open(f).read()).group(1))
       for f in ("two.log", "aa.log")]
if abs(mib[1] * 2 - mib[0]) > 1e-9 * mib[0]:
    sys.exit(f"in-place populations take {mib[1]} MiB, two lattices {mib[0]}: expected half")
print("streamings agree bit for bit")
PY
