#!/bin/bash
# A parallel lbm3d run restarts on another number of ranks bit-identically (issue 8): the walls
# case of lbm3d_make_case.py written by 2 ranks to step 15 (an odd step, for in-place streaming
# the shifted storage) and continued on 3 ranks gives the uninterrupted serial run's fields.h5
# bit for bit, and the serial utilities' fieldDiagnostics reads it. A bad density in the last
# rank's slab only is the serial run's one InputError line on 3 ranks (checks combined over the
# ranks), exit 1, no MPI_Abort.
# Usage: lbm3d_parallel_restart.sh MPIEXEC STREAMING
set -euo pipefail
mpiexec=$1
streaming=$2
here="$FIELDKIT_SOURCE/tests/integration/mpi"
mpirun() { "$mpiexec" --allow-run-as-root --oversubscribe -np "$@"; }
rm -rf "$FIELDKIT_SCRATCH" && mkdir -p "$FIELDKIT_SCRATCH" && cd "$FIELDKIT_SCRATCH"
for dir in serial restarted; do /usr/bin/python3 "$here/lbm3d_make_case.py" $dir walls; done
"$FIELDKIT_BIN/lbm3d" -case serial --lbm3dDict.streaming=$streaming > serial/log
half=$(/usr/bin/python3 -c "print(15 * 5 / 128)")
mpirun 2 "$FIELDKIT_BIN/lbm3d" -case restarted -parallel --lbm3dDict.streaming=$streaming \
    --controlDict.endTime=$half > restarted/log1
mpirun 3 "$FIELDKIT_BIN/lbm3d" -case restarted -parallel --lbm3dDict.streaming=$streaming \
    --controlDict.startFrom=latestTime > restarted/log2
grep -q "Starting from time 0.585938 (populations)" restarted/log2
grep -q "nProcs : 3 rank" restarted/log2
/usr/bin/python3 "$here/lbm3d_compare_runs.py" serial restarted
"$FIELDKIT_BIN/fieldDiagnostics" -case restarted > /dev/null
echo "written by 2 ranks, restarted on 3: bit-identical to the serial run"

/usr/bin/python3 "$here/lbm3d_make_case.py" bad walls
/usr/bin/python3 -c "
import h5py, numpy as np
rho = np.ones((13, 12, 16))
rho[12, 3, 3] = -2.5  # plane 12: the last of 3 ranks' slabs (5 + 5 + 3 planes)
h5py.File('bad/0/fields.h5', 'a').create_dataset('rho', data=rho)"
status=0
mpirun 3 "$FIELDKIT_BIN/lbm3d" -case bad -parallel > bad/log 2> bad/err || status=$?
expected="lbm3d: error: bad/0/fields.h5: dataset 'rho' holds -2.500000; expected densities > 0"
if [ "$status" != 1 ] || [ "$(grep -c "error:" bad/err)" != 1 ] ||
    ! grep -qF "$expected" bad/err || grep -q "MPI_Abort" bad/err; then
    echo "bad density on the last rank: exit $status, stderr:" && cat bad/err && exit 1
fi
echo "bad density on the last rank: one InputError line, exit 1"
