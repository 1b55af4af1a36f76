#!/usr/bin/env bash
# fieldDiagnostics on analytic Taylor-Green fields equals their closed forms (energy, enstrophy,
# zero momentum, helicity and divergence) to round-off; its errors are one clear line.
source "$(dirname "$0")/common.sh"
$py "$here/make_case.py" tgv3d --cells 32 32 32 --times 0 0.5 --field tgv3d --nu 0.01
"$FIELDKIT_BIN/fieldDiagnostics" -case tgv3d
$py "$here/check_closed_forms.py" tgv3d --field tgv3d --nu 0.01 --cells 32
$py "$here/make_case.py" tgv2d --cells 32 32 1 --times 0 1 --field tgv2d --nu 0.002
"$FIELDKIT_BIN/fieldDiagnostics" -case tgv2d >/dev/null
$py "$here/check_closed_forms.py" tgv2d --field tgv2d --nu 0.002 --cells 32

expect_error "nowhere: no such case directory" "$FIELDKIT_BIN/fieldDiagnostics" -case nowhere
expect_error "no time matches -time '7'; the times are: 0 0.5" \
  "$FIELDKIT_BIN/fieldDiagnostics" -case tgv3d -time 7
expect_error "'x' is not a number" "$FIELDKIT_BIN/fieldDiagnostics" -case tgv3d -time 0:x
echo "fielddiagnostics_closed_forms: ok"
