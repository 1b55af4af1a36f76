#!/usr/bin/env bash
# Function objects under -parallel (issue 19): lbm3d's sphereDrag case at 32 x 16 x 16 (the
# sphere across the slab faces of 2 and 3 ranks) with probes (one point on a slab face), a line
# along z through every slab, vorticity, Q, lambda2, magU (central differences across the slab
# faces), fieldAverage and forceCoefficients, on 1 (serial), 2 and 3 ranks. lbm3d's fields are
# the serial run's bit for bit on any rank count, so every probe row, line file and fields.h5
# (derived fields and averages included) must be too; the coefficients are sums over the ranks
# (another order), equal to 1e-12 relative. And the spectral derivatives of a periodic box
# (FFTW-MPI on the ranks): the Taylor-Green vortex's omega and Q on 2 ranks equal the serial
# ones to 1e-12 of their largest value.
# Usage: function_objects_parallel.sh MPIEXEC
set -euo pipefail
mpiexec=$1
py=/usr/bin/python3
mpirun() { "$mpiexec" --allow-run-as-root --oversubscribe -np "$@"; }
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$FIELDKIT_SCRATCH" && mkdir -p "$FIELDKIT_SCRATCH" && cd "$FIELDKIT_SCRATCH"
export OMP_NUM_THREADS=1
src="$FIELDKIT_SOURCE/cases/sphereDrag"
make_case() {
  mkdir -p "$1" && cp -r "$src/system" "$src/constant" "$1/"
  sed -i 's/^cells = .*/cells = 32 16 16/' "$1/system/meshDict"
  sed -i -e 's/^deltaT = .*/deltaT = 0.003125/' -e 's/^endTime = .*/endTime = 0.1/' \
    -e 's/^writeInterval = .*/writeInterval = 0.05/' "$1/system/controlDict"
  cat >>"$1/system/controlDict" <<'DICT'

[functions.points]
type = probes
points = (0.8 0.5 0.5) (1.2 0.3 0.53125) (0.3 0.7 0.9)
fields = U p rho

[functions.alongZ]
type = lines
start = 0.75 0.5 0
end = 0.75 0.5 1
nPoints = 33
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

[functions.forces]
type = forceCoefficients
DICT
  "$FIELDKIT_BIN/setFields" -case "$1" >"$1/log.setFields"
}
make_case serial
"$FIELDKIT_BIN/lbm3d" -case serial >serial/log.lbm3d
for ranks in 2 3; do
  make_case ranks$ranks
  mpirun $ranks "$FIELDKIT_BIN/lbm3d" -case ranks$ranks -parallel >ranks$ranks/log.lbm3d
  grep -q "nProcs : $ranks rank" ranks$ranks/log.lbm3d || fail "ranks$ranks: not on $ranks ranks"
  for f in points/U points/p points/rho alongZ/0.05/U alongZ/0.1/p; do
    cmp "serial/postProcessing/$f.csv" "ranks$ranks/postProcessing/$f.csv" ||
      fail "$f.csv on $ranks ranks differs from the serial run's"
  done
  for t in 0.05 0.1; do
    $py "$FIELDKIT_SOURCE/tests/integration/mpi/compare_h5.py" serial/$t/fields.h5 ranks$ranks/$t/fields.h5 ||
      fail "$t/fields.h5 on $ranks ranks differs from the serial run's"
  done
  $py - serial ranks$ranks <<'PY' || fail "forceCoefficients on the ranks differ"
import sys
def rows(d):
    return [l.strip().split(",") for l in open(f"{d}/postProcessing/forces/coefficients.csv") if not l.startswith("#")]
a, b = rows(sys.argv[1]), rows(sys.argv[2])
assert a[0] == b[0] and len(a) == len(b) == 34, (a[0], len(a), len(b))
scale = max(abs(float(r[1])) for r in a[1:])
worst = max(abs(float(x) - float(y)) for ra, rb in zip(a[1:], b[1:]) for x, y in zip(ra, rb))
print(f"{sys.argv[2]}: coefficients within {worst / scale:.2g} of the largest Cd")
sys.exit(0 if worst <= 1e-12 * scale else 1)
PY
done

# The spectral derivatives on the slabs of a periodic box.
mkdir -p tgv/system tgv/constant
cp "$FIELDKIT_SOURCE"/cases/taylorGreen3D/system/{controlDict,meshDict,setFieldsDict} tgv/system/
cp "$FIELDKIT_SOURCE/cases/taylorGreen3D/constant/physicalProperties" tgv/constant/
cp "$FIELDKIT_SOURCE/cases/taylorGreen2D/template/system/lbm3dDict" tgv/system/
sed -i -e 's/^application = .*/application = lbm3d/' -e 's/^endTime = .*/endTime = 0.04/' \
  -e 's/^deltaT = .*/deltaT = 0.02/' -e 's/^writeInterval = .*/writeInterval = 0.04/' \
  -e '/^maxCo/d' tgv/system/controlDict
printf '\n[functions.vorticity]\ntype = vorticity\n\n[functions.Q]\ntype = Q\n' >>tgv/system/controlDict
sed -i 's/^cells = .*/cells = 16 16 16/' tgv/system/meshDict
sed -i 's/^nu = .*/nu = 0.01/' tgv/constant/physicalProperties
cp -r tgv tgv2
"$FIELDKIT_BIN/setFields" -case tgv >/dev/null && "$FIELDKIT_BIN/lbm3d" -case tgv >tgv/log.lbm3d
"$FIELDKIT_BIN/setFields" -case tgv2 >/dev/null && mpirun 2 "$FIELDKIT_BIN/lbm3d" -case tgv2 -parallel >tgv2/log.lbm3d
grep -q "vorticity vorticity: omega into fields.h5 at each write (spectral derivatives)" tgv2/log.lbm3d ||
  fail "the periodic box's derived fields are not spectral"
$py - <<'PY' || fail "spectral derived fields on 2 ranks differ from the serial ones"
import h5py, numpy as np, sys
a, b = h5py.File("tgv/0.04/fields.h5"), h5py.File("tgv2/0.04/fields.h5")
bad = []
for d in ("omega", "Q"):
    x, y = a[d][()], b[d][()]
    rel = np.abs(x - y).max() / np.abs(x).max()
    print(f"{d}: 2 ranks within {rel:.2g} of the serial field's largest value")
    if not rel <= 1e-12: bad.append(d)
sys.exit(1 if bad else 0)
PY
echo "function_objects_parallel: ok"
