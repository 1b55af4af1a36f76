#!/usr/bin/env bash
# SIGTERM and SIGINT finish the current step, write the current time and exit 0 (OpenFOAM's
# writeNow); SIGKILL at random moments (also during writes) never leaves a partial time
# directory, and a restart from the latest time then reproduces the uninterrupted run bit for bit.
source "$FIELDKIT_SOURCE/tests/integration/pic3d/common.sh"
two_pi=6.283185307179586
make() {
  new_case "$1" "32 32 1" "$two_pi $two_pi $(awk "BEGIN { print $two_pi / 32 }")"
  sed -i 's/^endTime = .*/endTime = 3/; s/^writeInterval = .*/writeInterval = 0.1/; s/^deltaT = .*/deltaT = 0.02/' \
    "$1/system/controlDict"
  echo "startFrom = latestTime" >> "$1/system/controlDict"
  printf 'transfer = apic\nparticlesPerCell = 4\n' > "$1/system/pic3dDict"
  printf '[initial]\ntype = taylorGreen2D\n' > "$1/system/setFieldsDict"
  setFields -case "$1" > "$1/log.setFields"
}

for sig in TERM INT; do
  dir="$FIELDKIT_SCRATCH/signal_$sig"
  make "$dir"
  sed -i 's/^endTime = .*/endTime = 1000/' "$dir/system/controlDict"
  pic3d -case "$dir" > "$dir/log.pic3d" 2>&1 &
  pid=$!
  sleep 2
  kill -s "$sig" "$pid"
  rc=0; wait "$pid" || rc=$?
  [ "$rc" -eq 0 ] || { echo "FAIL: SIG$sig: exit status $rc"; exit 1; }
  grep -q "Stopped by signal" "$dir/log.pic3d" || { echo "FAIL: SIG$sig: no stop line in the log"; exit 1; }
  latest=$(ls "$dir" | grep -E '^[0-9.e+-]+$' | sort -g | tail -1)
  last_row=$(tail -1 "$dir/postProcessing/diagnostics.csv" | cut -d, -f1)
  $PY -c "import sys; sys.exit(0 if abs(float('$latest') - float('$last_row')) < 1e-5 * max(1, float('$latest')) else 1)" ||
    { echo "FAIL: SIG$sig: latest time $latest is not the last diagnostics row $last_row"; exit 1; }
  echo "SIG$sig: exit 0, wrote time $latest"
done

full="$FIELDKIT_SCRATCH/kill_full" killed="$FIELDKIT_SCRATCH/kill_killed"
make "$full"; make "$killed"
pic3d -case "$full" > "$full/log.pic3d"
RANDOM=7
for n in $(seq 1 10); do
  pic3d -case "$killed" > "$killed/log.pic3d.$n" 2>&1 &
  pid=$!
  sleep "0.$((RANDOM % 9 + 1))"
  kill -KILL "$pid" 2> /dev/null || true
  wait "$pid" 2> /dev/null || true
  $PY - "$killed" <<'PYEOF' || exit 1
import sys, os, h5py
case = sys.argv[1]
for t in (d for d in os.listdir(case) if d[0].isdigit()):
    for name in ("fields.h5", "particles.h5"):
        path = f"{case}/{t}/{name}"
        if not os.path.exists(path):
            print(f"FAIL: time {t} lacks {name}"); sys.exit(1)
        with h5py.File(path) as f:
            for ds in f: f[ds][()]
PYEOF
done
pic3d -case "$killed" > "$killed/log.pic3d.final"
$PY - "$full" "$killed" <<'PYEOF'
import sys, os, h5py
full, killed = sys.argv[1], sys.argv[2]
times = sorted((d for d in os.listdir(full) if d[0].isdigit()), key=float)
assert sorted((d for d in os.listdir(killed) if d[0].isdigit()), key=float) == times, "different time directories"
for t in times:
    for name in ("fields.h5", "particles.h5"):
        with h5py.File(f"{full}/{t}/{name}") as a, h5py.File(f"{killed}/{t}/{name}") as b:
            for ds in a:
                assert a[ds][()].tobytes() == b[ds][()].tobytes(), f"{t}/{name}:{ds} differs"
rows = lambda c: [l for l in open(f"{c}/postProcessing/diagnostics.csv") if not l.startswith("#")]
assert rows(full) == rows(killed), "diagnostics.csv differs"
leftovers = [d for d in os.listdir(killed) if d.startswith(".")]
print(f"10 kills: {len(times)} times identical to the uninterrupted run; hidden leftovers now: {leftovers}")
PYEOF
