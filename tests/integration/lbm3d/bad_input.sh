#!/bin/bash
# Bad input stops lbm3d before any work with exit status 1 and one line naming the problem:
# tau <= 1/2, a lattice Mach number above 0.3, nu = 0, an unknown streaming.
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
# Mach between 0.1 and 0.3 is a warning, and the run goes on.
"$FIELDKIT_BIN/lbm3d" -case c --controlDict.deltaT=0.01 --controlDict.endTime=0.02 > warn.log
grep -q "Warning.*Mach" warn.log || { echo "no Mach warning"; cat warn.log; exit 1; }
echo "bad input rejected"
