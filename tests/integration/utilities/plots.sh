#!/usr/bin/env bash
# plotDiagnostics and plotSlice draw non-empty PNGs of the requested size, over a reference
# curve (plotSlice: a canvas of the plane's shape, one picture per selected time); unknown
# columns, fields and components are one clear line and draw nothing.
source "$(dirname "$0")/common.sh"
$py "$here/make_case.py" tgv --cells 16 16 16 --times 0 0.5 1 1.5
"$FIELDKIT_BIN/fieldDiagnostics" -case tgv >/dev/null
# A reference file in the format of ../shared/reference/*.dat: time, then values.
printf '# t E eps\n0 0.125 0.001\n0.5 0.1 0.002\n1 0.08 0.003\n' >ref.dat
"$FIELDKIT_BIN/plotDiagnostics" -case tgv -columns "kineticEnergy dissipation" \
  -reference ref.dat >plots.txt
cat plots.txt
[ "$(wc -l <plots.txt)" -eq 2 ] || fail "plotDiagnostics printed $(wc -l <plots.txt) paths"
while read -r png; do $py "$here/check_png.py" "$png" 900 600; done <plots.txt
# Column 3 of the reference, a CSV named with -csv, a logarithmic axis.
"$FIELDKIT_BIN/plotDiagnostics" -case tgv -csv fieldDiagnostics.csv -columns enstrophy \
  -reference ref.dat -referenceColumn 3 -logscale >plot.txt
$py "$here/check_png.py" "$(cat plot.txt)" 900 600
# Without -columns: every column but time.
"$FIELDKIT_BIN/plotDiagnostics" -case tgv >all.txt
[ "$(wc -l <all.txt)" -eq 12 ] || fail "plotDiagnostics plotted $(wc -l <all.txt) columns"

# A square plane: 900 wide, 140 + 680 high (the canvas follows the plane's aspect ratio).
"$FIELDKIT_BIN/plotSlice" -case tgv -field U >slice.txt
$py "$here/check_png.py" "$(cat slice.txt)" 900 820
grep -q "postProcessing/U_magnitude_z3.14159_1.5.png" slice.txt || fail "slice name $(cat slice.txt)"
"$FIELDKIT_BIN/plotSlice" -case tgv -field p -plane x=1 -time 0.5 >slice.txt
$py "$here/check_png.py" "$(cat slice.txt)" 900 820
# A range of times: one picture each.
"$FIELDKIT_BIN/plotSlice" -case tgv -field U -component x -time 0.5:1.5 >slices.txt
[ "$(wc -l <slices.txt)" -eq 3 ] || fail "plotSlice -time 0.5:1.5 drew $(wc -l <slices.txt) pictures"
for t in 0.5 1 1.5; do grep -q "U_x_z3.14159_$t.png" slices.txt || fail "no picture of time $t"; done

before=$(ls tgv/postProcessing | wc -l)
expect_error "no column 'nope'; the columns are: time mass" \
  "$FIELDKIT_BIN/plotDiagnostics" -case tgv -columns "kineticEnergy nope"
expect_error "no field 'nope'; the fields are: U p" "$FIELDKIT_BIN/plotSlice" -case tgv -field nope
expect_error "field 'p' has 1 component" "$FIELDKIT_BIN/plotSlice" -case tgv -field p -component y
expect_error "is outside the box" "$FIELDKIT_BIN/plotSlice" -case tgv -field U -plane z=9
expect_error "expected 2 to 3" "$FIELDKIT_BIN/plotDiagnostics" -case tgv -reference ref.dat \
  -referenceColumn 4
[ "$(ls tgv/postProcessing | wc -l)" -eq "$before" ] || fail "a failed plot left files"
echo "plots: ok"
