#!/usr/bin/env bash
# The lid-driven square cavity at Re = 100 on pic3d (walls no-slip, the lid y = 1 moving at
# U = 1, nu = 0.01, one cell thick), the case lbm3d's cavity2d_ghia.sh runs, against Ghia, Ghia &
# Shin (1982), ../shared/reference/cavity2d_ghia_re100_u.dat, through the same `lines` function
# object on the centre line x = 1/2. APIC and the PIC/FLIP blend 0.97, 4 particles per cell,
# maxCo 0.5 (capped by the explicit viscous limit), from rest to t = 20.
# Asserted at Ghia's 15 interior points: max |u - u_Ghia| <= 0.02 U at N = 64 (issue 17's bound)
# for both, and for APIC the error falls from N = 32 to 64 (measured 0.0078 -> 0.0037). The
# particles keep the line moving by a few 1e-3 U between t = 15 and 20 (their noise, not a
# transient: the same at both sizes), so steadiness is asserted at 0.01 U. Pure FLIP is not run
# here: its particle noise is never damped and in this cavity grows without bound (the
# particles' kinetic energy 0.034 -> 0.39 over t = 20 at 32^2, while the grid's centre line stays
# within 0.02 U of Ghia: docs/validation/pic3d.md).
# Usage: cavity_ghia.sh
source "$(dirname "$0")/common.sh"
reference=${FIELDKIT_REFERENCE:-$FIELDKIT_SOURCE/../shared/reference}/cavity2d_ghia_re100_u.dat
[ -f "$reference" ] || reference="$FIELDKIT_SOURCE/tests/integration/lbm3d/data/cavity2d_ghia_re100_u.dat"
[ -f "$reference" ] || { echo "FAIL: no reference file $reference"; exit 1; }
for run in apic:32 apic:64 blend:32 blend:64; do
  transfer=${run%:*} n=${run#*:}
  d="$FIELDKIT_SCRATCH/${transfer}$n"
  rm -rf "$d"
  mkdir -p "$d/system" "$d/constant"
  half=$(awk "BEGIN { printf \"%.17g\", 0.5 / $n }")
  cat > "$d/system/controlDict" <<DICT
application = pic3d
endTime = 20
deltaT = 1
maxCo = 0.5
writeInterval = 5
fftwPlanner = estimate

[functions.centreLine]
type = lines
start = 0.5 0 $half
end = 0.5 1 $half
nPoints = 129
fields = U
reference = $reference
DICT
  cat > "$d/system/meshDict" <<DICT
cells = $n $n 1
length = 1 1 $(awk "BEGIN { printf \"%.17g\", 1 / $n }")
[boundary]
xmin = wall
xmax = wall
ymin = wall
ymax = movingWall
[boundary.ymax]
velocity = 1 0 0
DICT
  printf 'transfer = %s\nparticlesPerCell = 4\ndiagnosticsInterval = 50\n' "$transfer" > "$d/system/pic3dDict"
  printf '[initial]\ntype = uniform\nvelocity = 0 0 0\n' > "$d/system/setFieldsDict"
  printf 'nu = 0.01\n' > "$d/constant/physicalProperties"
  setFields -case "$d" > "$d/log.setFields"
  pic3d -case "$d" > "$d/log.pic3d"
done
$PY - "$reference" "$FIELDKIT_SCRATCH" <<'PY'
import sys
reference, scratch = sys.argv[1], sys.argv[2]
ghia = [tuple(map(float, l.split())) for l in open(reference) if l.strip() and not l.startswith("#")]
def line(run, t):
    rows = [l.strip().split(",") for l in open(f"{scratch}/{run}/postProcessing/centreLine/{t}/U.csv")
            if not l.startswith("#")]
    head, data = rows[0], [list(map(float, r)) for r in rows[1:]]
    return [r[head.index("U_x")] for r in data]
ok, err = True, {}
for run in ("apic32", "apic64", "blend32", "blend64"):
    now, before = line(run, 20), line(run, 15)
    change = max(abs(a - b) for a, b in zip(now, before))
    err[run] = max(abs(now[round(yg * 128)] - ug) for yg, ug in ghia if 0 < yg < 1)
    print(f"{run}: max |u - u_Ghia| = {err[run]:.4f} U at the 15 interior points; "
          f"line change t = 15..20: {change:.2g} U")
    ok = ok and change <= 0.01
for transfer in ("apic", "blend"):
    ok = ok and err[f"{transfer}64"] <= 0.02
ok = ok and err["apic64"] < err["apic32"]
print("cavity_ghia:", "ok" if ok else "FAIL")
sys.exit(0 if ok else 1)
PY
