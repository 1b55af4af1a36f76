# Decaying 2D Taylor-Green vortex (METHODS §7) at 64^2, nu = 0.01, to t = 10: E(t)/E(0) within
# 0.5 % of exp(-4 nu t) at every row, for the method $1.
set -eu
source "$FIELDKIT_SOURCE/tests/integration/vortex3d/makeCase.sh"
dir="$FIELDKIT_SCRATCH/taylorGreen2D"
makeCase "$dir" "64 64 1" "$TWO_PI $TWO_PI 0.09817477042468103" 0.01 10 5 taylorGreen2D
printf 'method = %s\ndiagnosticsInterval = 5\n' "$1" > "$dir/system/vortex3dDict"
"$FIELDKIT_BIN/vortex3d" -case "$dir" > "$dir/log"
/usr/bin/python3 "$FIELDKIT_SOURCE/tests/integration/vortex3d/check.py" decay "$dir" 0.04 5e-3
