#!/usr/bin/env bash
# controlDict's function objects (issue 19) on lbm3d's lid-driven cube at 12^3 to t = 0.2:
#  - in-run: probes (U, p every step), lines (U at each write), and the derived fields omega,
#    Q, lambda2, magU in each written fields.h5; the XDMF index lists them and toVTK's files
#    carry them (VTK's readers);
#  - postProcess -func on the stored times gives the in-run values bit for bit (the probe rows
#    of the written times, the lines, the derived datasets);
#  - fieldAverage writes UMean, UPrime2Mean, pMean, pPrime2Mean into each written time;
#  - a restart from 0.1 continues the probe files byte for byte, rewrites the lines after it and
#    continues the averages bit for bit (the whole fields.h5 of 0.2 equal);
#  - fieldDiagnostics' columns do not change with the derived omega in the files;
#  - mistakes in the sections are one clear line and exit 1.
source "$(dirname "$0")/common.sh"
src="$FIELDKIT_SOURCE/cases/lidDrivenCavity"
make_case() { # NAME [with functions]
  mkdir -p "$1"
  cp -r "$src/system" "$src/constant" "$1/"
  sed -i 's/^cells = .*/cells = 12 12 12/' "$1/system/meshDict"
  sed -i -e 's/^deltaT = .*/deltaT = 0.004/' -e 's/^endTime = .*/endTime = 0.2/' \
    -e 's/^writeInterval = .*/writeInterval = 0.1/' "$1/system/controlDict"
  [ "${2:-}" = with ] && cat >>"$1/system/controlDict" <<'DICT'

[functions.centre]
type = probes
points = (0.5 0.5 0.5) (0.25 0.75 0.5) (0.9 0.95 0.1)
fields = U p

[functions.centreLine]
type = lines
start = 0.5 0 0.5
end = 0.5 1 0.5
nPoints = 17
fields = U p

[functions.vorticity]
type = vorticity

[functions.Q]
type = Q

[functions.lambda2]
type = lambda2

[functions.magU]
type = magU

[functions.average]
type = fieldAverage
fields = U p
prime2Mean = true
timeStart = 0.05
DICT
  "$FIELDKIT_BIN/setFields" -case "$1" >"$1/log.setFields"
}
export OMP_NUM_THREADS=1

make_case run with
"$FIELDKIT_BIN/lbm3d" -case run >run/log.lbm3d
grep -q "Function object probes centre: 3 points, every 1 step" run/log.lbm3d ||
  fail "the log does not describe the probes"
for f in U p; do
  rows=$(grep -cv '^#' "run/postProcessing/centre/$f.csv")
  [ "$rows" -eq 52 ] || fail "centre/$f.csv: $rows lines, expected the header and 51 rows (t = 0 and 50 steps)"
done
for t in 0.1 0.2; do
  for f in U p; do [ -f "run/postProcessing/centreLine/$t/$f.csv" ] || fail "no centreLine/$t/$f.csv"; done
  for d in omega Q lambda2 magU UMean UPrime2Mean pMean pPrime2Mean; do
    h5ls "run/$t/fields.h5" | grep -q "^$d " || fail "$t/fields.h5 has no $d"
  done
done
$py "$here/check_xdmf.py" run
"$FIELDKIT_BIN/toVTK" -case run >run/log.toVTK
$py "$here/check_vtk.py" run --times 0 0.1 0.2 --fields U rho omega Q lambda2 magU UMean UPrime2Mean \
  pMean pPrime2Mean --fields-at 0 U p solid

# Offline on the stored times: the same values, bit for bit.
cp -r run offline
"$FIELDKIT_BIN/postProcess" -case offline -func centre -func centreLine -func vorticity -func Q \
  -func lambda2 -func magU >offline/log.postProcess
$py - <<'PY' || fail "postProcess differs from the in-run function objects"
import h5py, sys
bad = []
for f in ("U", "p"):
    a = open(f"run/postProcessing/centre/{f}.csv").read().splitlines()
    b = open(f"offline/postProcessing/centre/{f}.csv").read().splitlines()
    # The written times' rows are recomputed from fields.h5; U at t = 0 too. p at t = 0 is the
    # start file's p (setFields), where the solver's first row derived it from its density.
    for x, y in zip(a, b):
        if x != y and not (f == "p" and x.startswith("0,")):
            bad.append(f"centre/{f}.csv: {x} != {y}")
    if len(a) != len(b): bad.append(f"centre/{f}.csv: {len(a)} != {len(b)} lines")
    for t in ("0.1", "0.2"):
        if open(f"run/postProcessing/centreLine/{t}/{f}.csv").read() != open(f"offline/postProcessing/centreLine/{t}/{f}.csv").read():
            bad.append(f"centreLine/{t}/{f}.csv differs")
for t in ("0.1", "0.2"):
    a, b = h5py.File(f"run/{t}/fields.h5"), h5py.File(f"offline/{t}/fields.h5")
    for d in ("omega", "Q", "lambda2", "magU", "U", "rho"):
        if a[d][()].tobytes() != b[d][()].tobytes(): bad.append(f"{t}/{d} differs")
print("\n".join(bad) or "postProcess equals the in-run values")
sys.exit(1 if bad else 0)
PY
[ -z "$(ls -A offline | grep '^\.')" ] || fail "postProcess left a temporary: $(ls -A offline)"
$py "$here/check_xdmf.py" offline
h5ls offline/0/fields.h5 | grep -q "^Q " || fail "postProcess did not add Q to time 0"

# A restart from 0.1 continues the rows byte for byte.
make_case restart with
sed -i 's/^endTime = .*/endTime = 0.1/' restart/system/controlDict
"$FIELDKIT_BIN/lbm3d" -case restart >restart/log.lbm3d.1
sed -i -e 's/^endTime = .*/endTime = 0.2/' -e '1a startFrom = latestTime' restart/system/controlDict
# A set of a later time, of the run the restart replaces.
mkdir -p restart/postProcessing/centreLine/0.3
cp restart/postProcessing/centreLine/0.1/U.csv restart/postProcessing/centreLine/0.3/
"$FIELDKIT_BIN/lbm3d" -case restart >restart/log.lbm3d.2
for f in U p; do
  cmp "run/postProcessing/centre/$f.csv" "restart/postProcessing/centre/$f.csv" ||
    fail "centre/$f.csv after a restart differs from the uninterrupted run's"
  cmp "run/postProcessing/centreLine/0.2/$f.csv" "restart/postProcessing/centreLine/0.2/$f.csv" ||
    fail "centreLine/0.2/$f.csv after a restart differs"
done
[ ! -e restart/postProcessing/centreLine/0.3 ] || fail "the restart kept a set after its start time"
$py "$FIELDKIT_SOURCE/tests/integration/mpi/compare_h5.py" run/0.2/fields.h5 restart/0.2/fields.h5 ||
  fail "0.2/fields.h5 after a restart (the averages with it) differs from the uninterrupted run's"
grep -q "fieldAverage average: UMean UPrime2Mean pMean pPrime2Mean every 1 step from time 0.05, continued from the start time" \
  restart/log.lbm3d.2 || fail "the restart's log does not say the average continues"

# fieldDiagnostics reads U and rho, whatever derived datasets a time holds.
make_case plain
"$FIELDKIT_BIN/lbm3d" -case plain >plain/log.lbm3d
"$FIELDKIT_BIN/fieldDiagnostics" -case plain >/dev/null
"$FIELDKIT_BIN/fieldDiagnostics" -case run >/dev/null
cmp plain/postProcessing/fieldDiagnostics.csv run/postProcessing/fieldDiagnostics.csv ||
  fail "a derived omega changed fieldDiagnostics' columns"
cmp plain/postProcessing/diagnostics.csv run/postProcessing/diagnostics.csv ||
  fail "function objects changed diagnostics.csv"

# Mistakes: one line each, exit 1, before any step.
bad() { # SECTION-TEXT, then the expected pattern
  rm -rf b && make_case b && printf '\n%s\n' "$1" >>b/system/controlDict
  expect_error "$2" "$FIELDKIT_BIN/lbm3d" -case b
}
bad $'[functions.p]\ntype = probes' "functions.p.type.*the key 'points'"
bad $'[functions.p]\ntype = probes\npoints = (0.5 0.5)' "functions.p.points.*groups of three numbers"
bad $'[functions.p]\ntype = probes\npoints = (0.5 0.5 1.5)' "functions.p.points.*inside the box"
bad $'[functions.p]\ntype = probes\npoints = (0.5 0.5 0.5)\nfields = U vorticity' "functions.p.fields.*the solver has: U p rho ('vorticity' is not one of them)"
bad $'[functions.l]\ntype = lines\nstart = 0 0 0\nend = 1 1 1\nnPoints = 5\npoints = (1 1 1)' "functions.l.points.*only the keys of type = lines"
bad $'[functions.q]\ntype = curl' "functions.q.type"
bad $'[functions.q]\ntype = Q\ninterval = 3' "functions.q.interval.*only the keys of type = Q"
expect_error "fieldAverage runs in the solver only" "$FIELDKIT_BIN/postProcess" -case run -func average
expect_error "-func nothing: no \[functions.nothing\]" "$FIELDKIT_BIN/postProcess" -case run -func nothing
echo "function_objects: ok"
