"""Checks a start time directory written by setFields against what the contract says:
check_start.py CASE TIME APPLICATION [key=value ...] with expectations particles=N,
energy=E (grid kinetic energy, 1e-12 relative), solidCells=N,
sphere=CX,CY,CZ,R (solidDistance is that sphere's signed distance)."""
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import h5py
import numpy as np

case, time, app = Path(sys.argv[1]), sys.argv[2], sys.argv[3]
expect = dict(a.split("=", 1) for a in sys.argv[4:])
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


def grid_attrs(f, name):
    check(f.attrs["time"] == float(time), f"{name}: time attribute {f.attrs['time']}")
    check(f.attrs["step"] == 0, f"{name}: step attribute")
    check(f.attrs["solver"] in (b"setFields", "setFields"), f"{name}: solver attribute")
    return tuple(int(c) for c in f.attrs["cells"])


fields = h5py.File(case / time / "fields.h5", "r")
nx, ny, nz = grid_attrs(fields, "fields.h5")
expected = {"U": (nz, ny, nx, 3), "p": (nz, ny, nx)}
if app == "vortex3d":
    expected["omega"] = (nz, ny, nx, 3)
if app == "lbm3d":
    expected["solid"] = (nz, ny, nx)
    if "solidDistance" in fields or int(expect.get("solidCells", 0)) > 0:
        expected["solidDistance"] = (nz, ny, nx)
check(sorted(fields) == sorted(expected), f"datasets {sorted(fields)} != {sorted(expected)}")
for name, shape in expected.items():
    if name in fields:
        check(fields[name].shape == shape, f"{name} shape {fields[name].shape} != {shape}")
U = fields["U"][...]
check(np.all(np.isfinite(U)), "U finite")
if "energy" in expect:
    e = 0.5 * np.mean(np.sum(U * U, axis=-1))
    check(abs(e - float(expect["energy"])) <= 1e-12 * float(expect["energy"]), f"energy {e}")
if app == "lbm3d":
    solid = fields["solid"][...]
    check(fields["solid"].dtype == np.uint8, "solid is uint8")
    check(np.all(U[solid == 1] == 0), "U = 0 inside solids")
    if "solidCells" in expect:
        check(int(solid.sum()) == int(expect["solidCells"]), f"solid cells {solid.sum()}")
    if "solidDistance" in expected:  # the signed distance, negative exactly on the solid cells
        d = fields["solidDistance"][...]
        check(np.all(np.isfinite(d)), "solidDistance finite")
        check(np.array_equal(d < 0, solid == 1), "solidDistance < 0 exactly on the solid cells")
        if "sphere" in expect:  # cx,cy,cz,r: the distance to that sphere at the cell centres
            cx, cy, cz, r = (float(v) for v in expect["sphere"].split(","))
            h = np.asarray(fields.attrs["spacing"], dtype=float)
            o = np.asarray(fields.attrs["origin"], dtype=float)
            z, y, x = np.meshgrid(*[o[a] + (np.arange(n) + 0.5) * h[a] for a, n in
                                    ((2, nz), (1, ny), (0, nx))], indexing="ij")
            exact = np.sqrt((x - cx) ** 2 + (y - cy) ** 2 + (z - cz) ** 2) - r
            err = np.max(np.abs(d - exact))
            check(err <= 1e-14, f"solidDistance differs from the sphere's by {err}")

ppath = case / time / "particles.h5"
if app in ("pic3d", "vortex3d"):
    parts = h5py.File(ppath, "r")
    grid_attrs(parts, "particles.h5")
    n = parts["mass"].shape[0]
    want = {"x", "v", "mass"} | ({"alpha"} if app == "vortex3d" else set())
    check(set(parts) == want, f"particle datasets {sorted(parts)}")  # pic3d: no C
    check(parts["x"].shape == (n, 3) and parts["v"].shape == (n, 3), "x, v shapes")
    if "particles" in expect:
        check(n == int(expect["particles"]), f"particle count {n}")
    if app == "vortex3d":
        check(n == nx * ny * nz, "one vortex particle per cell")
        dV = np.prod(fields.attrs["spacing"])
        omega = fields["omega"][...].reshape(-1, 3)  # x fastest, as the particles are ordered
        check(np.allclose(parts["alpha"][...], omega * dV, rtol=0, atol=1e-15), "alpha = omega dV")
else:
    check(not ppath.exists(), "no particles.h5 for lbm3d")

# The XDMF index lists this time with every dataset of fields.h5, shapes as stored.
xmf = case / (case.resolve().name + ".xmf")
root = ET.parse(xmf).getroot()
grids = root.findall("./Domain/Grid/Grid")
names = [g.get("Name") for g in grids]
check(time in names, f"time {time} in the .xmf ({names})")
for g in grids:
    if g.get("Name") != time:
        continue
    topo = g.find("Topology")
    check(topo.get("TopologyType") == "3DCoRectMesh", "3DCoRectMesh")
    check(topo.get("Dimensions") == f"{nz + 1} {ny + 1} {nx + 1}", "node counts")
    attrs = {a.get("Name"): a for a in g.findall("Attribute")}
    check(sorted(attrs) == sorted(expected), f"xmf attributes {sorted(attrs)}")
    for name, a in attrs.items():
        item = a.find("DataItem")
        check(a.get("Center") == "Cell", f"{name} cell-centred")
        check(item.text.strip() == f"{time}/fields.h5:/{name}", f"{name} path {item.text}")
        dims = tuple(int(d) for d in item.get("Dimensions").split())
        check(dims == expected[name], f"{name} xmf dims {dims}")

if failures:
    print(f"{case}: " + "; ".join(failures))
    sys.exit(1)
print(f"{case}: start time {time} for {app} as the contract says")
