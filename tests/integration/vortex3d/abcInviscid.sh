# Inviscid ABC flow (METHODS §7, k = 1, A = B = C = 1) is steady: over t = 1 the relative
# energy loss is <= 2e-3 at 32^3 and falls at third order from 16^3 to 32^3, for the method
# given as $1 (maxCo 0.5, lagrangianCfl 0.5, rk3; vic remeshes every step with M4', covector
# samples with lagrange6). The 32^3 -> 64^3 order is the `long` variant (argument 64).
# Orders: covector's quintic kernel loses (k dx)^6 per step, (k dx)^6/dt ~ dx^5 over t = 1;
# vic's M4' remeshing (exact for quadratics) loses (k dx)^4 per remesh, dx^3 over t = 1,
# approached from below by its (k dx)^2 correction (measured 2.98 at 16->32, 2.99 at 32->64):
# vic asserts 2.9, which a second-order method (2) cannot reach; covector asserts 3.
set -eu
source "$FIELDKIT_SOURCE/tests/integration/vortex3d/makeCase.sh"
method=$1
fine=${2:-32}
coarse=$((fine / 2))
check="/usr/bin/python3 $FIELDKIT_SOURCE/tests/integration/vortex3d/check.py"
for n in $coarse $fine; do
    dir="$FIELDKIT_SCRATCH/abc$n"
    makeCase "$dir" "$n $n $n" "$TWO_PI $TWO_PI $TWO_PI" 0 1 1 abc
    printf 'method = %s\n' "$method" > "$dir/system/vortex3dDict"
    "$FIELDKIT_BIN/vortex3d" -case "$dir" > "$dir/log"
done
$check loss "$FIELDKIT_SCRATCH/abc$fine" 2e-3
minimum=3
[ "$method" = vic ] && minimum=2.9
$check order "$FIELDKIT_SCRATCH/abc$coarse" "$FIELDKIT_SCRATCH/abc$fine" $minimum
