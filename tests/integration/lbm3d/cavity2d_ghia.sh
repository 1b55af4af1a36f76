#!/usr/bin/env bash
# The lid-driven square cavity at Re = 100 (lbm3d, D3Q19 TRT, one cell thick) against Ghia, Ghia
# & Shin (1982), ../shared/reference/cavity2d_ghia_re100_u.dat, through a `lines` function object
# on the vertical centre line x = 1/2 with the table as its reference curve (the picture
# postProcessing/centreLine/<time>/U.png shows both). Lattice lid speed 0.05 (Mach 0.087), from
# rest to t = 20; steady: the line changes by less than 1e-4 U between t = 15 and 20.
# Asserted, at N = 32 and 64 cells per side, at Ghia's 15 interior points (the two wall points
# are left out: the line holds the nearest cell centre's value there, not the wall's): the error
# max |u - u_Ghia| falls from N = 32 to 64 and is below 0.006 U at 64. The bound is Ghia's own
# error near the lid: measured here at 128^2, with Mach 0.087 and with 0.043 alike, the points
# y = 0.85 .. 0.98 sit 0.0025 .. 0.005 U above the table (0.0050 U at most, as at 64^2: 0.0051),
# while the points below y = 0.75 agree to 1.6e-3 U.
# Usage: cavity2d_ghia.sh [N N]   (default: 32 64)
source "$(dirname "$0")/../utilities/common.sh"
# The shared reference where the checkout has ../shared beside it, else the copy kept with the
# test (the same table, with one header line more).
reference=${FIELDKIT_REFERENCE:-$FIELDKIT_SOURCE/../shared/reference}/cavity2d_ghia_re100_u.dat
[ -f "$reference" ] || reference="$FIELDKIT_SOURCE/tests/integration/lbm3d/data/cavity2d_ghia_re100_u.dat"
[ -f "$reference" ] || fail "no reference file $reference"
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(32 64)
[ ${#sizes[@]} -eq 2 ] || fail "cavity2d_ghia.sh: two sizes, the coarser first"
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
for n in "${sizes[@]}"; do
  d=cavity$n
  mkdir -p $d/system $d/constant
  dz=$(awk "BEGIN { printf \"%.17g\", 1 / $n }")
  cat >$d/system/controlDict <<DICT
application = lbm3d
endTime = 20
deltaT = $(awk "BEGIN { printf \"%.17g\", 0.05 / $n }")
writeInterval = 5
fftwPlanner = estimate

[functions.centreLine]
type = lines
start = 0.5 0 $(awk "BEGIN { printf \"%.17g\", 0.5 / $n }")
end = 0.5 1 $(awk "BEGIN { printf \"%.17g\", 0.5 / $n }")
nPoints = 129
fields = U
reference = $reference
DICT
  cat >$d/system/meshDict <<DICT
cells = $n $n 1
length = 1 1 $dz
[boundary]
xmin = wall
xmax = wall
ymin = wall
ymax = movingWall
[boundary.ymax]
velocity = 1 0 0
DICT
  printf 'lattice = D3Q19\ncollision = trt\ndiagnosticsInterval = 200\n' >$d/system/lbm3dDict
  printf '[initial]\ntype = uniform\nvelocity = 0 0 0\n' >$d/system/setFieldsDict
  printf 'nu = 0.01\n' >$d/constant/physicalProperties
  "$FIELDKIT_BIN/setFields" -case $d >$d/log.setFields
  "$FIELDKIT_BIN/lbm3d" -case $d >$d/log.lbm3d
  $py "$here/check_png.py" $d/postProcessing/centreLine/20/U.png 900 600
done
$py - "$reference" "${sizes[@]}" <<'PY'
import math, sys
reference, sizes = sys.argv[1], [int(n) for n in sys.argv[2:]]
ghia = [tuple(map(float, l.split())) for l in open(reference) if l.strip() and not l.startswith("#")]
def line(n, t):
    rows = [l.strip().split(",") for l in open(f"cavity{n}/postProcessing/centreLine/{t}/U.csv")
            if not l.startswith("#")]
    head, data = rows[0], [list(map(float, r)) for r in rows[1:]]
    y, u = head.index("y"), head.index("U_x")
    return [r[u] for r in data]
bad, lines, errors = [], {}, []
for n in sizes:
    now, before = line(n, 20), line(n, 15)
    change = max(abs(a - b) for a, b in zip(now, before))
    if change > 1e-4: bad.append(f"N = {n}: not steady, the line changed by {change:.3g} over t = 15..20")
    lines[n] = now
    # The line's 129 points are y = k/128; Ghia's are at those y to four digits.
    err = max(abs(now[round(yg * 128)] - ug) for yg, ug in ghia if 0 < yg < 1)
    print(f"N = {n}: max |u - u_Ghia| = {err:.5f} U over the 15 interior points (change t = 15..20: {change:.2g})")
    errors.append(err)
if not errors[1] < errors[0]: bad.append(f"the error does not fall from N = {sizes[0]} to {sizes[1]}")
if errors[1] > 0.006: bad.append(f"error {errors[1]:.4f} U from Ghia at N = {sizes[1]}, expected below 0.006 U")
print("\n".join(bad) or "cavity2d_ghia: ok")
sys.exit(1 if bad else 0)
PY
