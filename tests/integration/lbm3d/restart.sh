#!/bin/bash
# A run restarted from a written time continues bit-identically: the populations f, rho and U
# of the last time and the diagnostics/forces rows equal those of an uninterrupted run.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$FIELDKIT_SCRATCH" && mkdir -p "$FIELDKIT_SCRATCH" && cd "$FIELDKIT_SCRATCH"
/usr/bin/python3 "$here/make_case.py" full 16 1 0.01 0.2 0.05 0.0025 solid
"$FIELDKIT_BIN/lbm3d" -case full > full.log
grep -q "MLUPS" full.log
grep -q "tau = " full.log
cp -r full restarted
rm -rf restarted/0.15 restarted/0.2
"$FIELDKIT_BIN/lbm3d" -case restarted --controlDict.startFrom=latestTime > restarted.log
/usr/bin/python3 - <<'PY'
import h5py, numpy as np, sys
a, b = h5py.File("full/0.2/fields.h5"), h5py.File("restarted/0.2/fields.h5")
for name in ("f", "rho", "U", "stress", "solid"):
    x, y = a[name][...], b[name][...]
    if x.dtype != y.dtype or x.shape != y.shape or x.tobytes() != y.tobytes():
        sys.exit(f"dataset {name} differs after the restart")
assert a["f"].shape == (19, 16, 16, 16), a["f"].shape
for csv in ("diagnostics.csv", "forces.csv"):
    if open(f"full/postProcessing/{csv}").read() != open(f"restarted/postProcessing/{csv}").read():
        sys.exit(f"{csv} differs after the restart")
rows = [l for l in open("full/postProcessing/forces.csv") if not l.startswith("#")]
assert rows[0].strip() == "time,Fx,Fy,Fz,Cd", rows[0]
print("restart bit-identical")
PY
