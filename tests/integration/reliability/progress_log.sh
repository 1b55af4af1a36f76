#!/usr/bin/env bash
# A redirected log shows progress between writes (issue 19): with stdout not a terminal, a
# "Progress:" line (step, time of endTime, seconds per step, time left) whenever
# controlDict.progressInterval seconds of wall time pass without a log line, each flushed. Here
# progressInterval is tiny, so every step between the writes prints one: their step numbers
# count up by one, their times grow to endTime, and they come before the write's "Time =" line.
# With the default (30 s) the short run prints none.
set -euo pipefail
: "${FIELDKIT_BIN:?}" "${FIELDKIT_SCRATCH:?}"
export PATH="$FIELDKIT_BIN:$PATH"
fail() { echo "FAIL: $*" >&2; exit 1; }
two_pi=6.283185307179586
make() {
  rm -rf "$1" && mkdir -p "$1/system" "$1/constant"
  printf 'application = pic3d\nendTime = 0.5\ndeltaT = 0.05\nwriteInterval = 0.5\nfftwPlanner = estimate\n%s' \
    "$2" > "$1/system/controlDict"
  printf 'cells = 16 16 1\nlength = %s %s %s\n' "$two_pi" "$two_pi" "$(awk "BEGIN { print $two_pi / 16 }")" \
    > "$1/system/meshDict"
  printf 'nu = 0\n' > "$1/constant/physicalProperties"
  printf 'transfer = apic\n' > "$1/system/pic3dDict"
  printf '[initial]\ntype = taylorGreen2D\n' > "$1/system/setFieldsDict"
  setFields -case "$1" > "$1/log.setFields"
}
often="$FIELDKIT_SCRATCH/often" quiet="$FIELDKIT_SCRATCH/quiet"
make "$often" "progressInterval = 1e-9
"
make "$quiet" ""
pic3d -case "$often" > "$often/log.pic3d"
pic3d -case "$quiet" > "$quiet/log.pic3d"
/usr/bin/python3 - "$often/log.pic3d" "$quiet/log.pic3d" <<'PYEOF'
import re, sys
often, quiet = (open(p).read().splitlines() for p in sys.argv[1:3])
pattern = re.compile(r"^Progress: step (\d+), time ([0-9.e+-]+) of 0.5, ([0-9.e+-]+) s per step(, about .* left)?$")
lines = [(i, pattern.match(l)) for i, l in enumerate(often) if l.startswith("Progress:")]
ok = True
if not lines or any(m is None for _, m in lines):
    print("FAIL: progress lines missing or malformed:", [often[i] for i, m in lines if m is None][:3]); ok = False
else:
    steps = [int(m.group(1)) for _, m in lines]
    times = [float(m.group(2)) for _, m in lines]
    first_write = next(i for i, l in enumerate(often) if l.startswith("Time = 0.5"))
    print(f"{len(lines)} progress lines, steps {steps[0]}..{steps[-1]}, times {times[0]}..{times[-1]}")
    if steps != list(range(1, len(steps) + 1)): print("FAIL: steps do not count up by one"); ok = False
    if any(b <= a for a, b in zip(times, times[1:])) or times[-1] > 0.5: print("FAIL: times do not grow to endTime"); ok = False
    if len(steps) != 9: print("FAIL: expected the 9 steps before the write (10 steps of 0.05)"); ok = False
    if not all(i < first_write for i, _ in lines): print("FAIL: a progress line after the write"); ok = False
    if any(m.group(4) is None for _, m in lines): print("FAIL: no time-left estimate"); ok = False
if any(l.startswith("Progress:") for l in quiet):
    print("FAIL: progress lines with the default interval on a run of a second"); ok = False
sys.exit(0 if ok else 1)
PYEOF
echo "progress_log: ok"
