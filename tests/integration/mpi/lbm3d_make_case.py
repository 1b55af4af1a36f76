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
Beside the mask, solidDistance: the signed distance to a box whose faces lie 0.1 to 0.4 cells off
the half-way planes of the mask's outer nodes (periodic along z in the periodic variant), for
obstacleBoundary = bouzidi.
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
# The box in cells: x nodes 5..8, y 4..7, z the planes above (unwrapped); faces off half-way.
lo = np.array([4.8, 4.3, planes[0] + 0.1])
hi = np.array([9.2, 7.9, planes[0] + 3.6])
zc, yc, xc = np.meshgrid(np.arange(n[2]) + 0.5, np.arange(n[1]) + 0.5, np.arange(n[0]) + 0.5,
                         indexing="ij")
offset = [xc - (lo[0] + hi[0]) / 2, yc - (lo[1] + hi[1]) / 2, zc - (lo[2] + hi[2]) / 2]
if variant != "walls":
    offset[2] = (offset[2] + n[2] / 2) % n[2] - n[2] / 2  # the nearest periodic image
e = np.stack([np.abs(o) - (h - l) / 2 for o, l, h in zip(offset, lo, hi)])
distance = (np.sqrt(np.sum(np.maximum(e, 0) ** 2, axis=0)) + np.minimum(e.max(axis=0), 0)) * h
if len(sys.argv) <= 3:
    assert np.array_equal(distance < 0, mask == 1)
with h5py.File(os.path.join(d, "0/fields.h5"), "w") as f:
    f.attrs["time"] = np.float64(0)
    f.attrs["step"] = np.int64(0)
    f.attrs["cells"] = np.array(n, dtype=np.int32)
    f.attrs["origin"] = np.zeros(3)
    f.attrs["spacing"] = np.full(3, h)
    f.attrs["solver"] = "test"
    f.create_dataset("U", data=U)
    f.create_dataset("solid", data=mask)
    f.create_dataset("solidDistance", data=distance)
