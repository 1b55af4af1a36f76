#!/usr/bin/env bash
# Regression for the fuzzer's finds (tests/fuzz/libhdf5_crashes/): a damaged variable-length
# 'solver' attribute crashed (SIGSEGV) or hung libhdf5 inside H5Aread. Every binary that reads a
# fields.h5 must now finish within its time limit, by no signal.
set -uo pipefail
: "${FIELDKIT_BIN:?}" "${FIELDKIT_SOURCE:?}" "${FIELDKIT_SCRATCH:?}"
status=0
for input in "$FIELDKIT_SOURCE"/tests/fuzz/libhdf5_crashes/*.h5; do
  for app in fieldDiagnostics toVTK lbm3d; do
    case_dir="$FIELDKIT_SCRATCH/$(basename "$input" .h5)_$app"
    rm -rf "$case_dir" && mkdir -p "$case_dir/system" "$case_dir/0" "$case_dir/constant"
    printf 'application = lbm3d\nendTime = 1\ndeltaT = 0.1\nwriteInterval = 1\n' > "$case_dir/system/controlDict"
    printf 'cells = 8 8 8\nlength = 1 1 1\n' > "$case_dir/system/meshDict"
    printf 'nu = 0.01\n' > "$case_dir/constant/physicalProperties"
    cp "$input" "$case_dir/0/fields.h5"
    timeout 60 "$FIELDKIT_BIN/$app" -case "$case_dir" > "$case_dir/log" 2>&1
    rc=$?
    if [ "$rc" -ge 124 ]; then
      echo "FAIL: $app on $(basename "$input"): exit status $rc (signal or time-out)"
      status=1
    else
      echo "$app on $(basename "$input"): exit status $rc"
    fi
  done
done
exit $status
