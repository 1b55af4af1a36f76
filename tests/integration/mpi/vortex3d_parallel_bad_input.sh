# vortex3d -parallel refuses what it does not support with one clear line, and every rank ends
# (an error checked alike on every rank exits 1 without MPI_Abort and without a hang):
# more ranks than z-planes; and -parallel without mpirun still runs (1 rank), vic and covector.
# Args: mpiexec.
set -eu
mpiexec=$1
source "$FIELDKIT_SOURCE/tests/integration/vortex3d/makeCase.sh"
dir="$FIELDKIT_SCRATCH/bad"
makeCase "$dir" "8 8 8" "$TWO_PI $TWO_PI $TWO_PI" 0.01 0.2 0.1 taylorGreen3D
expectError() { # $1: ranks, $2: text the one error line must hold, then overrides
    local n=$1 text=$2
    shift 2
    rc=0
    timeout 60 "$mpiexec" --allow-run-as-root --oversubscribe -np "$n" "$FIELDKIT_BIN/vortex3d" \
        -case "$dir" -parallel "$@" > "$dir/log" 2> "$dir/err" || rc=$?
    echo "np $n $*: exit $rc: $(grep vortex3d: "$dir/err")"
    [ "$rc" -eq 1 ] # not 124 (a hang) nor an abort's status
    [ "$(grep -c 'vortex3d: error' "$dir/err")" -eq 1 ]
    grep -q "$text" "$dir/err"
    ! grep -q MPI_ABORT "$dir/err"
}
printf 'method = vic\n' > "$dir/system/vortex3dDict"
"$FIELDKIT_BIN/vortex3d" -case "$dir" -parallel > "$dir/log"
grep -q "nProcs : 1 rank" "$dir/log"
echo "method = vic with -parallel without mpirun: ran on 1 rank"
rm -rf "$dir"/0.* "$dir"/[1-9]*
printf 'method = covector\n' > "$dir/system/vortex3dDict"
# 3 ranks on 2 planes: FFTW-MPI's blocks leave a rank empty.
expectError 3 "cells" --meshDict.cells="8 8 2"
# -parallel without mpirun: MPI as a singleton, one rank.
"$FIELDKIT_BIN/vortex3d" -case "$dir" -parallel > "$dir/log"
grep -q "nProcs : 1 rank" "$dir/log"
echo "-parallel without mpirun: ran on 1 rank"
