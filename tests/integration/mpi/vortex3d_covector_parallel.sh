# vortex3d method = covector with -parallel (issue 8): a vortex ring at 24³ (it crosses slab
# faces along z) run serially and under mpirun on 1, 2 and 3 ranks; a run written by 2 ranks
# restarted on 3; the serial utilities on the parallel output. U, omega, Uprevious at the last
# time and every diagnostics.csv column must equal the serial run's to round-off.
#
# Tolerance: the runs differ only in the order of floating-point operations (FFTW-MPI's
# factorisation, the slab interpolation's unwrapped z coordinate, the ranks' partial sums), each
# transform adding O(ε log2 N) relative error: the tolerance is ε log2(N) × 17 transforms per
# step × the number of steps (2.2e-16 × 14.3 × 17 × steps).
# Args: mpiexec.
set -eu
mpiexec=$1
source "$FIELDKIT_SOURCE/tests/integration/vortex3d/makeCase.sh"
compare="/usr/bin/python3 $FIELDKIT_SOURCE/tests/integration/mpi/compare_runs.py"
mpirun() { "$mpiexec" --allow-run-as-root --oversubscribe -np "$@"; }
serial="$FIELDKIT_SCRATCH/serial"
makeCase "$serial" "24 24 24" "8 8 8" 0.001 0.8 0.4 vortexRing \
    '[ring.main]' 'radius = 1.5' 'delta = 0.5' 'circulation = 8' 'centre = 4 4 3' 'axis = 0 0 1'
printf 'method = covector\ndiagnosticsInterval = 1\n' > "$serial/system/vortex3dDict"
fresh() { rm -rf "$1" && cp -r "$serial" "$1"; }
for n in 1 2 3; do fresh "$FIELDKIT_SCRATCH/np$n"; done
fresh "$FIELDKIT_SCRATCH/restart"
"$FIELDKIT_BIN/vortex3d" -case "$serial" > "$serial/log"
last=$(ls "$serial" | grep -E '^[0-9.]+$' | sort -g | tail -1)
steps=$(/usr/bin/python3 -c "import h5py; print(h5py.File('$serial/$last/fields.h5')['/'].attrs['step'])")
tol=$(/usr/bin/python3 -c "import math; print(2.2e-16 * math.log2(24**3) * 17 * $steps)")
echo "last time $last, $steps steps, tolerance $tol"

for n in 1 2 3; do
    dir="$FIELDKIT_SCRATCH/np$n"
    mpirun "$n" "$FIELDKIT_BIN/vortex3d" -case "$dir" -parallel > "$dir/log"
    grep -q "nProcs : $n rank" "$dir/log"
    echo "== $n ranks"
    $compare "$serial" "$dir" "$last" "$tol"
done

echo "== written by 2 ranks to time 0.4, restarted on 3"
dir="$FIELDKIT_SCRATCH/restart"
mpirun 2 "$FIELDKIT_BIN/vortex3d" -case "$dir" -parallel --controlDict.endTime=0.4 > "$dir/log1"
mpirun 3 "$FIELDKIT_BIN/vortex3d" -case "$dir" -parallel --controlDict.startFrom=latestTime \
    > "$dir/log2"
grep -q "Starting from time 0.4 " "$dir/log2"
$compare "$serial" "$dir" "$last" "$tol"

echo "== the serial utilities read the output of 3 ranks"
dir="$FIELDKIT_SCRATCH/np3"
"$FIELDKIT_BIN/fieldDiagnostics" -case "$dir" > /dev/null
"$FIELDKIT_BIN/fieldDiagnostics" -case "$serial" > /dev/null
"$FIELDKIT_BIN/toVTK" -case "$dir" > /dev/null
/usr/bin/python3 - "$serial" "$dir" "$tol" <<'PY'
import csv, glob, sys
import numpy as np
serial, parallel, tol = sys.argv[1], sys.argv[2], float(sys.argv[3])
def table(case):
    with open(f"{case}/postProcessing/fieldDiagnostics.csv") as f:
        r = list(csv.reader(l for l in f if not l.startswith("#")))
    return r[0], np.array([[float(v) for v in row] for row in r[1:]])
(ha, a), (hb, b) = table(serial), table(parallel)
assert ha == hb and a.shape == b.shape, "fieldDiagnostics: different columns or times"
e = ha.index("kineticEnergy")
d = np.max(np.abs(a[:, e] - b[:, e])) / np.max(np.abs(a[:, e]))
print(f"fieldDiagnostics kineticEnergy: relative difference {d:.3g}")
vtk = glob.glob(f"{parallel}/VTK/**/*.vt*", recursive=True)
print(f"toVTK: {len(vtk)} files")
sys.exit(0 if d <= tol and vtk else 1)
PY
