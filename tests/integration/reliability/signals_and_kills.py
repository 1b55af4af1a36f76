#!/usr/bin/python3
"""Signals, kills and exact restarts for one solver (lbm3d or vortex3d; pic3d_signals.sh does
pic3d the same way).

1. SIGTERM and SIGINT finish the current step, write the current time and exit 0 (OpenFOAM's
   writeNow): the log says "Stopped by signal" and the latest time is the last diagnostics row.
2. SIGKILL at 10 random moments (writes included): after each, every time directory present is
   complete and readable and no temporary is taken for a time; the run then restarts from the
   latest time (startFrom = latestTime) and, after the last kill, runs to endTime.  Every
   dataset of every time's fields.h5 / particles.h5 and every row of every postProcessing CSV
   equals the uninterrupted run's byte for byte.

Usage: signals_and_kills.py SOLVER     Environment: FIELDKIT_BIN, FIELDKIT_SCRATCH."""
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import time

import h5py

BIN = os.environ["FIELDKIT_BIN"]
SCRATCH = os.environ["FIELDKIT_SCRATCH"]
TWO_PI = 6.283185307179586
SOLVER = sys.argv[1]


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    open(path, "w").write(text)


def make_case(case, end_time):
    """A small case that writes often: lbm3d a lid-driven cube (16^3, trt), vortex3d a 3D
    Taylor-Green vortex (16^3, vic with remeshing every 2 steps, adaptive step)."""
    shutil.rmtree(case, ignore_errors=True)
    if SOLVER == "lbm3d":
        faces = "".join(f"{f} = wall\n" for f in ("xmin", "xmax", "ymin", "zmin", "zmax"))
        write(f"{case}/system/controlDict", f"application = lbm3d\nendTime = {end_time}\n"
              "deltaT = 0.001\nwriteInterval = 0.02\nfftwPlanner = estimate\n"
              "startFrom = latestTime\n")
        write(f"{case}/system/meshDict", "cells = 16 16 16\nlength = 1 1 1\n[boundary]\n" +
              faces + "ymax = movingWall\n[boundary.ymax]\nvelocity = 1 0 0\n")
        write(f"{case}/constant/physicalProperties", "nu = 0.01\nrho = 1\n")
        write(f"{case}/system/lbm3dDict", "collision = trt\ndiagnosticsInterval = 5\n"
              "writeStress = true\n")
        write(f"{case}/system/setFieldsDict", "[initial]\ntype = uniform\nvelocity = 0 0 0\n")
    else:
        write(f"{case}/system/controlDict", f"application = vortex3d\nendTime = {end_time}\n"
              "deltaT = 1\nmaxCo = 0.5\nwriteInterval = 0.05\nfftwPlanner = estimate\n"
              "startFrom = latestTime\n")
        write(f"{case}/system/meshDict", f"cells = 16 16 16\nlength = {TWO_PI} {TWO_PI} {TWO_PI}\n")
        write(f"{case}/constant/physicalProperties", "nu = 0.01\n")
        write(f"{case}/system/vortex3dDict", "method = vic\nremeshInterval = 2\n")
        write(f"{case}/system/setFieldsDict", "[initial]\ntype = taylorGreen3D\n")
    subprocess.run([f"{BIN}/setFields", "-case", case], check=True, stdout=subprocess.DEVNULL)


def times(case):
    return sorted((d for d in os.listdir(case) if re.fullmatch(r"[0-9.eE+-]+", d)), key=float)


def fail(message):
    print(f"FAIL: {SOLVER}: {message}")
    sys.exit(1)


def csv_rows(case):
    out = {}
    for name in sorted(os.listdir(f"{case}/postProcessing")):
        if name.endswith(".csv"):
            out[name] = [l for l in open(f"{case}/postProcessing/{name}") if not l.startswith("#")]
    return out


def check_signals():
    for sig in (signal.SIGTERM, signal.SIGINT):
        case = f"{SCRATCH}/signal_{sig.name}"
        make_case(case, 1000)
        with open(f"{case}/log", "w") as log:
            p = subprocess.Popen([f"{BIN}/{SOLVER}", "-case", case], stdout=log,
                                 stderr=subprocess.STDOUT)
            time.sleep(2)
            p.send_signal(sig)
            rc = p.wait(timeout=60)
        if rc != 0:
            fail(f"{sig.name}: exit status {rc}")
        if "Stopped by signal" not in open(f"{case}/log").read():
            fail(f"{sig.name}: no 'Stopped by signal' line in the log")
        latest = times(case)[-1]
        last_row = csv_rows(case)["diagnostics.csv"][-1].split(",")[0]
        if abs(float(latest) - float(last_row)) > 1e-5 * max(1.0, float(latest)):
            fail(f"{sig.name}: latest time {latest} is not the last diagnostics row {last_row}")
        print(f"{sig.name}: exit 0, wrote time {latest}")


def check_readable(case):
    for t in times(case):
        for name in os.listdir(f"{case}/{t}"):
            if name.endswith(".h5"):
                with h5py.File(f"{case}/{t}/{name}", "r") as f:
                    for ds in f:
                        f[ds][()]
        if not os.path.exists(f"{case}/{t}/fields.h5"):
            fail(f"time {t} lacks fields.h5")


def check_kills(end_time):
    full, killed = f"{SCRATCH}/kill_full", f"{SCRATCH}/kill_killed"
    make_case(full, end_time)
    make_case(killed, end_time)
    start = time.monotonic()
    subprocess.run([f"{BIN}/{SOLVER}", "-case", full], check=True, stdout=subprocess.DEVNULL)
    seconds = time.monotonic() - start
    rng = random.Random(7)
    for n in range(10):
        with open(f"{killed}/log.{n}", "w") as log:
            p = subprocess.Popen([f"{BIN}/{SOLVER}", "-case", killed], stdout=log,
                                 stderr=subprocess.STDOUT)
            time.sleep(rng.uniform(0.1, 0.9))
            p.kill()
            p.wait()
        check_readable(killed)
    subprocess.run([f"{BIN}/{SOLVER}", "-case", killed], check=True, stdout=subprocess.DEVNULL)
    if times(killed) != times(full):
        fail(f"time directories {times(killed)} differ from the uninterrupted {times(full)}")
    for t in times(full):
        for name in sorted(n for n in os.listdir(f"{full}/{t}") if n.endswith(".h5")):
            with h5py.File(f"{full}/{t}/{name}", "r") as a, h5py.File(f"{killed}/{t}/{name}", "r") as b:
                if sorted(a) != sorted(b):
                    fail(f"{t}/{name}: datasets {sorted(b)} differ from {sorted(a)}")
                for ds in a:
                    x, y = a[ds][()], b[ds][()]
                    if x.dtype != y.dtype or x.shape != y.shape or x.tobytes() != y.tobytes():
                        fail(f"{t}/{name}: dataset {ds} differs after the kills and restarts")
    if csv_rows(full) != csv_rows(killed):
        fail("postProcessing CSVs differ after the kills and restarts")
    leftovers = [d for d in os.listdir(killed) if d.startswith(".")]
    print(f"10 kills (uninterrupted run {seconds:.1f} s): {len(times(full))} times and "
          f"{len(csv_rows(full))} CSVs identical to the uninterrupted run; hidden leftovers "
          f"now: {leftovers}")


os.makedirs(SCRATCH, exist_ok=True)
check_signals()
check_kills(0.4 if SOLVER == "lbm3d" else 0.5)
