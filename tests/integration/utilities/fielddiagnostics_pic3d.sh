#!/usr/bin/env bash
# fieldDiagnostics agrees with pic3d's in-run rows at the times pic3d wrote (1e-12 relative),
# for APIC (angular momentum with the affine part) and PIC, with the solver's FFTs planned by
# FFTW_ESTIMATE and FFTW_MEASURE (fieldDiagnostics plans by estimate: the curls then differ at
# round-off); the XDMF index pic3d wrote matches its HDF5 files.
source "$(dirname "$0")/common.sh"
for run in apic:estimate pic:measure; do
  transfer=${run%:*}
  $py "$here/make_case.py" $transfer --cells 16 16 16 --endTime 0.12 --deltaT 0.02 \
    --writeInterval 0.04 --transfer $transfer --fftwPlanner ${run#*:}
  "$FIELDKIT_BIN/pic3d" -case $transfer >log.pic3d.$transfer
  "$FIELDKIT_BIN/fieldDiagnostics" -case $transfer >log.fieldDiagnostics.$transfer
  $py "$here/compare_diagnostics.py" $transfer --after 0 --min-rows 3
  $py "$here/check_xdmf.py" $transfer
done
# -time selects the rows.
"$FIELDKIT_BIN/fieldDiagnostics" -case apic -time '0.04:0.08' >/dev/null
rows=$(grep -vc '^#' apic/postProcessing/fieldDiagnostics.csv)
[ "$rows" -eq 3 ] || fail "-time '0.04:0.08' gave $((rows - 1)) rows, expected 2"
"$FIELDKIT_BIN/fieldDiagnostics" -case apic -latestTime >/dev/null
$py "$here/compare_diagnostics.py" apic --after 0 --min-rows 1
echo "fielddiagnostics_pic3d: ok"
