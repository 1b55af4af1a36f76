# SIGTERM during a 2-rank -parallel run (issue 8), in its two forms:
#  - to one rank only (as a scheduler's signal that reaches the tasks at different instants):
#    the ranks combine their stop flags once per step, so both stop after the same step, write
#    that one time together and exit 0, and so mpirun exits 0;
#  - to mpirun, which forwards it to every rank: the same one consistent time is written (Open
#    MPI's mpirun reports its own signal with exit status 1 even though the ranks exit 0, so
#    the status is not checked; the log's "End" is rank 0's last line).
# Either way the time directory is complete (no temporary left), its fields.h5 holds the time
# and step of its name and the solver's datasets (pic3d: and particles.h5 the same time and
# step), and diagnostics.csv ends at that time.
# Args: mpiexec solver (vortex3d: a ring, method covector; lbm3d: lbm3d_make_case.py's walls case;
# pic3d: APIC on the 3D Taylor-Green vortex, 16^3 cells).
set -eu
mpiexec=$1
solver=$2
here="$FIELDKIT_SOURCE/tests/integration/mpi"
makeSolverCase() { # $1: case directory; a run far longer than the test waits
    case $solver in
    vortex3d)
        source "$FIELDKIT_SOURCE/tests/integration/vortex3d/makeCase.sh"
        makeCase "$1" "24 24 24" "8 8 8" 0.001 1000 1000 vortexRing '[ring.main]' \
            'radius = 1.5' 'delta = 0.5' 'circulation = 8' 'centre = 4 4 3' 'axis = 0 0 1'
        printf 'method = covector\ndiagnosticsInterval = 1\n' > "$1/system/vortex3dDict"
        datasets="U omega Uprevious" ;;
    lbm3d)
        rm -rf "$1"
        /usr/bin/python3 "$here/lbm3d_make_case.py" "$1" walls
        overrides="--controlDict.endTime=1e6 --controlDict.writeInterval=1e6"
        overrides="$overrides --lbm3dDict.diagnosticsInterval=1"
        datasets="U rho f" ;;
    pic3d)
        rm -rf "$1"
        mkdir -p "$1/system" "$1/constant"
        printf 'application = pic3d\nendTime = 1000\ndeltaT = 1\nmaxCo = 0.5\nwriteInterval = 1000\nfftwPlanner = estimate\n' \
            > "$1/system/controlDict"
        printf 'cells = 16 16 16\nlength = 6.283185307179586 6.283185307179586 6.283185307179586\n' \
            > "$1/system/meshDict"
        printf 'nu = 0.01\n' > "$1/constant/physicalProperties"
        printf 'transfer = apic\ndiagnosticsInterval = 1\n' > "$1/system/pic3dDict"
        printf '[initial]\ntype = taylorGreen3D\nU0 = 1\n' > "$1/system/setFieldsDict"
        "$FIELDKIT_BIN/setFields" -case "$1" > "$1/setFields.log"
        datasets="U p" ;;
    esac
}
run() { # $1: case, $2: rank | mpirun
dir="$FIELDKIT_SCRATCH/$1"
overrides=""
makeSolverCase "$dir"
# shellcheck disable=SC2086
"$mpiexec" --allow-run-as-root --oversubscribe -np 2 "$FIELDKIT_BIN/$solver" -case "$dir" \
    -parallel $overrides > "$dir/log" 2> "$dir/err" &
pid=$!
# Wait until the ranks are stepping (diagnostics rows after the initial one), then signal.
for _ in $(seq 1 300); do
    rows=$(grep -vc '^#' "$dir/postProcessing/diagnostics.csv" 2> /dev/null || true)
    [ "${rows:-0}" -ge 4 ] && break
    sleep 0.1
done
if [ "$2" = rank ]; then
    kill -TERM "$(pgrep -P "$pid" | tail -1)" # the last rank only
else
    kill -TERM "$pid"
fi
rc=0
wait "$pid" || rc=$?
cat "$dir/err"
echo "$solver, SIGTERM to $2: mpirun exit status $rc"
[ "$2" = mpirun ] || [ "$rc" -eq 0 ]
grep -q "Stopped by signal: wrote time" "$dir/log"
tail -1 "$dir/log" | grep -q End
/usr/bin/python3 - "$dir" "$datasets" <<'PY'
import os, sys
import h5py
case, datasets = sys.argv[1], set(sys.argv[2].split())
times = sorted(t for t in os.listdir(case) if t[0].isdigit())
hidden = [t for t in os.listdir(case) if t.startswith(".")]
print("time directories:", times, "hidden:", hidden)
assert len(times) == 2 and times[0] == "0", "expected time 0 and exactly one written time"
assert not hidden, "a temporary was left behind"
with h5py.File(f"{case}/{times[1]}/fields.h5", "r") as f:
    t, step = float(f.attrs["time"]), int(f.attrs["step"])
    assert datasets <= set(f.keys()), f"{sorted(f.keys())} lacks some of {sorted(datasets)}"
assert f"{t:.6g}" == times[1], f"fields.h5 time {t} in {times[1]}"  # timePrecision 6
if os.path.exists(f"{case}/{times[1]}/particles.h5"):
    with h5py.File(f"{case}/{times[1]}/particles.h5", "r") as f:
        assert (float(f.attrs["time"]), int(f.attrs["step"])) == (t, step), "particles.h5 time"
rows = [l for l in open(f"{case}/postProcessing/diagnostics.csv") if not l[0] in "#t"]
last = float(rows[-1].split(",")[0])
print(f"stopped at time {t} (step {step}); last diagnostics row at {last}")
assert step > 0 and abs(last - t) <= 1e-9 * max(1.0, t)
PY
}
run "${solver}_sigtermRank" rank
run "${solver}_sigtermMpirun" mpirun
