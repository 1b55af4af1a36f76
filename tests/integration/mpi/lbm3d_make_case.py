#!/usr/bin/python3
"""Writes a small lbm3d case for the -parallel tests: 16 x 12 x 13 cells (13 planes: slabs of
7 + 6 on 2 ranks and 5 + 5 + 3 on 3, uneven), dx = 1/16, tau = 0.8 (nu = 0.01, deltaT = 5/128),
TRT, a body force along x and a shear wave in U (so populations stream across every slab face),
an obstacle box across slab faces, 30 steps written every 15.
  walls:    x periodic, y walls, zmin wall, zmax movingWall (lattice velocity 0.05 along x);
            the obstacle spans planes 4..7 (across the faces 4|5 on 3 ranks and 6|7 on 2).
  periodic: every face periodic; the obstacle spans planes 11, 12, 0, 1 (across the periodic z
            face, which joins the last rank to the first).
  NZ (optional, default 13): fewer planes, e.g. 5 for slabs of 2 + 2 + 1 on 3 ranks (a slab of
            one plane, on the moving lid); the obstacle keeps its planes below NZ.
usage: lbm3d_make_case.py DIR walls|periodic [NZ]"""
import os
import sys

import h5py
import numpy as np

d, variant = sys.argv[1], sys.argv[2]
n = (16, 12, int(sys.argv[3]) if len(sys.argv) > 3 else 13)  # x y z
h = 1.0 / 16
for sub in ("system", "constant", "0"):
    os.makedirs(os.path.join(d, sub), exist_ok=True)
dt = 5.0 / 128
open(os.path.join(d, "system/controlDict"), "w").write(
    f"application = lbm3d\nendTime = {30 * dt}\ndeltaT = {dt}\nwriteInterval = {15 * dt}\n"
    "fftwPlanner = estimate\n")
length = " ".join(str(c * h) for c in n)
if variant == "walls":
    boundary = ("[boundary]\nxmin = periodic\nxmax = periodic\nymin = wall\nymax = wall\n"
                "zmin = wall\nzmax = movingWall\n[boundary.zmax]\nvelocity = 0.08 0 0\n")
else:
    boundary = "".join(f"{f} = periodic\n" for f in ("[boundary]\nxmin", "xmax", "ymin", "ymax",
                                                       "zmin", "zmax"))
open(os.path.join(d, "system/meshDict"), "w").write(
    f"cells = {n[0]} {n[1]} {n[2]}\nlength = {length}\n{boundary}")
open(os.path.join(d, "constant/physicalProperties"), "w").write("nu = 0.01\nrho = 1\ng = 0.02 0.01 0\n")
open(os.path.join(d, "system/lbm3dDict"), "w").write(
    "lattice = D3Q19\ncollision = trt\ndiagnosticsInterval = 5\nwriteStress = true\n"
    "referenceVelocity = 0.08\nreferenceArea = 0.0625\n")
z = (np.arange(n[2]) + 0.5) * h
y = (np.arange(n[1]) + 0.5) * h
U = np.zeros((n[2], n[1], n[0], 3))
U[..., 0] = 0.03 * np.sin(2 * np.pi * z / (n[2] * h))[:, None, None]
U[..., 2] = 0.02 * np.cos(2 * np.pi * y / (n[1] * h))[None, :, None]
mask = np.zeros((n[2], n[1], n[0]), dtype=np.uint8)
planes = [4, 5, 6, 7] if variant == "walls" else [11, 12, 0, 1]
for k in planes:
    if k < n[2]:
        mask[k, 4:8, 5:9] = 1
U[mask == 1] = 0
with h5py.File(os.path.join(d, "0/fields.h5"), "w") as f:
    f.attrs["time"] = np.float64(0)
    f.attrs["step"] = np.int64(0)
    f.attrs["cells"] = np.array(n, dtype=np.int32)
    f.attrs["origin"] = np.zeros(3)
    f.attrs["spacing"] = np.full(3, h)
    f.attrs["solver"] = "test"
    f.create_dataset("U", data=U)
    f.create_dataset("solid", data=mask)
