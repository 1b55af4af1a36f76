#!/usr/bin/env bash
# toVTK's files read back with VTK's readers equal the HDF5 files (every dataset kind of the
# three solvers, particles with C and alpha); the .pvd lists every converted time; -fields
# selects and names component-major datasets; bad input is one clear line and writes nothing.
source "$(dirname "$0")/common.sh"
$py "$here/make_case.py" mixed --cells 4 5 6 --times 0 0.5 1 --extra --particles
"$FIELDKIT_BIN/toVTK" -case mixed >log.toVTK
$py "$here/check_vtk.py" mixed --times 0 0.5 1 --fields U omega p rho solid stress
# A later conversion of one time with -fields replaces that time's file; the series keeps all.
"$FIELDKIT_BIN/toVTK" -case mixed -latestTime -fields "U f" >log.toVTK.latest
$py "$here/check_vtk.py" mixed --times 0 0.5 1 --fields U omega p rho solid stress \
  --fields-at 1 U f
# A selection of times converts just those.
$py "$here/make_case.py" some --cells 3 3 2 --times 0 0.25 0.5 0.75
"$FIELDKIT_BIN/toVTK" -case some -time '0.25:0.5' -fields p >/dev/null
$py "$here/check_vtk.py" some --times 0.25 0.5 --fields p

$py "$here/make_case.py" untouched --cells 3 3 3 --times 0 1
expect_error "no grid field 'nope' in the selected times of untouched; the fields are: U p" \
  "$FIELDKIT_BIN/toVTK" -case untouched -fields "U nope"
expect_error "no time matches -time '3'" "$FIELDKIT_BIN/toVTK" -case untouched -time 3
expect_error "nowhere: no such case directory" "$FIELDKIT_BIN/toVTK" -case nowhere
[ ! -e untouched/VTK ] || fail "a failed toVTK left untouched/VTK"
echo "tovtk: ok"
