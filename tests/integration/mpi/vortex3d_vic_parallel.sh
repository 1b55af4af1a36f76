# vortex3d method = vic with -parallel (issue 8): a vortex ring at 24³ (it lies across the slab
# faces along z, so particles spread into, sample from and migrate across them) with spectral
# diffusion and remeshing every 3 steps, run serially and under mpirun on 1, 2 and 3 ranks; a
# run written by 2 ranks between remeshes restarted on 3; and a run without remeshing in which
# particles travel farther than the ghost planes reach (so they must migrate between ranks);
# PSE diffusion (nu = 0.01), whose particle pairs straddle the slab faces, serially and on 2
# and 3 ranks.
# U and omega at the last time, every diagnostics.csv column and the particles (remeshed at the
# last step, so in node order on every rank count) must equal the serial run's to round-off.
#
# Tolerance: the runs differ only in the order of floating-point operations (FFTW-MPI's
# factorisation, the spread sums across slab faces added by the owning rank, the unwrapped z
# coordinate of the slab stencils, the ranks' partial sums), each transform adding O(ε log2 N)
# relative error: ε log2(N) × 50 transforms per step (rk3: 3 velocity solves of 14, and the
# remesh's projection and solve, 20 every 3 steps) × the number of steps.
# Args: mpiexec.
set -eu
mpiexec=$1
source "$FIELDKIT_SOURCE/tests/integration/vortex3d/makeCase.sh"
compare="/usr/bin/python3 $FIELDKIT_SOURCE/tests/integration/mpi/compare_runs.py"
mpirun() { "$mpiexec" --allow-run-as-root --oversubscribe -np "$@"; }
serial="$FIELDKIT_SCRATCH/serial"
makeCase "$serial" "24 24 24" "8 8 8" 0.001 0.48 0.24 vortexRing \
    '[ring.main]' 'radius = 1.5' 'delta = 0.5' 'circulation = 8' 'centre = 4 4 3' 'axis = 0 0 1'
# A fixed step (12 steps, the last one a remesh) instead of maxCo.
printf 'application = vortex3d\nendTime = 0.48\ndeltaT = 0.04\nwriteInterval = 0.24\nfftwPlanner = estimate\n' \
    > "$serial/system/controlDict"
printf 'method = vic\ndiffusion = spectral\nremeshInterval = 3\ndiagnosticsInterval = 1\n' \
    > "$serial/system/vortex3dDict"
fresh() { rm -rf "$1" && cp -r "$serial" "$1"; }
for n in 1 2 3; do fresh "$FIELDKIT_SCRATCH/np$n"; done
for d in restart longSerial longNp3 pseSerial pseNp2 pseNp3; do fresh "$FIELDKIT_SCRATCH/$d"; done
"$FIELDKIT_BIN/vortex3d" -case "$serial" > "$serial/log"
last=$(ls "$serial" | grep -E '^[0-9.]+$' | sort -g | tail -1)
steps=$(/usr/bin/python3 -c "import h5py; print(h5py.File('$serial/$last/fields.h5')['/'].attrs['step'])")
[ "$last" = 0.48 ] && [ "$steps" -eq 12 ]
tol=$(/usr/bin/python3 -c "import math; print(2.2e-16 * math.log2(24**3) * 50 * $steps)")
echo "last time $last, $steps steps, tolerance $tol"

# The particles of two runs at the last time (both just remeshed: one per cell, node order).
compareParticles() {
    /usr/bin/python3 - "$serial/$last/particles.h5" "$1/$last/particles.h5" "$tol" <<'PY'
import sys
import h5py
import numpy as np
with h5py.File(sys.argv[1], "r") as a, h5py.File(sys.argv[2], "r") as b:
    worst = 0.0
    for name in ("x", "alpha", "v", "mass"):
        x, y = a[name][...], b[name][...]
        assert x.shape == y.shape, f"particles.h5 {name}: {x.shape} vs {y.shape}"
        d = float(np.max(np.abs(x - y))) / max(float(np.max(np.abs(x))), 1e-300)
        print(f"particles.h5 {name}: max |difference| / max |value| = {d:.3g}")
        worst = max(worst, d)
sys.exit(0 if worst <= float(sys.argv[3]) else 1)
PY
}

for n in 1 2 3; do
    dir="$FIELDKIT_SCRATCH/np$n"
    mpirun "$n" "$FIELDKIT_BIN/vortex3d" -case "$dir" -parallel > "$dir/log"
    grep -q "nProcs : $n rank" "$dir/log"
    echo "== $n ranks"
    $compare "$serial" "$dir" "$last" "$tol"
    compareParticles "$dir"
done

# Time 0.2 is step 5, between remeshes: the particles are off the lattice, in the order of the
# 2 ranks' migrations, and each of 3 ranks reads those of its slab.
echo "== written by 2 ranks to time 0.2 (between remeshes), restarted on 3"
dir="$FIELDKIT_SCRATCH/restart"
mpirun 2 "$FIELDKIT_BIN/vortex3d" -case "$dir" -parallel --controlDict.endTime=0.2 \
    --controlDict.writeInterval=0.2 > "$dir/log1"
mpirun 3 "$FIELDKIT_BIN/vortex3d" -case "$dir" -parallel --controlDict.startFrom=latestTime \
    > "$dir/log2"
grep -q "Starting from time 0.2 with the particles" "$dir/log2"
$compare "$serial" "$dir" "$last" "$tol"
compareParticles "$dir"

echo "== no remeshing over 24 steps (the ring moves about 3 cells): particles migrate"
long="--controlDict.endTime=0.96 --controlDict.writeInterval=0.96 --vortex3dDict.remeshInterval=1000"
"$FIELDKIT_BIN/vortex3d" -case "$FIELDKIT_SCRATCH/longSerial" $long > "$FIELDKIT_SCRATCH/longSerial/log"
mpirun 3 "$FIELDKIT_BIN/vortex3d" -case "$FIELDKIT_SCRATCH/longNp3" -parallel $long \
    > "$FIELDKIT_SCRATCH/longNp3/log"
longTol=$(/usr/bin/python3 -c "import math; print(2.2e-16 * math.log2(24**3) * 50 * 24)")
$compare "$FIELDKIT_SCRATCH/longSerial" "$FIELDKIT_SCRATCH/longNp3" 0.96 "$longTol"

echo "== diffusion = pse (the other ranks' particles within reach as a halo), 2 and 3 ranks"
# 3 steps (PSE's pair sums cost 10 times a step's FFTs here): off the lattice, then a remesh.
pse="--vortex3dDict.diffusion=pse --physicalProperties.nu=0.01 --controlDict.endTime=0.12"
pse="$pse --controlDict.writeInterval=0.12"
"$FIELDKIT_BIN/vortex3d" -case "$FIELDKIT_SCRATCH/pseSerial" $pse > "$FIELDKIT_SCRATCH/pseSerial/log"
for n in 2 3; do
    dir="$FIELDKIT_SCRATCH/pseNp$n"
    mpirun "$n" "$FIELDKIT_BIN/vortex3d" -case "$dir" -parallel $pse > "$dir/log"
    $compare "$FIELDKIT_SCRATCH/pseSerial" "$dir" 0.12 "$tol"
done
