#!/usr/bin/env bash
# The utilities on a real solver's output (SOLVER = lbm3d or vortex3d; pic3d has
# fielddiagnostics_pic3d.sh): a 16^3 Taylor-Green vortex from cases/taylorGreen3D, written at
# t = 0, 0.04, 0.08, 0.12. fieldDiagnostics agrees with the solver's in-run rows at every written
# time in every column both files have (1e-12 relative, compare_diagnostics.py); the XDMF index
# the solver wrote matches its HDF5 files; toVTK's files read back equal to them.
# Usage: solver_output.sh SOLVER
source "$(dirname "$0")/common.sh"
solver=$1
case $solver in
lbm3d) startFields="U p solid" fields="U rho" ;;
vortex3d) startFields="U omega p" fields="U omega" ;;
*) fail "solver_output.sh: unknown solver '$solver'; expected lbm3d or vortex3d" ;;
esac
# The dictionaries only (not what an Allrun in the source tree may have left there).
mkdir -p $solver/system $solver/constant
cp "$FIELDKIT_SOURCE"/cases/taylorGreen3D/system/{controlDict,meshDict,setFieldsDict,vortex3dDict} \
  $solver/system/
cp "$FIELDKIT_SOURCE/cases/taylorGreen3D/constant/physicalProperties" $solver/constant/
[ $solver = vortex3d ] || cp "$FIELDKIT_SOURCE/cases/taylorGreen2D/template/system/lbm3dDict" $solver/system/
# A fixed step of lattice Mach number 0.09 for lbm3d, and nu = 0.01 (tau = 0.504 there).
sed -i -e "s/^application = .*/application = $solver/" -e 's/^endTime = .*/endTime = 0.12/' \
  -e 's/^deltaT = .*/deltaT = 0.02/' -e 's/^writeInterval = .*/writeInterval = 0.04/' \
  -e '/^maxCo/d' $solver/system/controlDict
sed -i 's/^cells = .*/cells = 16 16 16/' $solver/system/meshDict
sed -i 's/^nu = .*/nu = 0.01/' $solver/constant/physicalProperties

"$FIELDKIT_BIN/setFields" -case $solver >log.setFields
"$FIELDKIT_BIN/$solver" -case $solver >log.$solver
"$FIELDKIT_BIN/fieldDiagnostics" -case $solver >log.fieldDiagnostics
# --after -1: the start time too (no seeded particles here: the solver's row is of the file).
$py "$here/compare_diagnostics.py" $solver --after -1 --min-rows 4
$py "$here/check_xdmf.py" $solver
"$FIELDKIT_BIN/toVTK" -case $solver >log.toVTK
# shellcheck disable=SC2086
$py "$here/check_vtk.py" $solver --times 0 0.04 0.08 0.12 --fields $fields --fields-at 0 $startFields
echo "solver_output $solver: ok"
