#!/usr/bin/python3
"""Exact time keeping for one solver (issue 16): endTime by OpenFOAM's rule, restarts that lose
no row and skip no write.

1. A fixed deltaT runs to the step nearest endTime: 1/1920 to 60 takes 115200 steps and the last
   time directory is 60; 0.0025 to 60 takes 24000 (the old rule took one more step each, and
   wrote 60.0005 and 60.0025).
2. A run stopped at 150.0025 (startTime 149, deltaT 0.0025: its directory is named 150.002 at
   timePrecision 6, its recorded time 150.00249999...) and restarted from it ends with the
   postProcessing CSVs of the uninterrupted run byte for byte (cmp), every write time of it, and
   the same fields.h5 at each.
3. The same for a run stopped by SIGTERM, sent late in a write interval so that the restart's
   next write is the interval's end (the old rule skipped it).
4. With maxCo (pic3d, vortex3d; lbm3d takes a fixed step) the last time is endTime exactly.
5. Two times that would share a name at timePrecision get more digits (OpenFOAM's rule): at
   timePrecision 3 the times 1 and 1.0025 are both "1"; the second is written as 1.002.

With MPIEXEC RANKS every run is `mpirun -np RANKS SOLVER -parallel` and items 2, 4 and 5 are
checked (the time keeping is SolverRun's, the same code on every rank count; lbm3d's case then
has 4 z-planes so that it splits).

Usage: time_keeping.py SOLVER [MPIEXEC RANKS]     Environment: FIELDKIT_BIN, FIELDKIT_SCRATCH."""
import filecmp
import os
import re
import shutil
import signal
import subprocess
import sys
import time

import h5py

BIN = os.environ["FIELDKIT_BIN"]
SCRATCH = os.environ["FIELDKIT_SCRATCH"]
SOLVER = sys.argv[1]
MPIEXEC, RANKS = (sys.argv[2], int(sys.argv[3])) if len(sys.argv) > 3 else (None, 1)
TWO_PI = 6.283185307179586


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    open(path, "w").write(text)


def fail(message):
    print(f"FAIL: {SOLVER}: {message}")
    sys.exit(1)


def make_case(case, n, control, interval=1, still=False):
    """A periodic n^3 (lbm3d: n x n x 1) case in slow motion, or at rest (`still`: the cheapest
    steps, for the long step counts); `control` the extra controlDict lines (deltaT, endTime,
    ...), `interval` the diagnosticsInterval."""
    shutil.rmtree(case, ignore_errors=True)
    write(f"{case}/system/controlDict", f"application = {SOLVER}\nfftwPlanner = estimate\n"
          "startFrom = latestTime\n" + control)
    if SOLVER == "lbm3d":
        nz = 1 if RANKS == 1 else 4
        write(f"{case}/system/meshDict", f"cells = {n} {n} {nz}\nlength = 1 1 {nz / n!r}\n")
        write(f"{case}/constant/physicalProperties", "nu = 0.01\n")
        write(f"{case}/system/lbm3dDict", f"collision = trt\ndiagnosticsInterval = {interval}\n")
        write(f"{case}/system/setFieldsDict", "[initial]\ntype = taylorGreen2D\nU0 = 0.01\n")
    else:
        write(f"{case}/system/meshDict", f"cells = {n} {n} {n}\n"
              f"length = {TWO_PI} {TWO_PI} {TWO_PI}\n")
        write(f"{case}/constant/physicalProperties", "nu = 0.01\n")
        write(f"{case}/system/setFieldsDict", "[initial]\ntype = taylorGreen3D\nU0 = 0.01\n")
        if SOLVER == "pic3d":
            write(f"{case}/system/pic3dDict", "transfer = flip\nkernel = quadratic\n"
                  f"particlesPerCell = 1\ndiagnosticsInterval = {interval}\n")
        else:
            write(f"{case}/system/vortex3dDict", f"method = covector\ndiagnosticsInterval = {interval}\n")
    if still:
        write(f"{case}/system/setFieldsDict", "[initial]\ntype = uniform\nvelocity = 0 0 0\n")
        if SOLVER == "vortex3d":  # the narrowest kernel: lagrange6 spans more than 4 cells
            with open(f"{case}/system/vortex3dDict", "a") as f:
                f.write("interpolation = m4prime\n")
    subprocess.run([f"{BIN}/setFields", "-case", case], check=True, stdout=subprocess.DEVNULL)


def command(case, *args):
    solver = [f"{BIN}/{SOLVER}", "-case", case, *args]
    if RANKS == 1:
        return solver
    return [MPIEXEC, "--allow-run-as-root", "--oversubscribe", "-np", str(RANKS), "-x",
            "OMP_NUM_THREADS=1", *solver, "-parallel"]


def run(case, *args):
    with open(f"{case}/log.{SOLVER}", "a") as log:
        subprocess.run(command(case, *args), check=True, stdout=log, stderr=subprocess.STDOUT)


def times(case):
    return sorted((d for d in os.listdir(case) if re.fullmatch(r"[0-9.eE+-]+", d)), key=float)


def steps_of_last_run(case):
    m = re.findall(r"Time loop: (\d+) steps", open(f"{case}/log.{SOLVER}").read())
    return int(m[-1])


def recorded(case, t):
    with h5py.File(f"{case}/{t}/fields.h5", "r") as f:
        return float(f.attrs["time"]), int(f.attrs["step"])


def check_step_counts():
    for dt, label, steps in ((1.0 / 1920, "1/1920", 115200), (0.0025, "0.0025", 24000)):
        case = f"{SCRATCH}/count_{steps}"
        make_case(case, 4, f"deltaT = {dt!r}\nendTime = 60\nwriteInterval = 30\n", 1000000,
                  still=True)
        run(case)
        if steps_of_last_run(case) != steps:
            fail(f"deltaT {label} to endTime 60: {steps_of_last_run(case)} steps, expected {steps}")
        if times(case) != ["0", "30", "60"]:
            fail(f"deltaT {label} to endTime 60: time directories {times(case)}, expected 0 30 60")
        print(f"deltaT {label} to endTime 60: {steps} steps, times {' '.join(times(case))} "
              f"(the last recorded as {recorded(case, '60')[0]!r})")


def check_same_as_uninterrupted(full, restarted, how):
    """Every CSV of full's postProcessing equals restarted's (cmp), and every time of full is
    a time of restarted with the same fields.h5 datasets."""
    csvs = sorted(f for f in os.listdir(f"{full}/postProcessing") if f.endswith(".csv"))
    for name in csvs:
        if not filecmp.cmp(f"{full}/postProcessing/{name}",
                           f"{restarted}/postProcessing/{name}", shallow=False):
            fail(f"{how}: postProcessing/{name} differs from the uninterrupted run's")
    missing = sorted(set(times(full)) - set(times(restarted)), key=float)
    if missing:
        fail(f"{how}: the write times {missing} of the uninterrupted run are missing "
             f"(times {times(restarted)})")
    for t in times(full):
        with h5py.File(f"{full}/{t}/fields.h5", "r") as a, \
                h5py.File(f"{restarted}/{t}/fields.h5", "r") as b:
            for ds in a:
                if a[ds][()].tobytes() != b[ds][()].tobytes():
                    fail(f"{how}: {t}/fields.h5 dataset {ds} differs")
    extra = sorted(set(times(restarted)) - set(times(full)), key=float)
    print(f"{how}: {len(csvs)} CSVs byte-identical, all {len(times(full))} write times with "
          f"identical fields (and the stop's own time {' '.join(extra)})")


def check_restart_from_150_0025():
    control = "startTime = 149\ndeltaT = 0.0025\nendTime = 151\nwriteInterval = 0.5\n"
    full, stopped = f"{SCRATCH}/full_151", f"{SCRATCH}/stopped_150.0025"
    make_case(full, 8, control)
    make_case(stopped, 8, control)
    run(full)
    run(stopped, "--controlDict.endTime=150.0025")
    if times(stopped)[-1] != "150.002":
        fail(f"the stop at 150.0025 wrote {times(stopped)[-1]}, expected the name 150.002")
    t, step = recorded(stopped, "150.002")
    if step != 401 or abs(t - 150.0025) > 1e-9:
        fail(f"150.002 records time {t!r}, step {step}; expected 150.0025, step 401")
    run(stopped)
    check_same_as_uninterrupted(full, stopped, f"restart from 150.002 (recorded {t!r})")


def check_restart_from_sigterm():
    # writeInterval 1 from 149: the signal goes 0.7 of an interval after the write of 150, so
    # the stop lands between 150.5 and 151 and the restart must still write 151.
    n = {"lbm3d": 48, "pic3d": 16, "vortex3d": 12}[SOLVER]
    control = "startTime = 149\ndeltaT = 0.0025\nendTime = 152\nwriteInterval = 1\n"
    full, signalled = f"{SCRATCH}/full_152", f"{SCRATCH}/sigterm"
    make_case(full, n, control)
    make_case(signalled, n, control)
    start = time.monotonic()
    run(full)
    per_interval = (time.monotonic() - start) / 3
    log_path = f"{signalled}/log.{SOLVER}"
    with open(log_path, "w") as log:
        p = subprocess.Popen([f"{BIN}/{SOLVER}", "-case", signalled], stdout=log,
                             stderr=subprocess.STDOUT)
        deadline = time.monotonic() + 120
        while "Time = 150\n" not in open(log_path).read() and p.poll() is None:
            if time.monotonic() > deadline:
                p.kill()
                fail("no 'Time = 150' in the log within 120 s")
            time.sleep(0.01)
        time.sleep(0.7 * per_interval)
        p.send_signal(signal.SIGTERM)
        if p.wait(timeout=120) != 0:
            fail(f"SIGTERM: exit status {p.returncode}")
    stop = times(signalled)[-1]
    if "Stopped by signal" not in open(log_path).read() or float(stop) >= 152:
        fail(f"the signal did not stop the run (latest time {stop}); the run is too fast")
    run(signalled)
    check_same_as_uninterrupted(full, signalled,
                                f"restart from the SIGTERM time {stop} "
                                f"({'second' if float(stop) > 150.5 else 'first'} half of its interval)")


def check_max_co_ends_on_end_time():
    case = f"{SCRATCH}/maxCo"
    make_case(case, 8, "deltaT = 1\nmaxCo = 0.5\nendTime = 0.37\nwriteInterval = 0.1\n")
    with open(f"{case}/constant/physicalProperties", "w") as f:
        f.write("nu = 0.01\n")
    run(case)
    t, _ = recorded(case, times(case)[-1])
    if t != 0.37:
        fail(f"maxCo run to endTime 0.37 ended at {t!r}")
    writes = [recorded(case, d)[0] for d in times(case)[1:-1]]
    if writes != [0.1 * k for k in (1, 2, 3)]:
        fail(f"maxCo run wrote {writes}, expected 0.1, 0.2, 0.3 exactly")
    print(f"maxCo run: last time exactly {t!r}, writes {writes}")


def check_distinct_names():
    case = f"{SCRATCH}/names"
    make_case(case, 8, "deltaT = 0.0025\nendTime = 1.0025\nwriteInterval = 1\ntimePrecision = 3\n")
    run(case)
    if times(case) != ["0", "1", "1.002"]:
        fail(f"times {times(case)} at timePrecision 3, expected 0 1 1.002")
    t1, t2 = recorded(case, "1")[0], recorded(case, "1.002")[0]
    if not (abs(t1 - 1) < 1e-9 and abs(t2 - 1.0025) < 1e-9):
        fail(f"1 records {t1!r} and 1.002 records {t2!r}")
    if "Time = 1.002\n" not in open(f"{case}/log.{SOLVER}").read():
        fail("the log does not name the time 1.002")
    print(f"timePrecision 3: times 1 ({t1!r}) and 1.002 ({t2!r}) keep distinct names")


os.makedirs(SCRATCH, exist_ok=True)
if RANKS == 1:
    check_step_counts()
check_distinct_names()
check_restart_from_150_0025()
if RANKS == 1:
    check_restart_from_sigterm()
if SOLVER != "lbm3d":
    check_max_co_ends_on_end_time()
print(f"{SOLVER}: time keeping holds on {RANKS} rank{'s' if RANKS > 1 else ''}")
