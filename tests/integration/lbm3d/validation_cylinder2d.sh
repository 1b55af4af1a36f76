#!/usr/bin/env bash
# The cylinder at Re = 100 (cases/cylinder2D: lbm3d, D3Q19 TRT, D = 20 cells, interpolated
# bounce-back) at two blockages D/H = 0.1 and 0.05 (the box 10 D and 20 D high, periodic in y),
# to t = 150 (about 26 shedding periods), St and the mean Cd from its forceCoefficients over the
# last 60 time units. Blockage raises both roughly in proportion to D/H at these ratios, so the
# unbounded values are extrapolated linearly to D/H = 0:  X_0 = 2 X(0.05) - X(0.1). Asserted
# within 3 % of Williamson (1996), St = 0.164 .. 0.166 (the middle, 0.165), and of 2D
# simulations' Cd = 1.33 .. 1.35 (1.34). Prints the table of docs/POSTPROCESSING.md.
# Runs once per folder: a folder with its t = 150 is reused.
set -euo pipefail
: "${FIELDKIT_BIN:?}" "${FIELDKIT_SOURCE:?}" "${FIELDKIT_SCRATCH:?}"
mkdir -p "$FIELDKIT_SCRATCH" && cd "$FIELDKIT_SCRATCH"
export PATH="$FIELDKIT_BIN:$PATH"
for H in 10 20; do
  d=cylinder_H$H
  [ -d $d/150 ] && continue
  rm -rf $d && cp -r "$FIELDKIT_SOURCE/cases/cylinder2D" $d
  rows=$((20 * H)) centre=$(awk "BEGIN { print $H / 2 + 0.0125 }")
  o=("--meshDict.cells=600 $rows 1" "--meshDict.length=30 $H 0.05"
    "--setFieldsDict.region.cylinder.centre=10 $centre 0.025")
  setFields -case $d "${o[@]}" >$d/log.setFields
  lbm3d -case $d "${o[@]}" "--controlDict.functions.wake.points=(11.5 $((H / 2)) 0.025) (13.5 $((H / 2)) 0.025)" >$d/log.lbm3d
done
/usr/bin/python3 - <<'PY'
import sys
def last(d):
    rows = [l.strip().split(",") for l in open(f"{d}/postProcessing/cylinder/strouhal.csv") if not l.startswith("#")]
    r = dict(zip(rows[0], rows[-1]))
    return float(r["St"]), float(r["CdMean"]), int(float(r["periods"]))
(st1, cd1, n1), (st2, cd2, n2) = last("cylinder_H10"), last("cylinder_H20")
st0, cd0 = 2 * st2 - st1, 2 * cd2 - cd1
print("| D/H | St | mean Cd | periods |\n|---|---|---|---|")
print(f"| 0.1 | {st1:.4f} | {cd1:.4f} | {n1} |\n| 0.05 | {st2:.4f} | {cd2:.4f} | {n2} |")
print(f"| 0 (linear) | {st0:.4f} | {cd0:.4f} | |")
bad = []
if abs(st0 / 0.165 - 1) > 0.03: bad.append(f"St {st0:.4f} extrapolated: {100 * (st0 / 0.165 - 1):+.1f} % from 0.165")
if abs(cd0 / 1.34 - 1) > 0.03: bad.append(f"Cd {cd0:.4f} extrapolated: {100 * (cd0 / 1.34 - 1):+.1f} % from 1.34")
print(f"St {100 * (st0 / 0.165 - 1):+.1f} % from Williamson's 0.165, Cd {100 * (cd0 / 1.34 - 1):+.1f} % from 1.34")
print("\n".join(bad) or "validation_cylinder2d: ok")
sys.exit(1 if bad else 0)
PY
