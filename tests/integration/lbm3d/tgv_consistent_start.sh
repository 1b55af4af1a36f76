#!/usr/bin/env bash
# lbm3d's consistent start (issue 20, lbm3dDict.initialisation = consistent, the default): the
# populations start from f_eq(rho, U) plus the non-equilibrium part of U's strain rate, with rho
# from setFields' p, so the 2D Taylor-Green vortex (the demo's case: cases/taylorGreen2D, nu =
# 0.05, TRT, D3Q19, to t = 5) follows E(0) exp(-4 nu t) from its first row: within 0.3 % at
# every row on 32^2 (deltaT = 0.01, the demo's) and within 0.1 % on 64^2 with deltaT = 0.0025.
# The equilibrium start's error is printed beside it (-1.85 % at the first row on 32^2: the
# missing stress rings as sound).
set -euo pipefail
: "${FIELDKIT_BIN:?}" "${FIELDKIT_SOURCE:?}" "${FIELDKIT_SCRATCH:?}"
export PATH="$FIELDKIT_BIN:$PATH"
mkdir -p "$FIELDKIT_SCRATCH"
two_pi=6.283185307179586
run() { # name cells deltaT initialisation
  local d="$FIELDKIT_SCRATCH/$1"
  rm -rf "$d" && cp -r "$FIELDKIT_SOURCE/cases/taylorGreen2D/template" "$d"
  sed -i 's/^application = .*/application = lbm3d/' "$d/system/controlDict"
  printf 'cells = %s %s 1\nlength = %s %s %s\n' "$2" "$2" "$two_pi" "$two_pi" \
    "$(awk "BEGIN { printf \"%.17g\", $two_pi / $2 }")" > "$d/system/meshDict"
  echo "initialisation = $4" >> "$d/system/lbm3dDict"
  setFields -case "$d" > "$d/log.setFields"
  lbm3d -case "$d" --controlDict.deltaT="$3" --controlDict.endTime=5 > "$d/log.lbm3d"
}
run consistent_32 32 0.01 consistent
run equilibrium_32 32 0.01 equilibrium
run consistent_64 64 0.0025 consistent
/usr/bin/python3 - "$FIELDKIT_SCRATCH" <<'PYEOF'
import os, sys, numpy as np
sys.path.insert(0, os.environ["FIELDKIT_SOURCE"] + "/tests/integration/pic3d")
from fkcsv import load_csv
ok = True
for name, bound in (("consistent_32", 0.003), ("equilibrium_32", None), ("consistent_64", 0.001)):
    d = load_csv(f"{sys.argv[1]}/{name}/postProcessing/diagnostics.csv")
    t, E = d["time"], d["kineticEnergy"]
    r = E / (E[0] * np.exp(-4 * 0.05 * t))
    worst = np.max(np.abs(r[1:] - 1))
    print(f"{name}: E/(E0 exp(-4 nu t)) at the first row (t = {t[1]:g}) {r[1]:.5f}, at t = {t[-1]:g} "
          f"{r[-1]:.5f}; max deviation {worst:.5f}" + (f" (bound {bound})" if bound else " (printed)"))
    if bound is not None and not worst <= bound:
        print(f"FAIL: {name} leaves the exact decay by more than {bound}"); ok = False
sys.exit(0 if ok else 1)
PYEOF
