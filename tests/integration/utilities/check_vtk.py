#!/usr/bin/python3
"""Reads toVTK's output back with VTK's own readers and checks it against the HDF5 files.

  check_vtk.py CASE --times 0 0.5 1 [--fields U p ...] [--fields-at TIME U f ...]

The .pvd is parsed as XML; every .vti/.vtp it lists is read with vtkXMLImageDataReader /
vtkXMLPolyDataReader. Asserted: the .pvd lists exactly the given times (grid part 0, particle
part 1 where particles.h5 exists); each image has the grid's points, origin and spacing; each
cell array equals its HDF5 dataset exactly (values, components, element type), and the arrays
are exactly --fields (or --fields-at for one time); particles' points equal x and their point
data v, mass, C (9 components) and alpha equal the datasets; TimeValue equals the time.
"""
import argparse
import os
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLPolyDataReader

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def time_dir(case, t):
    for name in os.listdir(case):
        try:
            if float(name) == t and os.path.isdir(os.path.join(case, name)):
                return os.path.join(case, name)
        except ValueError:
            pass
    return None


def as_cells(data):
    """HDF5 dataset -> (cells, components) in VTK's cell order (x fastest)."""
    return data.reshape(data.shape[0] * data.shape[1] * data.shape[2], -1)


def read(reader_type, path):
    r = reader_type()
    r.SetFileName(path)
    r.Update()
    check(r.GetErrorCode() == 0, f"{path}: VTK reader error {r.GetErrorCode()}")
    return r.GetOutput()


def check_image(path, fields_h5, time, expected_fields):
    image = read(vtkXMLImageDataReader, path)
    with h5py.File(fields_h5, "r") as f:
        cells = list(f.attrs["cells"])
        check(list(image.GetDimensions()) == [c + 1 for c in cells],
              f"{path}: dimensions {image.GetDimensions()} for cells {cells}")
        check(np.allclose(image.GetOrigin(), f.attrs["origin"], rtol=0, atol=0),
              f"{path}: origin {image.GetOrigin()}")
        check(np.array_equal(image.GetSpacing(), f.attrs["spacing"]),
              f"{path}: spacing {image.GetSpacing()}")
        cd = image.GetCellData()
        names = sorted(cd.GetArrayName(i) for i in range(cd.GetNumberOfArrays()))
        check(names == sorted(expected_fields), f"{path}: arrays {names}, expected "
              f"{sorted(expected_fields)}")
        for name in names:
            array = vtk_to_numpy(cd.GetArray(name))
            data = f[name][...]
            if data.ndim == 4 and list(data.shape[1:]) == cells[::-1] and \
                    list(data.shape[:3]) != cells[::-1]:
                data = np.moveaxis(data, 0, -1)  # component-major (n, nz, ny, nx)
            stored = as_cells(data)
            array = array.reshape(stored.shape[0], -1)
            check(array.dtype == stored.dtype, f"{path}: {name} is {array.dtype}, "
                  f"HDF5 holds {stored.dtype}")
            check(array.shape == stored.shape, f"{path}: {name} shape {array.shape}, "
                  f"expected {stored.shape}")
            check(array.shape == stored.shape and np.array_equal(array, stored),
                  f"{path}: {name} values differ from {fields_h5}")
    tv = image.GetFieldData().GetArray("TimeValue")
    check(tv is not None and tv.GetValue(0) == time, f"{path}: TimeValue is not {time}")


def check_particles(path, particles_h5, time):
    poly = read(vtkXMLPolyDataReader, path)
    with h5py.File(particles_h5, "r") as f:
        x = f["x"][...]
        check(poly.GetNumberOfPoints() == len(x), f"{path}: {poly.GetNumberOfPoints()} points, "
              f"expected {len(x)}")
        check(poly.GetNumberOfVerts() == len(x), f"{path}: {poly.GetNumberOfVerts()} vertices")
        check(np.array_equal(vtk_to_numpy(poly.GetPoints().GetData()), x),
              f"{path}: points differ from x")
        pd = poly.GetPointData()
        for name in ("v", "mass", "C", "alpha"):
            if name not in f:
                check(pd.GetArray(name) is None, f"{path}: array {name} not in {particles_h5}")
                continue
            stored = f[name][...].reshape(len(x), -1)
            array = pd.GetArray(name)
            check(array is not None, f"{path}: no point array {name}")
            if array is None:
                continue
            array = vtk_to_numpy(array).reshape(len(x), -1)
            check(np.array_equal(array, stored), f"{path}: {name} differs from {particles_h5}")
    tv = poly.GetFieldData().GetArray("TimeValue")
    check(tv is not None and tv.GetValue(0) == time, f"{path}: TimeValue is not {time}")


def main():
    a = argparse.ArgumentParser()
    a.add_argument("case")
    a.add_argument("--times", type=float, nargs="+", required=True)
    a.add_argument("--fields", nargs="+", default=[])
    a.add_argument("--fields-at", nargs="+", default=None)
    o = a.parse_args()
    case = o.case.rstrip("/")
    name = os.path.basename(os.path.abspath(case))
    pvd = os.path.join(case, "VTK", name + ".pvd")
    root = ET.parse(pvd).getroot()
    check(root.tag == "VTKFile" and root.get("type") == "Collection", f"{pvd}: not a collection")
    entries = [(float(d.get("timestep")), int(d.get("part")), d.get("file"))
               for d in root.iter("DataSet")]
    check(sorted({t for t, _, _ in entries}) == sorted(o.times),
          f"{pvd}: times {sorted({t for t, _, _ in entries})}, expected {sorted(o.times)}")
    special = {}
    if o.fields_at:
        special[float(o.fields_at[0])] = o.fields_at[1:]
    for t in o.times:
        d = time_dir(case, t)
        check(d is not None, f"no time directory for {t}")
        parts = {p: f for tt, p, f in entries if tt == t}
        check(0 in parts, f"{pvd}: no grid file for time {t}")
        if 0 in parts:
            check_image(os.path.join(case, "VTK", parts[0]), os.path.join(d, "fields.h5"), t,
                        special.get(t, o.fields))
        has_particles = os.path.exists(os.path.join(d, "particles.h5"))
        check((1 in parts) == has_particles, f"{pvd}: particle part for time {t}: {1 in parts}")
        if 1 in parts and has_particles:
            check_particles(os.path.join(case, "VTK", parts[1]), os.path.join(d, "particles.h5"), t)
    for f in failures:
        print("FAIL:", f)
    print(f"check_vtk: {len(entries)} files checked, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
