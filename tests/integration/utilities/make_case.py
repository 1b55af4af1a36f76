#!/usr/bin/python3
"""Writes a small fieldkit case for the utility tests: the dictionaries and time directories
whose fields.h5 (and particles.h5) are laid out as libfield's FieldFileWriter and
writeParticles lay them out (float64 datasets, chunked, shuffle + deflate + Fletcher32; file
attributes time, step, cells, origin, spacing, solver).

  make_case.py DIR --cells NX NY NZ [--length L] [--times 0 0.5 1] [--field tgv3d|tgv2d]
               [--extra] [--particles] [--application pic3d] [--endTime T] [--deltaT DT]
               [--writeInterval W] [--transfer apic] [--nu NU] [--fftwPlanner estimate]

--extra adds datasets of the other solvers: rho, solid (uint8), omega, stress (nz,ny,nx,6) and
component-major populations f (19,nz,ny,nx) as float32. --particles adds particles.h5 with C and
alpha. Values differ per time so that a mix-up of times shows.
"""
import argparse
import os

import h5py
import numpy as np


def write_dict(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def attrs(f, time, step, cells, origin, spacing, solver):
    f.attrs["time"] = np.float64(time)
    f.attrs["step"] = np.int64(step)
    f.attrs["cells"] = np.array(cells, dtype=np.int32)
    f.attrs["origin"] = np.array(origin, dtype=np.float64)
    f.attrs["spacing"] = np.array(spacing, dtype=np.float64)
    f.attrs["solver"] = np.bytes_(solver)


def dataset(f, name, data):
    f.create_dataset(name, data=data, chunks=True, shuffle=True, compression="gzip",
                     fletcher32=True)


def velocity(kind, x, y, z, amplitude):
    if kind == "tgv3d":
        u = amplitude * np.sin(x) * np.cos(y) * np.cos(z)
        v = -amplitude * np.cos(x) * np.sin(y) * np.cos(z)
    else:
        u = amplitude * np.sin(x) * np.cos(y)
        v = -amplitude * np.cos(x) * np.sin(y)
    return np.stack([u, v, np.zeros_like(u)], axis=-1)


def main():
    a = argparse.ArgumentParser()
    a.add_argument("dir")
    a.add_argument("--cells", type=int, nargs=3, required=True)
    a.add_argument("--length", type=float, default=2 * np.pi)
    a.add_argument("--times", type=float, nargs="+", default=[0.0])
    a.add_argument("--field", default="tgv3d")
    a.add_argument("--extra", action="store_true")
    a.add_argument("--particles", action="store_true")
    a.add_argument("--application", default="pic3d")
    a.add_argument("--endTime", type=float, default=1.0)
    a.add_argument("--deltaT", type=float, default=0.05)
    a.add_argument("--writeInterval", type=float, default=0.5)
    a.add_argument("--transfer", default="apic")
    a.add_argument("--nu", type=float, default=0.01)
    a.add_argument("--fftwPlanner", default="estimate")
    o = a.parse_args()

    nx, ny, nz = o.cells
    L = o.length
    h = L / np.array([nx, ny, nz], dtype=np.float64)
    write_dict(os.path.join(o.dir, "system/controlDict"),
               f"application = {o.application}\nstartTime = 0\nendTime = {o.endTime}\n"
               f"deltaT = {o.deltaT}\nwriteInterval = {o.writeInterval}\n"
               f"fftwPlanner = {o.fftwPlanner}\n")
    write_dict(os.path.join(o.dir, "system/meshDict"),
               f"cells = {nx} {ny} {nz}\nlength = {L!r} {L!r} {L!r}\n")
    write_dict(os.path.join(o.dir, "constant/physicalProperties"), f"nu = {o.nu}\nrho = 1\n")
    write_dict(os.path.join(o.dir, "system/pic3dDict"),
               f"transfer = {o.transfer}\nkernel = quadratic\nparticlesPerCell = 8\n"
               "advection = euler\n")

    # Cell centres, arrays (nz, ny, nx) as the files store them.
    zc, yc, xc = np.meshgrid((np.arange(nz) + 0.5) * h[2], (np.arange(ny) + 0.5) * h[1],
                             (np.arange(nx) + 0.5) * h[0], indexing="ij")
    rng = np.random.default_rng(7)
    for step, t in enumerate(o.times):
        name = f"{t:.6g}"
        d = os.path.join(o.dir, name)
        os.makedirs(d, exist_ok=True)
        amplitude = np.exp(-t)
        with h5py.File(os.path.join(d, "fields.h5"), "w") as f:
            attrs(f, t, step, (nx, ny, nz), (0.0, 0.0, 0.0), h, o.application)
            dataset(f, "U", velocity(o.field, xc, yc, zc, amplitude))
            dataset(f, "p", amplitude * np.cos(2 * xc) + np.cos(2 * yc))
            if o.extra:
                dataset(f, "rho", 1.0 + 0.1 * np.sin(xc + t))
                dataset(f, "solid", (xc < h[0]).astype(np.uint8))
                dataset(f, "omega", rng.standard_normal((nz, ny, nx, 3)))
                dataset(f, "stress", rng.standard_normal((nz, ny, nx, 6)))
                dataset(f, "f", rng.standard_normal((19, nz, ny, nx)).astype(np.float32))
        if o.particles:
            n = 50
            with h5py.File(os.path.join(d, "particles.h5"), "w") as f:
                attrs(f, t, step, (nx, ny, nz), (0.0, 0.0, 0.0), h, o.application)
                dataset(f, "x", rng.uniform(0, L, (n, 3)))
                dataset(f, "v", rng.standard_normal((n, 3)))
                dataset(f, "mass", rng.uniform(0.5, 1.5, n))
                dataset(f, "C", rng.standard_normal((n, 3, 3)))
                dataset(f, "alpha", rng.standard_normal((n, 3)))


if __name__ == "__main__":
    main()
