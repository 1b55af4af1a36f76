#!/usr/bin/env bash
# A run stopped at a written time and restarted with startFrom = latestTime gives results
# bit-identical to the uninterrupted run: every dataset of fields.h5 and particles.h5, and every
# numeric column of postProcessing/diagnostics.csv. Usage: restart.sh TRANSFER [SPLITTING]
source "$(dirname "$0")/common.sh"
transfer=${1:-apic}
splitting=${2:-firstOrder}
two_pi=6.283185307179586
make() {
  new_case "$1" "32 32 1" "$two_pi $two_pi $(awk "BEGIN { print $two_pi / 32 }")"
  sed -i 's/^endTime = .*/endTime = 2/; s/^writeInterval = .*/writeInterval = 0.5/' "$1/system/controlDict"
  printf 'maxCo = 0.5\nstartFrom = latestTime\n' >> "$1/system/controlDict"
  printf 'nu = 0.01\n' > "$1/constant/physicalProperties"
  printf 'transfer = %s\nparticlesPerCell = 4\nadvection = rk2\nsplitting = %s\n' "$transfer" "$splitting" \
    > "$1/system/pic3dDict"
  printf '[initial]\ntype = taylorGreen2D\n' > "$1/system/setFieldsDict"
  setFields -case "$1" > "$1/log.setFields"
}
full="$FIELDKIT_SCRATCH/full" part="$FIELDKIT_SCRATCH/restarted"
make "$full"; make "$part"
pic3d -case "$full" > "$full/log.pic3d"
pic3d -case "$part" --controlDict.endTime=1 > "$part/log.pic3d.1"
pic3d -case "$part" > "$part/log.pic3d.2"
$PY - "$full" "$part" <<'PYEOF'
import sys, os, h5py, numpy as np
full, part = sys.argv[1], sys.argv[2]
times = sorted(d for d in os.listdir(full) if d[0].isdigit())
ok = True
for t in times:
    for name in ("fields.h5", "particles.h5"):
        with h5py.File(f"{full}/{t}/{name}") as a, h5py.File(f"{part}/{t}/{name}") as b:
            for ds in a:
                if a[ds][()].tobytes() != b[ds][()].tobytes():
                    print(f"FAIL: {t}/{name}:{ds} differs"); ok = False
def rows(case):
    return [l for l in open(f"{case}/postProcessing/diagnostics.csv") if not l.startswith("#")]
if rows(full) != rows(part):
    print(f"FAIL: diagnostics.csv differs ({len(rows(full))} vs {len(rows(part))} lines)"); ok = False
print(f"compared times {times}: {'identical' if ok else 'DIFFERENT'}")
sys.exit(0 if ok else 1)
PYEOF
