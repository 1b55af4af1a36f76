#!/bin/bash
# A run restarted from a written time continues bit-identically: the populations f, rho and U
# of the last time and the diagnostics/forces rows equal those of an uninterrupted run.
# Usage: restart.sh [twoLattice|inPlace] [double|float] [halfwayBounceBack|bouzidi] (the
# streaming of the uninterrupted run, the storage, the obstacle's boundary; float slots and
# dataset f hold f_q - w_q, attribute fHolds; bouzidi reads solidDistance from the restart time). 21 steps per
# write, so the restart time 0.15 is an odd step: an in-place run restarts from the state its
# odd (shifted) storage held, and begins again with an even step. The files hold the physical
# populations in natural order, so a restart with the other streaming continues bit-identically
# too (both streamings compute the same values, tests/unit/test_lbm.cpp LbmStreaming).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
streaming=${1:-twoLattice}
other=$([ "$streaming" = inPlace ] && echo twoLattice || echo inPlace)
precision=${2:-double}
obstacle=${3:-halfwayBounceBack}
rm -rf "$FIELDKIT_SCRATCH" && mkdir -p "$FIELDKIT_SCRATCH" && cd "$FIELDKIT_SCRATCH"
/usr/bin/python3 "$here/make_case.py" full 16 1 0.01 0.2 0.05 0.002380952380952381 solid
printf 'precision = %s\nobstacleBoundary = %s\n' "$precision" "$obstacle" >> full/system/lbm3dDict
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
if [ "$obstacle" = bouzidi ]; then
    grep -q "Obstacles: interpolated bounce-back" full.log
    grep -q "Obstacles: interpolated bounce-back" restarted.log
fi
/usr/bin/python3 - "$precision" "$obstacle" <<'PY'
import h5py, numpy as np, sys
precision, obstacle = sys.argv[1], sys.argv[2]
with h5py.File("full/0.2/fields.h5") as a:
    holds = a.attrs["fHolds"].decode() if isinstance(a.attrs["fHolds"], bytes) else a.attrs["fHolds"]
    assert holds == {"double": "f_q", "float": "f_q - w_q"}[precision], holds
    assert a["f"].dtype == {"double": np.float64, "float": np.float32}[precision], a["f"].dtype
    # What f holds, checked against rho: sum_q f_q = rho on fluid nodes (lattice density 1 at
    # rest, the physical rho of the case is rho0 = 1 times it).
    f = a["f"][...].astype(np.float64)
    if precision == "float":
        w = np.array([1 / 3] + [1 / 18] * 6 + [1 / 36] * 12)
        f += w[:, None, None, None]
    fluid = a["solid"][...][..., 0] == 0 if a["solid"].ndim == 4 else a["solid"][...] == 0
    assert np.max(np.abs(f.sum(axis=0) - a["rho"][...])[fluid]) < 1e-12, "sum f != rho"
for run in ("restarted", "crossed"):
    a, b = h5py.File("full/0.2/fields.h5"), h5py.File(f"{run}/0.2/fields.h5")
    names = ["f", "rho", "U", "stress", "solid"] + (["solidDistance"] if obstacle == "bouzidi" else [])
    for name in names:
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
