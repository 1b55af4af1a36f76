#!/bin/bash
# lbm3d with -parallel (issue 8) gives the serial run's populations, rho, U and stress bit for
# bit, on 1, 2 and 3 ranks (uneven slabs of 13 planes), with walls and a moving lid on the z
# faces and with a periodic z axis, an obstacle across slab faces (across the periodic z face in
# the periodic case) and a body force; diagnostics.csv and forces.csv (sums over the ranks)
# equal the serial rows to round-off (lbm3d_compare_runs.py).
# Both cases again with interpolated bounce-back on the obstacle (obstacleBoundary bouzidi, FP64,
# 3 ranks): its links read populations that the halo exchange brings.
# Also the walls case with 5 planes on 3 ranks (slabs 2 + 2 + 1: a slab of one plane that is
# also the moving lid's).
# Usage: lbm3d_parallel_bit_identical.sh MPIEXEC STREAMING (twoLattice: FP64 on 1, 2 and 3
# ranks; inPlace: FP64 on 2 and 3; both: FP32 on 3).
set -euo pipefail
mpiexec=$1
streaming=$2
here="$FIELDKIT_SOURCE/tests/integration/mpi"
mpirun() { "$mpiexec" --allow-run-as-root --oversubscribe -np "$@"; }
rm -rf "$FIELDKIT_SCRATCH" && mkdir -p "$FIELDKIT_SCRATCH" && cd "$FIELDKIT_SCRATCH"
run() { # case precision ranks (0: serial) [obstacleBoundary]
    local dir=$1 precision=$2 ranks=$3 obstacle=${4:-halfwayBounceBack}
    local options="--lbm3dDict.streaming=$streaming --lbm3dDict.precision=$precision"
    options="$options --lbm3dDict.obstacleBoundary=$obstacle"
    if [ "$ranks" = 0 ]; then
        "$FIELDKIT_BIN/lbm3d" -case "$dir" $options > "$dir/log"
    else
        mpirun "$ranks" "$FIELDKIT_BIN/lbm3d" -case "$dir" -parallel $options > "$dir/log"
        grep -q "nProcs : $ranks rank" "$dir/log"
        grep -q "MLUPS" "$dir/log"
    fi
}
for variant in walls periodic; do
    for precision in double float; do
        ranks=3
        [ "$precision" = double ] && ranks="2 3"
        [ "$streaming" = twoLattice ] && [ "$precision" = double ] && ranks="1 2 3"
        serial="$variant-$precision-serial"
        /usr/bin/python3 "$here/lbm3d_make_case.py" "$serial" "$variant"
        run "$serial" "$precision" 0
        for n in $ranks; do
            dir="$variant-$precision-np$n"
            /usr/bin/python3 "$here/lbm3d_make_case.py" "$dir" "$variant"
            run "$dir" "$precision" "$n"
            echo "== $variant, $streaming, $precision, $n ranks"
            /usr/bin/python3 "$here/lbm3d_compare_runs.py" "$serial" "$dir"
        done
    done
done
for variant in walls periodic; do
    serial="$variant-bouzidi-serial"
    dir="$variant-bouzidi-np3"
    for d in $serial $dir; do /usr/bin/python3 "$here/lbm3d_make_case.py" $d $variant; done
    run $serial double 0 bouzidi
    run $dir double 3 bouzidi
    grep -q "Obstacles: interpolated bounce-back" "$dir/log"
    echo "== $variant, $streaming, double, bouzidi, 3 ranks"
    /usr/bin/python3 "$here/lbm3d_compare_runs.py" $serial $dir
done
serial=thin-serial
dir=thin-np3
for d in $serial $dir; do /usr/bin/python3 "$here/lbm3d_make_case.py" $d walls 5; done
run $serial double 0
run $dir double 3
echo "== walls, 5 planes, $streaming, double, 3 ranks (2 + 2 + 1 planes)"
/usr/bin/python3 "$here/lbm3d_compare_runs.py" $serial $dir
