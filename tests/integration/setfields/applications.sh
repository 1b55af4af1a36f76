# setFields writes the start directory each solver expects (datasets, shapes, attributes,
# particles, the .xmf), and logs what it wrote ending with End.
source "$(dirname "$0")/common.sh"
PY=/usr/bin/python3
L=6.283185307179586

# pic3d: 2D Taylor-Green, particles only in a sphere (a blob), 4 per cell.
c=$FIELDKIT_SCRATCH/pic3dBlob
makeCase "$c" pic3d "8 8 1" "$L $L 0.785398163397448"
cat > "$c/system/setFieldsDict" <<EOF2
[initial]
type = taylorGreen2D
U0 = 2
seedParticles = false
[region.blob]
shape = cylinder
centre = 3.14159 3.14159 0
axis = 0 0 1
radius = 1.5
seedParticles = true
EOF2
printf 'particlesPerCell = 4\n' > "$c/system/pic3dDict"
"$SETFIELDS" -case "$c" > "$c/log.setFields"
# centres (i + 1/2) L/8 within 1.5 of the middle: 12 cells, 4 particles each
$PY "$HERE/check_start.py" "$c" 0 pic3d particles=48 energy=1.0
grep -q "^End$" "$c/log.setFields"
grep -q "particles = 48" "$c/log.setFields"

# lbm3d: walls, uniform flow around a solid sphere.
c=$FIELDKIT_SCRATCH/lbm3dSphere
makeCase "$c" lbm3d "8 8 8" "1 1 1" wall
cat > "$c/system/setFieldsDict" <<EOF2
[initial]
type = uniform
velocity = 0.05 0 0
[region.sphere]
shape = sphere
centre = 0.5 0.5 0.5
radius = 0.2
solid = true
EOF2
"$SETFIELDS" -case "$c" > "$c/log.setFields"
# centres (i + 1/2)/8 within 0.2 of 0.5: the 8 cells around the middle
$PY "$HERE/check_start.py" "$c" 0 lbm3d solidCells=8 sphere=0.5,0.5,0.5,0.2

# vortex3d: a 3D Taylor-Green vortex (E = 1/8), start time 0.5 named with timePrecision.
c=$FIELDKIT_SCRATCH/vortex3dTgv
makeCase "$c" vortex3d "8 8 8" "$L $L $L"
printf 'startTime = 0.5\n' >> "$c/system/controlDict"
sed -i 's/^endTime = 1/endTime = 2/' "$c/system/controlDict"
printf '[initial]\ntype = taylorGreen3D\n' > "$c/system/setFieldsDict"
"$SETFIELDS" -case "$c" > "$c/log.setFields"
$PY "$HERE/check_start.py" "$c" 0.5 vortex3d energy=0.125
grep -q "enstrophy(0) = 0.375" "$c/log.setFields"

# vortex3d: two rings (leapfrogging) and an override from the command line.
c=$FIELDKIT_SCRATCH/vortex3dRings
makeCase "$c" vortex3d "16 16 16" "$L $L $L"
cat > "$c/system/setFieldsDict" <<EOF2
[initial]
type = vortexRing
[ring.front]
radius = 1
delta = 0.4
centre = 3.14159 3.14159 2.5
[ring.back]
radius = 1
delta = 0.4
centre = 3.14159 3.14159 3.5
EOF2
"$SETFIELDS" -case "$c" --setFieldsDict.ring.back.circulation=2 > "$c/log.setFields"
$PY "$HERE/check_start.py" "$c" 0 vortex3d
grep -q "Poisson" "$c/log.setFields"
"$FIELDKIT_BIN/vortex3d" -case "$c" --controlDict.endTime=0.02 > "$c/log.vortex3d"
grep -q "^End$" "$c/log.vortex3d"

# pic3d: a random solenoidal field of the target energy, the same bits from the same seed (two
# cases), and pic3d starts from what setFields wrote.
for n in 1 2; do
    c=$FIELDKIT_SCRATCH/pic3dRandom$n
    makeCase "$c" pic3d "16 16 1" "1 1 0.0625"
    sed -i 's/^endTime = 1/endTime = 0.01/' "$c/system/controlDict"
    printf '[initial]\ntype = randomSolenoidal\nenergy = 0.02\nseed = 5\n' > "$c/system/setFieldsDict"
    printf 'particlesPerCell = 1\n' > "$c/system/pic3dDict"
    "$SETFIELDS" -case "$c" > "$c/log.setFields"
    $PY "$HERE/check_start.py" "$c" 0 pic3d particles=256 energy=0.02
done
$PY - "$FIELDKIT_SCRATCH" <<'EOF2'
import sys, h5py, numpy as np
a, b = (h5py.File(f"{sys.argv[1]}/pic3dRandom{n}/0/fields.h5")["U"][...] for n in (1, 2))
assert np.array_equal(a, b), "randomSolenoidal differs between two runs with the same seed"
EOF2
"$FIELDKIT_BIN/pic3d" -case "$FIELDKIT_SCRATCH/pic3dRandom1" > "$FIELDKIT_SCRATCH/pic3dRandom1/log.pic3d"
grep -q "^End$" "$FIELDKIT_SCRATCH/pic3dRandom1/log.pic3d"

# -help documents the dictionary.
"$SETFIELDS" -help > "$FIELDKIT_SCRATCH/help"
grep -q "region.NAME" "$FIELDKIT_SCRATCH/help"
echo "setfields_applications: OK"
