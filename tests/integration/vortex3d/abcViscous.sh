# Viscous ABC flow (k = 1, nu = 0.05, 16^3 to t = 1): E(t)/E(0) follows exp(-2 nu k^2 t)
# within 0.5 % at every row, for the method $1 and diffusion $2 (spectral, or pse for vic).
set -eu
source "$FIELDKIT_SOURCE/tests/integration/vortex3d/makeCase.sh"
dir="$FIELDKIT_SCRATCH/abcViscous"
makeCase "$dir" "16 16 16" "$TWO_PI $TWO_PI $TWO_PI" 0.05 1 1 abc
printf 'method = %s\ndiffusion = %s\n' "$1" "$2" > "$dir/system/vortex3dDict"
"$FIELDKIT_BIN/vortex3d" -case "$dir" > "$dir/log"
/usr/bin/python3 "$FIELDKIT_SOURCE/tests/integration/vortex3d/check.py" decay "$dir" 0.1 5e-3
