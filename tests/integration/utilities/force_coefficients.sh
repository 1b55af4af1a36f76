#!/usr/bin/env bash
# forceCoefficients (issue 19) on lbm3d's sphereDrag case at --tiny size (32 x 16 x 16, the sphere
# at the centre of the cross-section, symmetric in y and z):
#  - Cd equals forces.csv's Cd bit for bit at every row both files have (the same summed force
#    and the same reference values, lbm3dDict's);
#  - by symmetry the lift, the side force and every moment about the sphere's centre vanish to
#    round-off; about the origin the moment is c × F: CmYaw = Cd c_y / L, CmPitch = -Cd c_z / L
#    (c = (0.5, 0.5, 0.5), L = 2 r = 0.25, the default length);
#  - fieldDiagnostics agrees with the solver's rows at every written time, the start included
#    (the solid cells hold no fluid there either);
#  - with timeInterval 0.05 a row at the start and at the first step of each interval;
#  - a restart from 0.1 continues coefficients.csv and strouhal.csv byte for byte;
#  - a case without obstacles, a lift along the drag, and postProcess asked for it are one line.
source "$(dirname "$0")/common.sh"
src="$FIELDKIT_SOURCE/cases/sphereDrag"
make_case() { # NAME
  mkdir -p "$1"
  cp -r "$src/system" "$src/constant" "$1/"
  sed -i 's/^cells = .*/cells = 32 16 16/' "$1/system/meshDict"
  sed -i -e 's/^deltaT = .*/deltaT = 0.003125/' -e 's/^endTime = .*/endTime = 0.2/' \
    -e 's/^writeInterval = .*/writeInterval = 0.1/' "$1/system/controlDict"
  sed -i 's/^diagnosticsInterval = .*/diagnosticsInterval = 8/' "$1/system/lbm3dDict"
  cat >>"$1/system/controlDict" <<'DICT'

[functions.forces]
type = forceCoefficients
interval = 8

[functions.aboutOrigin]
type = forceCoefficients
centre = 0 0 0

[functions.coarse]
type = forceCoefficients
timeInterval = 0.05
DICT
  "$FIELDKIT_BIN/setFields" -case "$1" >"$1/log.setFields"
}
export OMP_NUM_THREADS=1
make_case run
"$FIELDKIT_BIN/lbm3d" -case run >run/log.lbm3d
grep -q "Function object forceCoefficients forces: every 8 steps, U 1, A 0.0490874, L 0.25, drag (1 0 0), lift (0 1 0), moments about (0.5 0.5 0.5); referenceVelocity from lbm3dDict referenceVelocity; referenceArea from lbm3dDict referenceArea" run/log.lbm3d ||
  fail "the log does not state the reference values and where they come from: $(grep 'forceCoefficients forces' run/log.lbm3d)"
for name in forces aboutOrigin; do
  grep -q "forceCoefficients $name: St not found" run/log.lbm3d || fail "$name: a Strouhal number where the lift does not oscillate"
done
$py - <<'PY' || fail "forceCoefficients disagrees"
import csv, sys
def rows(path):
    with open(path) as f:
        lines = [l for l in f if not l.startswith("#")]
    return list(csv.DictReader(lines))
forces = {r["time"]: r["Cd"] for r in rows("run/postProcessing/forces.csv")}
coeff = rows("run/postProcessing/forces/coefficients.csv")
origin = rows("run/postProcessing/aboutOrigin/coefficients.csv")
coarse = rows("run/postProcessing/coarse/coefficients.csv")
bad = []
common = [r for r in coeff if r["time"] in forces]
if len(common) < 8: bad.append(f"only {len(common)} rows in common with forces.csv")
for r in common:
    if r["Cd"] != forces[r["time"]]: bad.append(f"t {r['time']}: Cd {r['Cd']} != forces.csv {forces[r['time']]}")
if len(origin) != 65: bad.append(f"aboutOrigin: {len(origin)} rows, expected t = 0 and 64 steps")
# timeInterval 0.05: t = 0 and the first step of each interval after it (steps 16, 32, 48, 64).
everyStep = {r["time"]: r["Cd"] for r in origin}
if [r["time"] for r in coarse] != [origin[n]["time"] for n in (0, 16, 32, 48, 64)]:
    bad.append(f"coarse: rows at {[r['time'] for r in coarse]}, expected steps 0, 16, 32, 48, 64")
for r in coarse:
    if everyStep.get(r["time"]) != r["Cd"]: bad.append(f"coarse: Cd at {r['time']} differs")
for r in coeff:
    cd = float(r["Cd"])
    for c in ("Cl", "Cs", "CmRoll", "CmPitch", "CmYaw"):
        if abs(float(r[c])) > 1e-10 * max(abs(cd), 1):
            bad.append(f"t {r['time']}: {c} = {r[c]} about the centre (Cd {cd})")
for r in origin:
    cd = float(r["Cd"])
    if cd == 0: continue
    for c, want in (("CmYaw", cd * 0.5 / 0.25), ("CmPitch", -cd * 0.5 / 0.25), ("CmRoll", 0.0)):
        if abs(float(r[c]) - want) > 1e-10 * abs(cd):
            bad.append(f"t {r['time']}: {c} about the origin {r[c]}, expected {want}")
print("\n".join(bad[:10]) or f"Cd equals forces.csv's at {len(common)} rows; moments as c x F")
sys.exit(1 if bad else 0)
PY

# fieldDiagnostics counts the start time's fluid cells only, as the solver's first row does.
"$FIELDKIT_BIN/fieldDiagnostics" -case run >/dev/null
$py "$here/compare_diagnostics.py" run --after -1 --min-rows 3

make_case restart
sed -i 's/^endTime = .*/endTime = 0.1/' restart/system/controlDict
"$FIELDKIT_BIN/lbm3d" -case restart >restart/log.1
sed -i -e 's/^endTime = .*/endTime = 0.2/' -e '1a startFrom = latestTime' restart/system/controlDict
"$FIELDKIT_BIN/lbm3d" -case restart >restart/log.2
for f in forces/coefficients forces/strouhal aboutOrigin/coefficients forces; do
  cmp "run/postProcessing/$f.csv" "restart/postProcessing/$f.csv" ||
    fail "$f.csv after a restart differs from the uninterrupted run's"
done

cat >>restart/system/controlDict <<'DICT'

[functions.crossed]
type = forceCoefficients
dragDir = 1 0 0
liftDir = 2 0 0
DICT
expect_error "functions.crossed.liftDir.*a direction normal to dragDir" "$FIELDKIT_BIN/lbm3d" -case restart
expect_error "forceCoefficients runs in the solver only" "$FIELDKIT_BIN/postProcess" -case run -func forces
mkdir -p cavity && cp -r "$FIELDKIT_SOURCE/cases/lidDrivenCavity/system" "$FIELDKIT_SOURCE/cases/lidDrivenCavity/constant" cavity/
sed -i 's/^cells = .*/cells = 8 8 8/' cavity/system/meshDict
printf '\n[functions.forces]\ntype = forceCoefficients\n' >>cavity/system/controlDict
"$FIELDKIT_BIN/setFields" -case cavity >/dev/null
expect_error "functions.forces.type.*a solver with obstacles" "$FIELDKIT_BIN/lbm3d" -case cavity
echo "force_coefficients: ok"
