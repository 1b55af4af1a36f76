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
# -time selects the times computed; their rows are added to the file or replace its rows of the
# same times, and the other rows stay (issue 19: -latestTime never discards the others).
csv=apic/postProcessing/fieldDiagnostics.csv
data_rows() { grep -v '^#' "$csv" | tail -n +2; }
cp "$csv" full.csv
rm "$csv"
"$FIELDKIT_BIN/fieldDiagnostics" -case apic -time '0.04:0.08' >/dev/null
[ "$(data_rows | wc -l)" -eq 2 ] || fail "-time '0.04:0.08' on no file gave $(data_rows | wc -l) rows, expected 2"
"$FIELDKIT_BIN/fieldDiagnostics" -case apic -latestTime >/dev/null
[ "$(data_rows | wc -l)" -eq 3 ] || fail "-latestTime after two rows left $(data_rows | wc -l), expected 3"
"$FIELDKIT_BIN/fieldDiagnostics" -case apic -time ':0.01' >/dev/null
cmp -s "$csv" full.csv || fail "the rows added one selection at a time differ from one full pass"
"$FIELDKIT_BIN/fieldDiagnostics" -case apic -latestTime >/dev/null
cmp -s "$csv" full.csv || fail "-latestTime after a full pass changed the file"
$py "$here/compare_diagnostics.py" apic --after 0 --min-rows 3
echo "fielddiagnostics_pic3d: ok"
