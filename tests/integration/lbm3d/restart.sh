#!/bin/bash
# A run restarted from a written time continues bit-identically: the populations f, rho and U
# of the last time and the diagnostics/forces rows equal those of an uninterrupted run.
# Usage: restart.sh [twoLattice|inPlace] (the streaming of the uninterrupted run). 21 steps per
# write, so the restart time 0.15 is an odd step: an in-place run restarts from the state its
# odd (shifted) storage held, and begins again with an even step. The files hold the physical
# populations in natural order, so a restart with the other streaming continues bit-identically
# too (both streamings compute the same values, tests/unit/test_lbm.cpp LbmStreaming).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
streaming=${1:-twoLattice}
other=$([ "$streaming" = inPlace ] && echo twoLattice || echo inPlace)
rm -rf "$FIELDKIT_SCRATCH" && mkdir -p "$FIELDKIT_SCRATCH" && cd "$FIELDKIT_SCRATCH"
/usr/bin/python3 "$here/make_case.py" full 16 1 0.01 0.2 0.05 0.002380952380952381 solid
"$FIELDKIT_BIN/lbm3d" -case full --lbm3dDict.streaming=$streaming > full.log
grep -q "MLUPS" full.log
grep -q "tau = " full.log
grep -q "Time = 0.15$" full.log
for run in restarted crossed; do
    cp -r full $run
    rm -rf $run/0.2
done
"$FIELDKIT_BIN/lbm3d" -case restarted --controlDict.startFrom=latestTime \
    --lbm3dDict.streaming=$streaming > restarted.log
"$FIELDKIT_BIN/lbm3d" -case crossed --controlDict.startFrom=latestTime \
    --lbm3dDict.streaming=$other > crossed.log
grep -q "Starting from time 0.15 (populations)" restarted.log
/usr/bin/python3 - <<'PY'
import h5py, numpy as np, sys
for run in ("restarted", "crossed"):
    a, b = h5py.File("full/0.2/fields.h5"), h5py.File(f"{run}/0.2/fields.h5")
    for name in ("f", "rho", "U", "stress", "solid"):
        x, y = a[name][...], b[name][...]
        if x.dtype != y.dtype or x.shape != y.shape or x.tobytes() != y.tobytes():
            sys.exit(f"dataset {name} differs after the restart ({run})")
    assert a["f"].shape == (19, 16, 16, 16), a["f"].shape
    for csv in ("diagnostics.csv", "forces.csv"):
        if open(f"full/postProcessing/{csv}").read() != open(f"{run}/postProcessing/{csv}").read():
            sys.exit(f"{csv} differs after the restart ({run})")
rows = [l for l in open("full/postProcessing/forces.csv") if not l.startswith("#")]
assert rows[0].strip() == "time,Fx,Fy,Fz,Cd", rows[0]
print("restart bit-identical, also with the other streaming")
PY
