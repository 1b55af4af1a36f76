#!/bin/bash
# Velocity inlet and pressure outlet (lbm3d, D3Q19 TRT Λ = 3/16): a 2D channel between walls
# y = 0 and y = H (H = 1, 16 cells), 6H long, z periodic, uniform inflow U = 1 at xmin, p = 0 at
# xmax, Re = U H / nu = 10, lattice speed 0.02. At steady state:
#   - the mass flux through every cross-section equals the inflow's (steady continuity), to
#     the steady-state residual (asserted 1e-9 relative; the residual at t = 30 is 1e-11);
#   - in the developed part (x in [3H, 4.5H]) the profile is Poiseuille's with the inflow's mean,
#     u = 6 U y (H - y) / H^2 (asserted within 1 % of U; half-way bounce-back with Λ = 3/16 is
#     exact for the parabola, the rest is the lattice's compressibility at Ma = 0.035), and the
#     pressure gradient is -12 rho nu U / H^2 (within 2 %);
#   - the pressure extrapolated to the outlet face is the prescribed 0 (within 1 % of the
#     channel's pressure drop).
# Usage: inlet_outlet_channel.sh [double | float] [twoLattice | inPlace]   (the population storage,
# default double; the streaming, default twoLattice).
# FP32 storage rounds every population to 6e-8 relative each step; the lattice velocity 0.02 is a
# difference of O(1/18) populations, so velocities and fluxes carry about 1e-5 relative noise:
# the steady and flux bounds become 1e-4 with float, the profile and pressure bounds stay.
set -euo pipefail
precision=${1:-double}
streaming=${2:-twoLattice}
: "${FIELDKIT_BIN:?}" "${FIELDKIT_SCRATCH:?}"
rm -rf "$FIELDKIT_SCRATCH" && mkdir -p "$FIELDKIT_SCRATCH/channel/system" "$FIELDKIT_SCRATCH/channel/constant"
cd "$FIELDKIT_SCRATCH/channel"
cat > system/controlDict <<CD
application = lbm3d
endTime = 30
deltaT = 0.00125
writeInterval = 2
fftwPlanner = estimate
CD
cat > system/meshDict <<MD
cells = 96 16 1
length = 6 1 0.0625
[boundary]
xmin = inlet
xmax = outlet
ymin = wall
ymax = wall
[boundary.xmin]
velocity = 1 0 0
[boundary.xmax]
pressure = 0
MD
printf 'lattice = D3Q19\ncollision = trt\ndiagnosticsInterval = 100\nprecision = %s\nstreaming = %s\n' \
  "$precision" "$streaming" > system/lbm3dDict
printf 'nu = 0.1\nrho = 1\n' > constant/physicalProperties
printf '[initial]\ntype = uniform\nvelocity = 0 0 0\n' > system/setFieldsDict
"$FIELDKIT_BIN/setFields" -case . > log.setFields
"$FIELDKIT_BIN/lbm3d" -case . > log.lbm3d
/usr/bin/python3 - "$precision" <<'PY'
import sys
import numpy as np
import h5py

H, U, nu, rho0, dx, dt = 1.0, 1.0, 0.1, 1.0, 1 / 16, 0.00125
cs2 = (dx / dt) ** 2 / 3  # c_s^2 in physical units
with h5py.File("28/fields.h5") as f:
    U18 = f["U"][()]
with h5py.File("30/fields.h5") as f:
    u = f["U"][()][0]      # (ny, nx, 3)
    rho = f["rho"][()][0]  # (ny, nx)
ok = True
steady_bound, flux_bound = (1e-8, 1e-9) if sys.argv[1] == "double" else (1e-4, 1e-4)
change = np.max(np.abs(u - U18[0])) / U
print(f"steady: max |U(30) - U(28)| = {change:.2e} U")
if change > steady_bound:
    print("FAIL: not steady"); ok = False
ny, nx = rho.shape
y = (np.arange(ny) + 0.5) * dx
x = (np.arange(nx) + 0.5) * dx
flux = (rho * u[:, :, 0]).sum(axis=0) * dx
inflow = flux[0]
spread = np.max(np.abs(flux - inflow)) / inflow
print(f"mass flux through the sections: {flux.min():.8f} .. {flux.max():.8f}, spread {spread:.2e}")
if spread > flux_bound:
    print("FAIL: the mass flux differs between sections"); ok = False
mean = flux / (rho.mean(axis=0) * H)  # mean velocity per section
developed = (x >= 3 * H) & (x <= 4.5 * H)
Ubar = mean[developed].mean()
parabola = 6 * Ubar * y * (H - y) / H**2
profile_err = np.max(np.abs(u[:, developed, 0] - parabola[:, None])) / Ubar
print(f"developed profile (x in [3H, 4.5H]): max |u - 6 Ubar y (H - y)/H^2| = {profile_err:.2e} Ubar, "
      f"Ubar = {Ubar:.6f} (inflow U = {U})")
if profile_err > 0.01:
    print("FAIL: the developed profile is not Poiseuille's"); ok = False
p = cs2 * (rho.mean(axis=0) - rho0)
slope, intercept = np.polyfit(x[developed], p[developed], 1)
expected = -12 * rho0 * nu * Ubar / H**2
print(f"pressure gradient {slope:.5f}, Poiseuille {expected:.5f} ({100 * (slope / expected - 1):+.2f} %)")
if abs(slope / expected - 1) > 0.02:
    print("FAIL: the pressure gradient is not Poiseuille's"); ok = False
outlet = intercept + slope * (nx * dx)
drop = -slope * nx * dx
print(f"pressure extrapolated to the outlet face: {outlet:.5f} (prescribed 0; {100 * abs(outlet) / drop:.2f} % of the drop {drop:.4f})")
if abs(outlet) > 0.01 * drop:
    print("FAIL: the outlet pressure is not the prescribed one"); ok = False
sys.exit(0 if ok else 1)
PY
