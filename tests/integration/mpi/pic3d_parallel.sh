# pic3d with -parallel (issue 8): a random solenoidal flow with a uniform z drift on 16 x 16 x 15
# cells (15 planes: slabs of 8 + 7 on 2 ranks, 5 + 5 + 5 on 3; the drift carries particles
# across the slab faces, the periodic one included), quadratic kernel, 8 particles per cell,
# to t = 0.5 at maxCo = 0.5. Mode `ranks`: run serially and under mpirun on 1, 2 and 3 ranks;
# mode `restart`: written by 2 ranks to t = 0.25 and restarted on 3; mode `walls`: the same box
# closed by walls on all six faces, its y = max face a lid moving at (1, 0, 0.5) (no slip with
# nu > 0: the corners where the lid meets the z walls, across the slab axis, compose their
# mirrors as the serial run does), the cosine solve, 1, 2, 3 ranks. U and p, the particles as a
# set, and every diagnostics.csv column must equal the serial (uninterrupted) run's to round-off.
# Mode `obstacle`: a solid ball (radius 1.2, across the slab faces of 2 and 3 ranks) in the same
# box (mode `wallsObstacle`: in the closed box of mode walls), the multigrid solve to pressureTolerance 1e-10, 1, 2, 3 ranks against the serial run over
# its steps (at most 10) within 100 x pressureTolerance of each quantity's scale (issue 17: hypre's
# iterations are not the same arithmetic on every rank count); the particles by count (at that
# tolerance two particles' sorted x may swap), every particle outside the solid cells.
#
# Tolerance: the runs differ only in the order of floating-point operations: FFTW-MPI's
# factorisation (each transform O(eps log2 N) relative), the order particle contributions are
# added in (each rank's own particles, then the ghost planes folded in), and the ranks' partial
# sums. A step does 20 transforms (projection with pressure 7, viscous factor 6, the
# diagnostics' curl 6, one spare for the transfers' reordered sums), so the tolerance is
# eps log2(N) x 20 x steps (2.2e-16 x 11.9 x 20 x steps).
# Args: mpiexec TRANSFER ADVECTION NU MODE [SPLITTING] (e.g. flip rk2 0.02 ranks: rk2 samples the
# ghost-filled grid velocity, nu > 0 the spectral viscous factor). SPLITTING = reflection
# (METHODS 2a) does two projections and two viscous factors per step: 33 transforms, so the
# factor 20 becomes 40.
set -eu
mpiexec=$1 transfer=$2 advection=$3 nu=$4 mode=$5 splitting=${6:-firstOrder}
export PATH="$FIELDKIT_BIN:$PATH"
PY=/usr/bin/python3
compare="$PY $FIELDKIT_SOURCE/tests/integration/mpi/pic3d_compare.py"
mpirun() { "$mpiexec" --allow-run-as-root --oversubscribe -np "$@"; }

# make_case DIR TRANSFER ADVECTION NU
make_case() {
    local dir=$1
    rm -rf "$dir" && mkdir -p "$dir/system" "$dir/constant"
    printf 'application = pic3d\nendTime = 0.5\ndeltaT = 0.1\nmaxCo = 0.5\nwriteInterval = 0.25\n' > "$dir/system/controlDict"
    printf 'fftwPlanner = estimate\nstartFrom = latestTime\n' >> "$dir/system/controlDict"
    printf 'cells = 16 16 15\nlength = 6.283185307179586 6.283185307179586 5.890486225480862\n' \
        > "$dir/system/meshDict"
    printf 'nu = %s\n' "$4" > "$dir/constant/physicalProperties"
    printf 'transfer = %s\nkernel = quadratic\nparticlesPerCell = 8\nadvection = %s\n' "$2" "$3" \
        > "$dir/system/pic3dDict"
    # Only when asked: the default case stays the one older binaries read (scripts/compare-outputs).
    [ "$splitting" = firstOrder ] || printf 'splitting = %s\n' "$splitting" >> "$dir/system/pic3dDict"
    printf '[initial]\ntype = randomSolenoidal\nk0 = 2\nenergy = 0.5\nseed = 3\n' \
        > "$dir/system/setFieldsDict"
    setFields -case "$dir" > "$dir/log.setFields"
    # The uniform drift w = 0.8 (divergence-free) carries particles across the slab faces.
    $PY -c "import h5py; f = h5py.File('$dir/0/fields.h5', 'r+'); u = f['U']; a = u[...]; a[..., 2] += 0.8; u[...] = a"
}


serial="$FIELDKIT_SCRATCH/serial"
make_case "$serial" "$transfer" "$advection" "$nu"
if [ "$mode" = obstacle ] || [ "$mode" = wallsObstacle ]; then
    printf '[region.ball]\nshape = sphere\ncentre = 3.1 3.1 2.9\nradius = 1.2\nsolid = true\n' \
        >> "$serial/system/setFieldsDict"
    printf 'pressureTolerance = 1e-10\n' >> "$serial/system/pic3dDict"
    sed -i 's/^endTime = .*/endTime = 0.3/; s/^writeInterval = .*/writeInterval = 0.3/' \
        "$serial/system/controlDict"
    setFields -case "$serial" > "$serial/log.setFields"
    $PY -c "import h5py; f = h5py.File('$serial/0/fields.h5', 'r+'); u = f['U']; a = u[...]; a[..., 2] += 0.8; a[f['solid'][...] == 1] = 0; u[...] = a"
fi
# The closed box after setFields (whose random field needs the periodic one): the first
# projection takes the start's flow through the walls away.
if [ "$mode" = walls ] || [ "$mode" = wallsObstacle ]; then
    printf '[boundary]\nxmin = wall\nxmax = wall\nymin = wall\nymax = movingWall\nzmin = wall\nzmax = wall\n[boundary.ymax]\nvelocity = 1 0 0.5\n' \
        >> "$serial/system/meshDict"
fi
fresh() { rm -rf "$1" && cp -r "$serial" "$1"; }
for n in 1 2 3; do fresh "$FIELDKIT_SCRATCH/np$n"; done
fresh "$FIELDKIT_SCRATCH/restart"
pic3d -case "$serial" > "$serial/log"
last=$(ls "$serial" | grep -E '^[0-9.]+$' | sort -g | tail -1)
steps=$($PY -c "import h5py; print(h5py.File('$serial/$last/fields.h5')['/'].attrs['step'])")
transforms=20
[ "$splitting" = reflection ] && transforms=40
tol=$($PY -c "import math; print(2.2e-16 * math.log2(16 * 16 * 15) * $transforms * $steps)")
if [ "$mode" = obstacle ] || [ "$mode" = wallsObstacle ]; then
    [ "$steps" -le 10 ] || { echo "FAIL: $steps steps; the comparison holds over at most 10"; exit 1; }
    tol=1e-8
    grep -q "Obstacles: .* solid cells" "$serial/log"
fi
echo "$transfer, advection $advection, nu $nu, $splitting: last time $last, $steps steps, tolerance $tol"

if [ "$mode" = obstacle ] || [ "$mode" = wallsObstacle ]; then
    for n in 1 2 3; do
        dir="$FIELDKIT_SCRATCH/np$n"
        mpirun "$n" pic3d -case "$dir" -parallel > "$dir/log"
        echo "== $n ranks, multigrid"
        $compare "$serial" "$dir" "$last" "$tol" countParticles
    done
    $PY - "$serial/$last" <<'PYEOF'
import sys, h5py, numpy as np
d = sys.argv[1]
with h5py.File(f"{d}/fields.h5") as f, h5py.File(f"{d}/particles.h5") as p:
    solid, x = f["solid"][...], p["x"][...]
    nz, ny, nx = solid.shape
    cell = np.floor(x / np.array([6.283185307179586 / nx, 6.283185307179586 / ny,
                                  5.890486225480862 / nz])).astype(int)
    inside = int(solid[cell[:, 2], cell[:, 1], cell[:, 0]].sum())
print(f"particles in solid cells: {inside} of {x.shape[0]}")
sys.exit(0 if inside == 0 else 1)
PYEOF
elif [ "$mode" = ranks ] || [ "$mode" = walls ]; then
    for n in 1 2 3; do
        dir="$FIELDKIT_SCRATCH/np$n"
        mpirun "$n" pic3d -case "$dir" -parallel > "$dir/log"
        grep -q "nProcs : $n rank" "$dir/log"
        echo "== $n ranks"
        $compare "$serial" "$dir" "$last" "$tol"
    done
else
    echo "== written by 2 ranks to time 0.25, restarted on 3"
    dir="$FIELDKIT_SCRATCH/restart"
    mpirun 2 pic3d -case "$dir" -parallel --controlDict.endTime=0.25 > "$dir/log1"
    mpirun 3 pic3d -case "$dir" -parallel > "$dir/log2"
    grep -q "Starting from time 0.25 " "$dir/log2"
    $compare "$serial" "$dir" "$last" "$tol"
fi
