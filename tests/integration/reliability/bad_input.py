#!/usr/bin/python3
"""Bad input, table-driven: each row damages a copy of a small valid case (a dictionary, a
value, the physics, a file, the command line) and runs one binary on it.  Every row must exit
non-zero and below 128 (no death by signal) with exactly one line on stderr, of printable
characters only, that matches the row's pattern (the file, key or value and what was expected),
with no stack trace, and leave every file of every existing time directory byte-identical and
no new time directory.

Usage: bad_input.py [SOLVER...]   (rows of the given binaries only; all rows without arguments)
Environment: FIELDKIT_BIN, FIELDKIT_SCRATCH (as for every integration test)."""
import hashlib
import os
import re
import shutil
import subprocess
import sys

import h5py
import numpy as np

BIN = os.environ["FIELDKIT_BIN"]
SCRATCH = os.environ["FIELDKIT_SCRATCH"]
TWO_PI = 6.283185307179586


# ---- small valid cases, built once per run and copied for each row ----------------------------
def write(path, text, mode="w"):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, mode) as f:
        f.write(text)


def control(app, end, dt, write_interval, extra=""):
    return (f"application = {app}\nendTime = {end}\ndeltaT = {dt}\n"
            f"writeInterval = {write_interval}\nfftwPlanner = estimate\n{extra}")


def set_fields(case, solver):
    """0/ from setFields, then one write interval of the solver, so that a row must also leave a
    written time directory and postProcessing/ alone."""
    for binary in ("setFields", solver):
        subprocess.run([f"{BIN}/{binary}", "-case", case], check=True, stdout=subprocess.DEVNULL)


def make_pic3d(case):  # 2D Taylor-Green vortex, 8 x 8 cells, fields.h5 and particles.h5 at 0
    write(f"{case}/system/controlDict", control("pic3d", 0.1, 0.1, 0.1))
    write(f"{case}/system/meshDict", f"cells = 8 8 1\nlength = {TWO_PI} {TWO_PI} {TWO_PI / 8}\n")
    write(f"{case}/constant/physicalProperties", "nu = 0\n")
    write(f"{case}/system/pic3dDict", "transfer = apic\n")
    write(f"{case}/system/setFieldsDict", "[initial]\ntype = taylorGreen2D\n")
    set_fields(case, "pic3d")


def make_vortex3d(case):  # ABC flow, 8^3 cells
    write(f"{case}/system/controlDict", control("vortex3d", 0.1, 1, 0.1, "maxCo = 0.5\n"))
    write(f"{case}/system/meshDict", f"cells = 8 8 8\nlength = {TWO_PI} {TWO_PI} {TWO_PI}\n")
    write(f"{case}/constant/physicalProperties", "nu = 0\n")
    write(f"{case}/system/vortex3dDict", "")
    write(f"{case}/system/setFieldsDict", "[initial]\ntype = abc\n")
    set_fields(case, "vortex3d")


def make_lbm3d(case):  # lid-driven cube at rest, 8^3 cells, tau from nu and deltaT
    faces = "".join(f"{f} = wall\n" for f in ("xmin", "xmax", "ymin", "zmin", "zmax"))
    write(f"{case}/system/controlDict", control("lbm3d", 0.05, 0.0025, 0.05))
    write(f"{case}/system/meshDict", "cells = 8 8 8\nlength = 1 1 1\n[boundary]\n" + faces +
          "ymax = movingWall\n[boundary.ymax]\nvelocity = 1 0 0\n")
    write(f"{case}/constant/physicalProperties", "nu = 0.01\nrho = 1\n")
    write(f"{case}/system/lbm3dDict", "collision = trt\ndiagnosticsInterval = 10\n")
    write(f"{case}/system/setFieldsDict", "[initial]\ntype = uniform\nvelocity = 0 0 0\n")
    set_fields(case, "lbm3d")


BASES = {"pic3d": make_pic3d, "vortex3d": make_vortex3d, "lbm3d": make_lbm3d}


# ---- damage: small functions of the case directory ----------------------------------------------
def replace(rel, pattern, repl):
    def edit(case):
        path = f"{case}/{rel}"
        text = open(path).read()
        new = re.sub(pattern, repl, text, flags=re.M)
        assert new != text, f"{rel}: no '{pattern}' to replace"
        write(path, new)
    return edit


def append(rel, text):
    return lambda case: write(f"{case}/{rel}", text, "a")


def overwrite(rel, content):
    def edit(case):
        with open(f"{case}/{rel}", "wb") as f:
            f.write(content if isinstance(content, bytes) else content.encode())
    return edit


def remove(rel):
    return lambda case: shutil.rmtree(f"{case}/{rel}")


def truncate(rel, fraction):
    def edit(case):
        path = f"{case}/{rel}"
        os.truncate(path, int(os.path.getsize(path) * fraction))
    return edit


def corrupt(rel, offset, count):  # overwrite count bytes from offset with a pattern
    def edit(case):
        with open(f"{case}/{rel}", "r+b") as f:
            f.seek(offset)
            f.write(bytes((37 * i + 11) % 256 for i in range(count)))
    return edit


def h5edit(rel, dataset, change):
    def edit(case):
        with h5py.File(f"{case}/{rel}", "r+") as f:
            data = f[dataset][()]
            change(data)
            f[dataset][...] = data
    return edit


def set_first(value):
    def change(a):
        a.flat[0] = value
    return change


def drop_dataset(rel, dataset):
    def edit(case):
        with h5py.File(f"{case}/{rel}", "r+") as f:
            if dataset in f:
                del f[dataset]
    return edit


def reshape_dataset(rel, dataset):  # the same name holding one cell fewer along x
    def edit(case):
        with h5py.File(f"{case}/{rel}", "r+") as f:
            data = f[dataset][()]
            del f[dataset]
            f[dataset] = data[..., :-1, :]
    return edit


def both(*edits):
    def edit(case):
        for e in edits:
            e(case)
    return edit


GARBAGE = bytes((i * 97 + 13) % 256 for i in range(600)) + b"\x00\x1b[31m\x7f\xff"
CD, MD, PP = "system/controlDict", "system/meshDict", "constant/physicalProperties"
PD, LD, VD, SD = "system/pic3dDict", "system/lbm3dDict", "system/vortex3dDict", "system/setFieldsDict"
U0 = "0/fields.h5"

# (name, binary, base case, damage or None, extra arguments, pattern the one stderr line matches)
ROWS = [
    # dictionaries
    ("unknown key", "pic3d", "pic3d", append(CD, "endTim = 1\n"), [], r"controlDict.*endTim"),
    ("unknown key lbm3dDict", "lbm3d", "lbm3d", append(LD, "omega = 1.2\n"), [], r"lbm3dDict.*omega"),
    ("unknown key vortex3dDict", "vortex3d", "vortex3d", append(VD, "remesh = 2\n"), [],
     r"vortex3dDict.*remesh"),
    ("unknown key setFieldsDict", "setFields", "pic3d", append(SD, "amplitude2 = 1\n"), [],
     r"setFieldsDict.*amplitude2"),
    ("misspelt section", "lbm3d", "lbm3d", replace(MD, r"^\[boundary\]", "[boundry]"), [],
     r"meshDict.*boundry"),
    ("misspelt section setFieldsDict", "setFields", "pic3d", replace(SD, r"^\[initial\]", "[intial]"),
     [], r"setFieldsDict.*intial"),
    ("wrong type number", "pic3d", "pic3d", replace(CD, r"^endTime = .*", "endTime = ten"), [],
     r"controlDict.*endTime.*ten"),
    ("wrong type vector", "vortex3d", "vortex3d", replace(MD, r"^cells = .*", "cells = 8 8"), [],
     r"meshDict.*cells.*8 8"),
    ("wrong type bool", "lbm3d", "lbm3d", append(LD, "writeStress = maybe\n"), [],
     r"lbm3dDict.*writeStress.*maybe"),
    ("bool yes", "setFields", "pic3d",
     append(SD, "[region.ball]\nshape = sphere\ncentre = 3 3 0.3\nradius = 1\nsolid = yes\n"), [],
     r"setFieldsDict.*solid.*yes.*true or false"),
    ("region marking no cell", "setFields", "pic3d",
     append(SD, "[region.far]\nshape = sphere\ncentre = 30 30 0.3\nradius = 1\n"), [],
     r"setFieldsDict.*region.far.shape.*marks no cell"),
    ("region between cell centres", "setFields", "pic3d",
     append(SD, "[region.tiny]\nshape = box\nmin = 0.01 0.01 0\nmax = 0.02 0.02 1\n"), [],
     r"setFieldsDict.*region.tiny.shape.*marks no cell"),
    ("walls on an axis one cell thick", "pic3d", "pic3d",
     append(MD, "[boundary]\nzmin = wall\nzmax = wall\n"), [],
     r"meshDict.*boundary.zmin.*one cell thick"),
    ("missing required key", "pic3d", "pic3d", replace(CD, r"^endTime = .*\n", ""), [],
     r"controlDict.*endTime"),
    ("missing required key meshDict", "vortex3d", "vortex3d", replace(MD, r"^length = .*\n", ""),
     [], r"meshDict.*length"),
    ("OpenFOAM syntax", "pic3d", "pic3d", replace(CD, r"^endTime = (.*)", r"endTime \1;"), [],
     r"controlDict"),
    ("OpenFOAM syntax lbm3dDict", "lbm3d", "lbm3d", overwrite(LD, "collision trt;\n"), [],
     r"lbm3dDict"),
    ("duplicate key", "vortex3d", "vortex3d", append(CD, "deltaT = 0.5\n"), [],
     r"controlDict.*deltaT"),
    ("empty controlDict", "lbm3d", "lbm3d", overwrite(CD, ""), [], r"controlDict"),
    ("empty meshDict", "setFields", "pic3d", overwrite(MD, ""), [], r"meshDict"),
    ("binary garbage controlDict", "pic3d", "pic3d", overwrite(CD, GARBAGE), [], r"controlDict"),
    ("binary garbage physicalProperties", "vortex3d", "vortex3d", overwrite(PP, GARBAGE), [],
     r"physicalProperties"),
    ("binary garbage setFieldsDict", "setFields", "pic3d", overwrite(SD, GARBAGE), [],
     r"setFieldsDict"),
    # values
    ("negative cells", "pic3d", "pic3d", replace(MD, r"^cells = .*", "cells = -8 8 1"), [],
     r"meshDict.*cells.*-8"),
    ("zero cells", "lbm3d", "lbm3d", replace(MD, r"^cells = .*", "cells = 8 0 8"), [],
     r"meshDict.*cells"),
    ("endTime < startTime", "pic3d", "pic3d", append(CD, "startTime = 0\n"),
     ["--controlDict.endTime=-1"], r"endTime"),
    ("endTime < startTime vortex3d", "vortex3d", "vortex3d", None, ["--controlDict.endTime=-0.5"],
     r"endTime"),
    ("deltaT zero", "pic3d", "pic3d", replace(CD, r"^deltaT = .*", "deltaT = 0"), [],
     r"controlDict.*deltaT.*0"),
    ("deltaT negative", "lbm3d", "lbm3d", None, ["--controlDict.deltaT=-0.001"], r"deltaT.*-0.001"),
    ("writeInterval zero", "vortex3d", "vortex3d", None, ["--controlDict.writeInterval=0"],
     r"writeInterval"),
    ("writeInterval negative", "lbm3d", "lbm3d", replace(CD, r"^writeInterval = .*",
                                                         "writeInterval = -1"), [], r"writeInterval.*-1"),
    ("unknown transfer", "pic3d", "pic3d", overwrite(PD, "transfer = sph\n"), [],
     r"pic3dDict.*transfer.*sph"),
    ("unknown collision", "lbm3d", "lbm3d", overwrite(LD, "collision = mrt\n"), [],
     r"lbm3dDict.*collision.*mrt"),
    ("unknown method", "vortex3d", "vortex3d", overwrite(VD, "method = sph\n"), [],
     r"vortex3dDict.*method.*sph"),
    ("flipRatio above 1", "pic3d", "pic3d", overwrite(PD, "transfer = blend\nflipRatio = 1.5\n"),
     [], r"pic3dDict.*flipRatio.*1.5"),
    ("flipRatio below 0", "pic3d", "pic3d", None, ["--pic3dDict.flipRatio=-0.1"], r"flipRatio.*-0.1"),
    ("unknown splitting", "pic3d", "pic3d", None, ["--pic3dDict.splitting=strang"],
     r"pic3dDict.*splitting.*strang"),
    ("reflection without projection", "pic3d", "pic3d",
     overwrite(PD, "splitting = reflection\nprojection = none\n"), [],
     r"pic3dDict.*splitting.*firstOrder with projection = none"),
    ("unknown initial type", "setFields", "pic3d", overwrite(SD, "[initial]\ntype = vortexSheet\n"),
     [], r"setFieldsDict.*type.*vortexSheet"),
    # physics
    ("tau = 1/2", "lbm3d", "lbm3d", append(LD, "tau = 0.5\n"), [], r"tau"),
    ("tau below 1/2", "lbm3d", "lbm3d", None, ["--lbm3dDict.tau=0.3"], r"tau"),
    ("lattice Mach over the limit", "lbm3d", "lbm3d", None, ["--controlDict.deltaT=0.05"],
     r"Mach"),
    ("CFL above the limit pic3d", "pic3d", "pic3d", None, ["--controlDict.deltaT=10"],
     r"deltaT.*Courant"),
    ("CFL above the limit vortex3d", "vortex3d", "vortex3d", replace(CD, r"^maxCo = .*\n", ""),
     ["--controlDict.deltaT=10"], r"deltaT.*Courant"),
    # files
    ("no case directory", "pic3d", "pic3d", None, ["-case", "/nonexistent/case"], r"/nonexistent/case"),
    ("no case directory fieldDiagnostics", "fieldDiagnostics", "pic3d", None,
     ["-case", "/nonexistent/case"], r"/nonexistent/case"),
    ("no case directory toVTK", "toVTK", "vortex3d", None, ["-case", "/nonexistent/case"],
     r"/nonexistent/case"),
    ("no start time", "pic3d", "pic3d", remove("0"), [], r"startTime.*directory .*/0 "),
    ("no start time lbm3d", "lbm3d", "lbm3d", remove("0"), [], r"startTime.*directory .*/0 "),
    ("no time fieldDiagnostics", "fieldDiagnostics", "vortex3d", both(remove("0"), remove("0.1")),
     [], r"time"),
    ("truncated fields.h5", "pic3d", "pic3d", truncate(U0, 0.5), [], r"fields\.h5"),
    ("truncated fields.h5 toVTK", "toVTK", "pic3d", truncate(U0, 0.3), [], r"fields\.h5"),
    ("truncated particles.h5", "pic3d", "pic3d", truncate("0/particles.h5", 0.6), [],
     r"particles\.h5"),
    ("corrupt fields.h5", "vortex3d", "vortex3d", corrupt(U0, 0, 64), [], r"fields\.h5"),
    ("corrupt fields.h5 fieldDiagnostics", "fieldDiagnostics", "lbm3d", corrupt(U0, 0, 200),
     [], r"fields\.h5"),
    # (raw data carry no checksum; these hit the metadata: superblock, object headers)
    ("corrupt superblock", "pic3d", "pic3d", corrupt(U0, 24, 48), [], r"fields\.h5"),
    ("corrupt object header", "lbm3d", "lbm3d", corrupt(U0, 480, 48), [], r"fields\.h5"),
    ("fields.h5 without U", "vortex3d", "vortex3d", both(drop_dataset(U0, "U"),
                                                                    drop_dataset(U0, "omega")),
     [], r"fields\.h5.*U"),
    ("U of the wrong shape", "lbm3d", "lbm3d", reshape_dataset(U0, "U"), [], r"fields\.h5.*U"),
    ("text as fields.h5", "lbm3d", "lbm3d", overwrite(U0, "not an HDF5 file\n"), [],
     r"fields\.h5"),
    ("grid not matching meshDict", "pic3d", "pic3d", replace(MD, r"^cells = .*", "cells = 16 16 1"),
     [], r"fields\.h5.*(cells|grid|shape)"),
    ("grid not matching meshDict lbm3d", "lbm3d", "lbm3d", both(
        replace(MD, r"^cells = .*", "cells = 8 8 4"), replace(MD, r"^length = .*", "length = 1 1 0.5")),
     [],
     r"fields\.h5.*(cells|grid|shape)"),
    ("grid not matching meshDict toVTK", "toVTK", "vortex3d", replace(MD, r"^cells = .*",
                                                                    "cells = 4 8 8"), [],
     r"fields\.h5.*(cells|grid|shape)"),
    ("particle outside the box", "pic3d", "pic3d", h5edit("0/particles.h5", "x", set_first(100.0)),
     [], r"particles\.h5.*(box|outside)"),
    ("NaN in initial U", "pic3d", "pic3d", h5edit(U0, "U", set_first(np.nan)), [],
     r"fields\.h5.*U.*finite"),
    ("NaN in initial U lbm3d", "lbm3d", "lbm3d", h5edit(U0, "U", set_first(np.nan)), [],
     r"fields\.h5.*U.*finite"),
    ("infinity in initial U vortex3d", "vortex3d", "vortex3d", h5edit(U0, "U", set_first(np.inf)),
     [], r"fields\.h5.*U.*finite"),
    # command line
    ("unknown option", "pic3d", "pic3d", None, ["-fast"], r"fast"),
    ("unknown option setFields", "setFields", "pic3d", None, ["--overwrite"], r"overwrite"),
    ("abbreviated option", "lbm3d", "lbm3d", None, ["-cas", "."], r"cas"),
    ("abbreviated option toVTK", "toVTK", "pic3d", None, ["-latest"], r"latest"),
    ("override of an unknown key", "vortex3d", "vortex3d", None, ["--controlDict.endTme=1"],
     r"controlDict.*endTme"),
    ("override of an unknown dictionary", "pic3d", "pic3d", None, ["--picDict.transfer=pic"],
     r"picDict"),
    ("override with a bad value", "fieldDiagnostics", "pic3d", None, ["--meshDict.cells=a b c"],
     r"meshDict.*cells"),
    ("option without its value", "lbm3d", "lbm3d", None, ["-case"], r"case"),
    ("bad time selection", "toVTK", "pic3d", None, ["-time", "zero:one"], r"time.*zero"),
]


def tree_hashes(case):
    """sha256 of every file in every time directory (a name that is a number), by path."""
    out = {}
    for name in os.listdir(case):
        if not re.fullmatch(r"[0-9.eE+-]+", name):
            continue
        for root, _, files in os.walk(f"{case}/{name}"):
            for f in files:
                path = os.path.join(root, f)
                out[os.path.relpath(path, case)] = hashlib.sha256(open(path, "rb").read()).hexdigest()
    return out


def check(row, base_dir):
    name, binary, base, damage, args, pattern = row
    case = f"{SCRATCH}/{re.sub(r'[^A-Za-z0-9]+', '_', name)}"
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(base_dir[base], case)
    if damage:
        damage(case)
    before = tree_hashes(case)
    cmd = [f"{BIN}/{binary}"] + ([] if "-case" in args else ["-case", case]) + args
    p = subprocess.run(cmd, cwd=case, capture_output=True, timeout=120)
    err = p.stderr.decode("utf-8", "replace")
    lines = err.splitlines()
    problems = []
    if p.returncode == 0:
        problems.append("exit status 0")
    if p.returncode < 0 or p.returncode >= 128:
        problems.append(f"died by signal (status {p.returncode})")
    if len(lines) != 1:
        problems.append(f"{len(lines)} lines on stderr")
    if any(not (32 <= b < 127) for b in p.stderr.rstrip(b"\n")):
        problems.append("non-printable characters on stderr")
    if re.search(r"terminate called|Traceback|#\d+ 0x|HDF5-DIAG|Aborted|Segmentation", err):
        problems.append("a stack trace or library dump on stderr")
    if lines and not re.search(pattern, lines[0]):
        problems.append(f"the line does not match /{pattern}/")
    after = tree_hashes(case)
    if after != before:
        changed = sorted(set(after.items()) ^ set(before.items()))
        problems.append(f"time directories changed: {[k for k, _ in changed][:4]}")
    return problems, err.rstrip("\n")


def main():
    only = set(sys.argv[1:])
    rows = [r for r in ROWS if not only or r[1] in only]
    os.makedirs(SCRATCH, exist_ok=True)
    base_dir = {}
    for base in sorted({r[2] for r in rows}):
        base_dir[base] = f"{SCRATCH}/base_{base}"
        shutil.rmtree(base_dir[base], ignore_errors=True)
        BASES[base](base_dir[base])
    failed = 0
    for row in rows:
        problems, err = check(row, base_dir)
        status = "ok  " if not problems else "FAIL"
        print(f"{status} {row[1]:16s} {row[0]}: {err[:300]!r}")
        for p in problems:
            print(f"       - {p}")
        failed += bool(problems)
    print(f"{len(rows) - failed} of {len(rows)} bad inputs rejected cleanly")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
