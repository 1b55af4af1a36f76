#!/usr/bin/python3
"""Blow-ups: a run that diverges stops with exit status 1 and one stderr line naming the step and
the likely cause, and keeps the last good time directory.

Each row is a small valid case (bad_input.BASES) made unstable by a setting a user could choose:
lbm3d with tau = 0.5001 and a lid at lattice Mach 0.25, pic3d under a strong body force, vortex3d
(vic and covector) with a random field at k0 = 3 and a fixed deltaT that passes the start checks
(Courant number below 1, deltaT max|grad u| below lagrangianCfl) but not the stretching that
follows. For each row:
- exit status 1 (not a signal), one printable stderr line matching the row's pattern;
- 0/ byte-identical, every time directory readable with finite fields, no later time than the
  last one written and no temporary left in the case;
- the last written time directory byte-identical to that of an uninterrupted run ending there
  (the run stopped before it wrote anything of the unstable step), and healthy by the solver's
  own measure (lbm3d: every density positive; vortex3d: kinetic energy at most twice the initial).

Environment: FIELDKIT_BIN, FIELDKIT_SCRATCH."""
import hashlib
import os
import re
import shutil
import subprocess
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bad_input import BASES  # noqa: E402  the small valid cases

BIN = os.environ["FIELDKIT_BIN"]
SCRATCH = os.environ["FIELDKIT_SCRATCH"]
TIME = r"[0-9.eE+-]+"


def write(case, rel, text):
    with open(f"{case}/{rel}", "w") as f:
        f.write(text)


def lbm3d_unstable(case):  # tau just above 1/2 and a fast lid: BGK diverges
    write(case, "system/lbm3dDict", "collision = bgk\ndiagnosticsInterval = 10\ntau = 0.5001\n")
    write(case, "constant/physicalProperties", "nu = 1e-6\nrho = 1\n")
    text = open(f"{case}/system/meshDict").read()
    write(case, "system/meshDict", re.sub(r"velocity = .*", "velocity = 0.035 0 0", text))


def pic3d_forced(case):  # a body force that the time step cannot follow
    with open(f"{case}/constant/physicalProperties", "a") as f:
        f.write("g = 3 0 0\n")


def vortex3d_stretching(method):
    def edit(case):
        write(case, "system/controlDict", "application = vortex3d\nendTime = 20\ndeltaT = 0.42\n"
              "writeInterval = 1\nfftwPlanner = estimate\n")
        write(case, "system/vortex3dDict", f"method = {method}\nlagrangianCfl = 2.5\n" +
              ("remeshInterval = 5\n" if method == "vic" else ""))
        write(case, "system/setFieldsDict", "[initial]\ntype = randomSolenoidal\nk0 = 3\n")
        for t in times(case):
            shutil.rmtree(f"{case}/{t}")
        subprocess.run([f"{BIN}/setFields", "-case", case], check=True, stdout=subprocess.DEVNULL)
    return edit


CAUSE = {"lbm3d": r"(tau|Mach)", "pic3d": r"time step", "vortex3d": r"time step"}
ROWS = [  # name, solver, make unstable, command-line overrides
    ("lbm3d tau 0.5001, Mach 0.25", "lbm3d", lbm3d_unstable,
     ["--controlDict.endTime=1000", "--controlDict.writeInterval=20"]),
    ("pic3d g = 3", "pic3d", pic3d_forced,
     ["--controlDict.endTime=5", "--controlDict.writeInterval=0.2"]),
    ("vortex3d vic stretching", "vortex3d", vortex3d_stretching("vic"), []),
    ("vortex3d covector stretching", "vortex3d", vortex3d_stretching("covector"), []),
]


def times(case):
    return sorted((d for d in os.listdir(case) if re.fullmatch(TIME, d)), key=float)


def digest(path):
    return {f: hashlib.sha256(open(f"{path}/{f}", "rb").read()).hexdigest()
            for f in sorted(os.listdir(path))}


def run(case, solver, args):
    p = subprocess.run([f"{BIN}/{solver}", "-case", case, *args], capture_output=True,
                       timeout=120)
    return p.returncode, p.stderr


def kinetic_energy(case, t):  # the diagnostics row nearest time t (a name rounds the time)
    with open(f"{case}/postProcessing/diagnostics.csv") as f:
        rows = [line.strip().split(",") for line in f if not line.startswith("#")]
    column = rows[0].index("kineticEnergy")
    row = min(rows[1:], key=lambda r: abs(float(r[0]) - float(t)))
    return float(row[column])


def check(name, solver, unstable, args, base_dirs):
    case = f"{SCRATCH}/{re.sub(r'[^A-Za-z0-9]+', '_', name)}"
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(base_dirs[solver], case,
                    ignore=shutil.ignore_patterns("0.*", "postProcessing", "*.xmf"))
    unstable(case)
    reference = case + "_reference"
    shutil.copytree(case, reference)
    zero = digest(f"{case}/0")
    rc, stderr = run(case, solver, args)
    lines = stderr.decode("utf-8", "replace").splitlines()
    problems = []
    if rc != 1:
        problems.append(f"exit status {rc}")
    if len(lines) != 1 or any(not (32 <= b < 127) for b in stderr.rstrip(b"\n")):
        problems.append(f"stderr is not one printable line: {lines!r}")
    elif not re.search(r"step \d+.*" + CAUSE[solver], lines[0]):
        problems.append(f"the line names no step and cause /{CAUSE[solver]}/")
    if digest(f"{case}/0") != zero:
        problems.append("0/ changed")
    leftovers = [n for n in os.listdir(case) if "tmp" in n]
    if leftovers:
        problems.append(f"temporaries left: {leftovers}")
    kept = times(case)[-1]
    if kept == "0":
        problems.append("no time written before the blow-up: the case does not test keeping one")
    for t in times(case):
        try:
            for f5 in os.listdir(f"{case}/{t}"):
                with h5py.File(f"{case}/{t}/{f5}", "r") as f:
                    for ds in f:
                        if not np.all(np.isfinite(f[ds][()].astype(float))):
                            problems.append(f"time {t}: {f5}:{ds} is not finite")
        except OSError as e:
            problems.append(f"time {t} is not readable: {e}")

    # The same case run without a blow-up to the kept time writes the same bytes there.
    overrides = [a for a in args if "endTime" not in a] + [f"--controlDict.endTime={kept}"]
    rc_ref, stderr_ref = run(reference, solver, overrides)
    if rc_ref != 0:
        problems.append(f"the run to the kept time {kept} failed: {stderr_ref!r}")
    elif times(reference)[-1] != kept or digest(f"{case}/{kept}") != digest(f"{reference}/{kept}"):
        problems.append(f"time {kept} differs from the uninterrupted run's {times(reference)[-1]}")
    if solver == "lbm3d":
        with h5py.File(f"{case}/{kept}/fields.h5", "r") as f:
            if not f["rho"][()].min() > 0:
                problems.append(f"kept time {kept} has a non-positive density")
    if solver == "vortex3d" and not kinetic_energy(case, kept) <= 2 * kinetic_energy(case, 0):
        problems.append(f"kept time {kept} has more than twice the initial kinetic energy")

    print(f"{'ok  ' if not problems else 'FAIL'} {name}: kept {kept}; {lines[0] if lines else ''}")
    for p in problems:
        print(f"       - {p}")
    return not problems


def main():
    os.makedirs(SCRATCH, exist_ok=True)
    base_dirs = {}
    for solver in sorted({r[1] for r in ROWS}):
        base_dirs[solver] = f"{SCRATCH}/base_{solver}"
        shutil.rmtree(base_dirs[solver], ignore_errors=True)
        BASES[solver](base_dirs[solver])
    passed = sum(check(*row, base_dirs) for row in ROWS)
    print(f"{passed} of {len(ROWS)} blow-ups stopped cleanly")
    sys.exit(0 if passed == len(ROWS) else 1)


if __name__ == "__main__":
    main()
