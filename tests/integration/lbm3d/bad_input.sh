#!/bin/bash
# Bad input stops lbm3d before any work with exit status 1 and one line naming the problem:
# tau <= 1/2, a lattice Mach number above 0.3, nu = 0, no physicalProperties, an unknown
# streaming; interpolated
# bounce-back on obstacles without their signed distance (a start time from before setFields
# wrote solidDistance).
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$FIELDKIT_SCRATCH" && mkdir -p "$FIELDKIT_SCRATCH" && cd "$FIELDKIT_SCRATCH"
/usr/bin/python3 "$here/make_case.py" c 8 1 0.01 0.1 0.05 0.0025
expect_error() { # pattern, arguments...
    local pattern=$1; shift
    "$FIELDKIT_BIN/lbm3d" -case c "$@" > out.log 2> err.log
    local rc=$?
    [ $rc -eq 1 ] || { echo "expected exit 1 for $*, got $rc"; cat err.log; exit 1; }
    [ "$(wc -l < err.log)" -eq 1 ] || { echo "expected one line for $*"; cat err.log; exit 1; }
    grep -q -- "$pattern" err.log || { echo "no '$pattern' for $*"; cat err.log; exit 1; }
    [ ! -e c/0.05 ] || { echo "a time was written for $*"; exit 1; }
}
expect_error "tau" --lbm3dDict.tau=0.5
expect_error "Mach number" --controlDict.deltaT=0.05
expect_error "nu" --physicalProperties.nu=0
expect_error "streaming.*twoLattice" --lbm3dDict.streaming=AA
# No constant/physicalProperties: its nu is missing, not 0.
mv c/constant/physicalProperties c/constant/physicalProperties.off
expect_error "physicalProperties: not found; lbm3d needs the fluid's viscosity"
mv c/constant/physicalProperties.off c/constant/physicalProperties
/usr/bin/python3 "$here/make_case.py" s 8 1 0.01 0.1 0.05 0.0025 solid
/usr/bin/python3 -c 'import h5py; del h5py.File("s/0/fields.h5", "a")["solidDistance"]'
"$FIELDKIT_BIN/lbm3d" -case s --lbm3dDict.obstacleBoundary=bouzidi > out.log 2> err.log
rc=$?
[ $rc -eq 1 ] && [ "$(wc -l < err.log)" -eq 1 ] || { echo "bouzidi without solidDistance: rc $rc"; cat err.log; exit 1; }
grep -q "fields.h5: no dataset 'solidDistance'" err.log || { cat err.log; exit 1; }
[ ! -e s/0.05 ] || { echo "a time was written without solidDistance"; exit 1; }
# Mach between 0.1 and 0.3 is a warning, and the run goes on.
"$FIELDKIT_BIN/lbm3d" -case c --controlDict.deltaT=0.01 --controlDict.endTime=0.02 > warn.log
grep -q "Warning.*Mach" warn.log || { echo "no Mach warning"; cat warn.log; exit 1; }
echo "bad input rejected"
