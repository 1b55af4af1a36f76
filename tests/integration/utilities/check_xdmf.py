#!/usr/bin/python3
"""Checks a case's XDMF index <case>.xmf against its HDF5 files (Debian 12's VTK has no XDMF
reader, so every dataset it references is checked instead).

  check_xdmf.py CASE

Asserted: a temporal collection with one uniform grid per time directory holding fields.h5,
in time order, named by the directory, Time equal to the directory's time (and to the file's
time attribute at the name's precision); a 3DCoRectMesh of nz+1 ny+1 nx+1 nodes with origin and
spacing slowest-first; one cell-centred attribute for every point-major grid dataset of the file
and no other, each DataItem naming an existing file and dataset with its exact shape, number
type and precision, and an AttributeType matching its component count.
"""
import os
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def times_with_fields(case):
    out = []
    for name in os.listdir(case):
        try:
            t = float(name)
        except ValueError:
            continue
        if os.path.isfile(os.path.join(case, name, "fields.h5")) and not name.startswith("."):
            out.append((t, name))
    return [name for _, name in sorted(out)]


def main():
    case = sys.argv[1].rstrip("/")
    name = os.path.basename(os.path.abspath(case))
    xmf = os.path.join(case, name + ".xmf")
    root = ET.parse(xmf).getroot()
    collection = root.find("Domain/Grid")
    check(collection.get("GridType") == "Collection" and
          collection.get("CollectionType") == "Temporal", "not a temporal collection")
    grids = collection.findall("Grid")
    expected_times = times_with_fields(case)
    check([g.get("Name") for g in grids] == expected_times,
          f"grids {[g.get('Name') for g in grids]}, time directories {expected_times}")
    attribute_types = {1: "Scalar", 3: "Vector", 6: "Tensor6", 9: "Tensor"}
    referenced = 0
    for g in grids:
        tname = g.get("Name")
        fields_h5 = os.path.join(case, tname, "fields.h5")
        with h5py.File(fields_h5, "r") as f:
            cells = [int(c) for c in f.attrs["cells"]]
            t = float(g.find("Time").get("Value"))
            check(t == float(tname), f"{tname}: Time {t}")
            check(abs(t - f.attrs["time"]) <= 1e-5 * max(1.0, abs(t)),
                  f"{tname}: Time {t} but the file says {f.attrs['time']}")
            topo = g.find("Topology")
            check(topo.get("TopologyType") == "3DCoRectMesh", f"{tname}: topology")
            check([int(v) for v in topo.get("Dimensions").split()] ==
                  [cells[2] + 1, cells[1] + 1, cells[0] + 1], f"{tname}: node counts")
            geometry = g.find("Geometry")
            check(geometry.get("GeometryType") == "ORIGIN_DXDYDZ", f"{tname}: geometry type")
            items = {i.get("Name"): np.array([float(v) for v in i.text.split()])
                     for i in geometry.findall("DataItem")}
            check(np.array_equal(items["Origin"], f.attrs["origin"][::-1]), f"{tname}: origin")
            check(np.array_equal(items["Spacing"], f.attrs["spacing"][::-1]), f"{tname}: spacing")
            listed = set()
            for a in g.findall("Attribute"):
                item = a.find("DataItem")
                path, dataset = item.text.strip().split(":/")
                listed.add(dataset)
                check(a.get("Center") == "Cell", f"{tname}: {dataset} not cell-centred")
                check(a.get("Name") == dataset, f"{tname}: attribute {a.get('Name')} names "
                      f"dataset {dataset}")
                check(item.get("Format") == "HDF", f"{tname}: {dataset} format")
                check(os.path.samefile(os.path.join(case, path), fields_h5),
                      f"{tname}: {dataset} points at {path}")
                check(dataset in f, f"{tname}: {dataset} not in {fields_h5}")
                if dataset not in f:
                    continue
                d = f[dataset]
                check([int(v) for v in item.get("Dimensions").split()] == list(d.shape),
                      f"{tname}: {dataset} Dimensions {item.get('Dimensions')} vs {d.shape}")
                kind = {"f": "Float", "u": "UChar" if d.dtype.itemsize == 1 else "Int",
                        "i": "Int"}[d.dtype.kind]
                check(item.get("NumberType") == kind and
                      int(item.get("Precision")) == d.dtype.itemsize,
                      f"{tname}: {dataset} {item.get('NumberType')}{item.get('Precision')} vs "
                      f"{d.dtype}")
                comps = 1 if d.ndim == 3 else d.shape[3]
                check(a.get("AttributeType") == attribute_types.get(comps),
                      f"{tname}: {dataset} AttributeType {a.get('AttributeType')}")
                referenced += 1
            grid_datasets = {k for k, d in f.items()
                             if d.ndim in (3, 4) and list(d.shape[:3]) == cells[::-1]}
            check(listed == grid_datasets, f"{tname}: attributes {sorted(listed)}, grid "
                  f"datasets {sorted(grid_datasets)}")
    check(referenced > 0, "no dataset referenced")
    for m in failures:
        print("FAIL:", m)
    print(f"check_xdmf: {len(grids)} times, {referenced} datasets checked, "
          f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
