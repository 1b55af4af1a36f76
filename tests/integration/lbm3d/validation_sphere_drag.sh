#!/bin/bash
# Sphere drag at Re = 20 and 100 (lbm3d, D3Q19 TRT) against Schiller-Naumann
# Cd = 24/Re (1 + 0.15 Re^0.687): 2.61 and 1.09 (../shared/reference/README.md).
# D = 20 cells, lattice inlet speed 0.05; a channel 11D long (velocity inlet 6D upstream of the
# centre, pressure outlet 5D downstream; SPHERE_UPSTREAM and SPHERE_DOWNSTREAM, in D, change
# them) with periodic sides of width H, i.e. a square array of spheres H apart. The blockage
# correction: Cd is measured at H = 3D, 4D and 6D and fitted by Cd(H) = Cd_inf + a (D/H)^p
# (three points, three unknowns); Cd_inf is compared with 5 %. SPHERE_WIDTHS (default "3 4 6")
# sets the widths H/D; with more than three, the fit through the three widest is the result and
# the fits through the other consecutive triples are printed beside it. SPHERE_LATTICE_SPEED
# (default 0.05) sets the lattice inlet speed, i.e. the Mach number at fixed Re and D;
# SPHERE_PRECISION (default double) the populations' storage (float runs get their own folders);
# SPHERE_SHIFT (default "0 0 0") moves the centre by that many cells along x, y, z, which changes
# which cells the staircase sphere takes (its own folders too); SPHERE_OBSTACLE (default
# halfwayBounceBack) lbm3dDict's obstacleBoundary: bouzidi puts the wall on the true sphere
# along each link (interpolated bounce-back; folders suffixed _bouzidi).
# Cd is the mean over the last quarter of the run (steady flow at these Re; t = 30 D/U for
# Re = 20, 45 for Re = 100, so that the acoustic transient has died out).
# Usage: validation_sphere_drag.sh [RE ...]   (default 20 100). Rerunning it skips finished runs
# and resumes stopped ones from their latest time.
set -euo pipefail
: "${FIELDKIT_BIN:?}" "${FIELDKIT_SCRATCH:?}"
export PATH="$FIELDKIT_BIN:$PATH"
res=("$@")
[ ${#res[@]} -gt 0 ] || res=(20 100)
mkdir -p "$FIELDKIT_SCRATCH"
cd "$FIELDKIT_SCRATCH"

cells_per_d=${SPHERE_CELLS_PER_D:-20} # the smoke check of this script uses 4
upstream=${SPHERE_UPSTREAM:-6}         # inlet to centre, in D (3 raises Cd_inf by 5 %)
downstream=${SPHERE_DOWNSTREAM:-5}     # centre to outlet, in D
streaming=${SPHERE_STREAMING:-inPlace} # bit-identical to twoLattice, and faster
widths=${SPHERE_WIDTHS:-3 4 6}         # H/D, ascending
speed=${SPHERE_LATTICE_SPEED:-0.05}    # lattice inlet speed (Mach = speed / 0.577)
precision=${SPHERE_PRECISION:-double}  # storage of the populations: double | float
obstacle=${SPHERE_OBSTACLE:-halfwayBounceBack} # or bouzidi
suffix="_L${upstream}+${downstream}"
[ "$precision" = double ] || suffix="${suffix}_${precision}"
read -r sx sy sz <<< "${SPHERE_SHIFT:-0 0 0}" # centre shift, in cells
[ "$sx $sy $sz" = "0 0 0" ] || suffix="${suffix}_shift${sx},${sy},${sz}"
[ "$cells_per_d" = 20 ] || suffix="${suffix}_D${cells_per_d}"
[ "$obstacle" = halfwayBounceBack ] || suffix="${suffix}_${obstacle}"
dt=$(awk "BEGIN { print $speed / $cells_per_d }") # U = 1, D = 1
make_case() { # DIR RE H_OVER_D END
  local dir=$1 re=$2 h=$3 end=$4
  local ny=$((h * cells_per_d)) nx=$(((upstream + downstream) * cells_per_d))
  rm -rf "$dir" && mkdir -p "$dir/system" "$dir/constant"
  cat > "$dir/system/controlDict" <<CD
application = lbm3d
endTime = $end
deltaT = $dt
writeInterval = $(awk "BEGIN { print $end / 4 }")
fftwPlanner = estimate
CD
  cat > "$dir/system/meshDict" <<MD
cells = $nx $ny $ny
length = $((upstream + downstream)) $h $h
[boundary]
xmin = inlet
xmax = outlet
[boundary.xmin]
velocity = 1 0 0
MD
  cat > "$dir/system/lbm3dDict" <<LD
lattice = D3Q19
collision = trt
streaming = $streaming
precision = $precision
obstacleBoundary = $obstacle
diagnosticsInterval = 100
referenceVelocity = 1
referenceArea = 0.7853981633974483
LD
  echo "nu = $(awk "BEGIN { printf \"%.17g\", 1 / $re }")" > "$dir/constant/physicalProperties"
  cat > "$dir/system/setFieldsDict" <<SF
[initial]
type = uniform
velocity = 1 0 0
[region.sphere]
shape = sphere
centre = $(awk "BEGIN { d = 1 / $cells_per_d; printf \"%.17g %.17g %.17g\", $upstream + $sx * d, $h / 2 + $sy * d, $h / 2 + $sz * d }")
radius = 0.5
solid = true
SF
}

for re in "${res[@]}"; do
  end=30 # D/U: the inlet-outlet acoustic waves die out slowly (quarter means move by 1-2 % at 10)
  [ "$re" -ge 100 ] && end=45
  for h in $widths; do
    dir="sphere_Re${re}_H${h}${suffix}"
    if [ -d "$dir/$end" ]; then continue; fi
    if [ -f "$dir/log.setFields" ]; then # resume a stopped run (SIGTERM writes the current time)
      echo "resuming $dir"
      sed -i "s/^endTime = .*/endTime = $end/" "$dir/system/controlDict" # a run made shorter
      lbm3d -case "$dir" --controlDict.startFrom=latestTime >> "$dir/log.lbm3d"
    else
      make_case "$dir" "$re" "$h" "$end"
      setFields -case "$dir" > "$dir/log.setFields"
      echo "running $dir"
      lbm3d -case "$dir" > "$dir/log.lbm3d"
    fi
    grep MLUPS "$dir/log.lbm3d" || true
  done
done

SUFFIX="$suffix" WIDTHS="$widths" /usr/bin/python3 - "${res[@]}" <<'PY'
import os, sys
import numpy as np
suffix = os.environ["SUFFIX"]
widths = [int(h) for h in os.environ["WIDTHS"].split()]

def forces(case):
    rows = [l for l in open(f"{case}/postProcessing/forces.csv") if l.strip() and not l.startswith("#")]
    head = rows[0].strip().split(",")
    data = np.array([[float(v) for v in r.split(",")] for r in rows[1:]])
    return {h: data[:, i] for i, h in enumerate(head)}

def fit(lams, cds):
    """Cd = Cd_inf + a lam^p through three points; p by bisection on the ratio of differences."""
    (l1, l2, l3), (c1, c2, c3) = lams, cds
    target = (c1 - c2) / (c2 - c3)
    ratio = lambda p: (l1**p - l2**p) / (l2**p - l3**p)
    lo, hi = 0.05, 8.0
    if not (min(ratio(lo), ratio(hi)) < target < max(ratio(lo), ratio(hi))):
        return None
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if (ratio(mid) - target) * (ratio(lo) - target) > 0: lo = mid
        else: hi = mid
    p = 0.5 * (lo + hi)
    a = (c1 - c2) / (l1**p - l2**p)
    return c3 - a * l3**p, a, p

ok = True
for re in map(int, sys.argv[1:]):
    end = 45 if re >= 100 else 30
    reference = 24 / re * (1 + 0.15 * re**0.687)
    lams, cds = [], []
    print(f"Re = {re}: Schiller-Naumann Cd = {reference:.4f}")
    for h in widths:
        f = forces(f"sphere_Re{re}_H{h}" + suffix)
        t, cd = f["time"], f["Cd"]
        last = cd[t >= 0.75 * end].mean()
        before = cd[(t >= 0.5 * end) & (t < 0.75 * end)].mean()
        lams.append(1 / h); cds.append(last)
        print(f"  H = {h}D: Cd = {last:.4f} (mean over t in [{0.75 * end:g}, {end:g}]; "
              f"change from the quarter before {100 * (last - before) / last:+.2f} %)")
    for first in range(len(widths) - 3):  # the narrower triples, for the fit's sensitivity
        other = fit(lams[first:first + 3], cds[first:first + 3])
        if other:
            print(f"  fit through H = {widths[first:first + 3]} D: Cd_inf = {other[0]:.4f}, "
                  f"p = {other[2]:.3f} ({100 * (other[0] - reference) / reference:+.2f} %)")
    if len(widths) < 3:
        print("  no blockage fit: it needs three widths (SPHERE_WIDTHS)"); ok = False; continue
    result = fit(lams[-3:], cds[-3:])
    if result is None:
        print("  FAIL: Cd(H) is not monotone in D/H; no blockage fit"); ok = False; continue
    cd_inf, a, p = result
    err = (cd_inf - reference) / reference
    print(f"  fit Cd(H) = Cd_inf + a (D/H)^p through H = {widths[-3:]} D: Cd_inf = {cd_inf:.4f}, a = {a:.4f}, p = {p:.3f}; "
          f"error against Schiller-Naumann {100 * err:+.2f} %")
    # the fixed-form fits beside it: wake blockage (D/H)^2 plus solid blockage (D/H)^3
    l3, c3 = np.array(lams[-3:]), np.array(cds[-3:])
    quad_cubic = np.linalg.solve(np.stack([np.ones(3), l3**2, l3**3], axis=1), c3)[0]
    l2, c2 = l3[1:], c3[1:]
    quad = np.linalg.solve(np.stack([np.ones(2), l2**2], axis=1), c2)[0]
    print(f"  fixed forms: Cd_inf + a (D/H)^2 + b (D/H)^3 through H = {widths[-3:]} D: {quad_cubic:.4f} "
          f"({100 * (quad_cubic - reference) / reference:+.2f} %); Cd_inf + a (D/H)^2 through "
          f"H = {widths[-2:]} D: {quad:.4f} ({100 * (quad - reference) / reference:+.2f} %)")
    if abs(err) > 0.05:
        print("  FAIL: Cd_inf not within 5 % of Schiller-Naumann"); ok = False
sys.exit(0 if ok else 1)
PY
