#!/usr/bin/python3
"""Writes an lbm3d case: a lid-driven cube (lid ymax moving along x, walls elsewhere) at rest,
with 0/fields.h5 written here (U = 0, and an optional solid block with a signed distance that
puts its faces off the half-way positions, for interpolated bounce-back), so the tests do not
depend on setFields.  Usage: make_case.py DIR N LID_VELOCITY NU END_TIME WRITE_INTERVAL DELTA_T [solid]"""
import sys, os
import numpy as np
import h5py

d, n, lid, nu, end, write, dt = sys.argv[1], int(sys.argv[2]), *map(float, sys.argv[3:8])
solid = len(sys.argv) > 8 and sys.argv[8] == "solid"
for sub in ("system", "constant", "0"):
    os.makedirs(os.path.join(d, sub), exist_ok=True)
open(os.path.join(d, "system/controlDict"), "w").write(
    f"application = lbm3d\nendTime = {end}\ndeltaT = {dt}\nwriteInterval = {write}\n"
    "fftwPlanner = estimate\n")
faces = "".join(f"{f} = wall\n" for f in ("xmin", "xmax", "ymin", "zmin", "zmax"))
open(os.path.join(d, "system/meshDict"), "w").write(
    f"cells = {n} {n} {n}\nlength = 1 1 1\n[boundary]\n{faces}ymax = movingWall\n"
    f"[boundary.ymax]\nvelocity = {lid} 0 0\n")
open(os.path.join(d, "constant/physicalProperties"), "w").write(f"nu = {nu}\nrho = 1\n")
open(os.path.join(d, "system/lbm3dDict"), "w").write(
    "lattice = D3Q19\ncollision = trt\ndiagnosticsInterval = 10\nwriteStress = true\n"
    + ("referenceVelocity = 1\nreferenceArea = 0.0625\n" if solid else ""))
with h5py.File(os.path.join(d, "0/fields.h5"), "w") as f:
    f.attrs["time"] = np.float64(0)
    f.attrs["step"] = np.int64(0)
    f.attrs["cells"] = np.array([n, n, n], dtype=np.int32)
    f.attrs["origin"] = np.zeros(3)
    f.attrs["spacing"] = np.full(3, 1.0 / n)
    f.attrs["solver"] = "test"
    f.create_dataset("U", data=np.zeros((n, n, n, 3)))
    if solid:
        mask = np.zeros((n, n, n), dtype=np.uint8)
        q = n // 4
        mask[q:2 * q, q:2 * q, q:2 * q] = 1
        f.create_dataset("solid", data=mask)
        # The block's faces 0.2 to 0.4 cells beyond its outer nodes' half-way planes.
        centres = (np.arange(n) + 0.5) / n
        lo = np.array([q - 0.3, q - 0.1, q - 0.2]) / n
        hi = np.array([2 * q + 0.4, 2 * q + 0.2, 2 * q + 0.1]) / n
        z, y, x = np.meshgrid(centres, centres, centres, indexing="ij")
        e = np.stack([np.abs(p - (l + h) / 2) - (h - l) / 2
                      for p, l, h in zip((x, y, z), lo, hi)])
        distance = np.sqrt(np.sum(np.maximum(e, 0) ** 2, axis=0)) + np.minimum(e.max(axis=0), 0)
        assert np.array_equal(distance < 0, mask == 1)
        f.create_dataset("solidDistance", data=distance)
