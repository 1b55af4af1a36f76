"""Errors under mpirun end every rank with one clear line (issue 8, tests/integration/mpi).

- Injected write failures (FIELDKIT_FAIL_WRITE=k, every k until the run no longer fails):
  rank 0 counts the writes, so k picks the same write as in the serial run. A collective write
  (a fields.h5 header or dataset, the commit of a time directory, and the XDMF index rank 0
  rewrites for all after it) fails on every rank together:
  exit status 1, exactly one "vortex3d: error" line with the serial run's text, no MPI_Abort.
  A write of rank 0 alone (a diagnostics CSV row) ends the job through MPI_Abort with one line
  naming rank 0 and the serial text. Either way the case holds the serial run's time directories,
  complete, and no temporary.
- A blow-up that every rank detects at the same step (vortex3d covector, a random field at a
  fixed deltaT, as in tests/integration/reliability/blowups.py): exit 1, one line naming the
  step and the cause, no MPI_Abort, the serial run's last good time kept.
Args: mpiexec. Env: FIELDKIT_BIN, FIELDKIT_SCRATCH.
"""
import os
import re
import shutil
import subprocess
import sys

BIN = os.environ["FIELDKIT_BIN"]
SCRATCH = os.environ["FIELDKIT_SCRATCH"]
MPIEXEC = sys.argv[1]
failures = []
TWO_PI = 6.283185307179586


def write(case, rel, text):
    os.makedirs(os.path.dirname(f"{case}/{rel}"), exist_ok=True)
    with open(f"{case}/{rel}", "w") as f:
        f.write(text)


def make_case(case, control, vortex3dDict, initial, mesh="cells = 16 16 15\nlength = 8 8 7.5\n"):
    shutil.rmtree(case, ignore_errors=True)
    write(case, "system/controlDict", "application = vortex3d\nfftwPlanner = estimate\n" + control)
    write(case, "system/meshDict", mesh)
    write(case, "constant/physicalProperties", "nu = 0.001\n")
    write(case, "system/vortex3dDict", vortex3dDict)
    write(case, "system/setFieldsDict", initial)
    subprocess.run([f"{BIN}/setFields", "-case", case], check=True, stdout=subprocess.DEVNULL)


def times(case):
    return sorted((d for d in os.listdir(case) if re.fullmatch(r"[0-9.eE+-]+", d)), key=float)


def leftovers(case):
    return [d for d in os.listdir(case) if d.startswith(".")]


def run(case, ranks, env=None):
    """Runs vortex3d serially (ranks = 0) or under mpirun; (status, error lines, all stderr)."""
    command = [f"{BIN}/vortex3d", "-case", case]
    if ranks:
        command = [MPIEXEC, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks),
                   "--bind-to", "none", "-x", "OMP_NUM_THREADS=1", *command, "-parallel"]
    p = subprocess.run(command, capture_output=True, timeout=120,
                       env={**os.environ, "OMP_NUM_THREADS": "1", **(env or {})})
    err = p.stderr.decode("utf-8", "replace")
    lines = [l for l in err.splitlines() if l.startswith("vortex3d: error")]
    # The case directory and the pid in a temporary's name differ between the two runs.
    lines = [re.sub(r"\.tmp\.\d+", ".tmp.PID", l.replace(case, "CASE")) for l in lines]
    lines = [l.replace(os.path.basename(case), "NAME") for l in lines]  # the <case>.xmf index
    return p.returncode, lines, err


def check(label, ok, detail=""):
    print(f"{'ok  ' if ok else 'FAIL'} {label}{': ' + detail if detail else ''}")
    if not ok:
        failures.append(label)


def write_failures():
    ring = ("[initial]\ntype = vortexRing\n[ring.main]\nradius = 1.5\ndelta = 0.5\n"
            "circulation = 8\ncentre = 4 4 3.5\naxis = 0 0 1\n")
    base = f"{SCRATCH}/base"
    make_case(base, "endTime = 0.2\ndeltaT = 1\nmaxCo = 0.5\nwriteInterval = 0.1\n",
              "method = covector\ndiagnosticsInterval = 1\n", ring)
    # Every k serially (fast); under mpirun the first write of each run of equal messages and
    # the last of each fields.h5 (its attributes), and one of rank 0's own writes (each of
    # those waits agreementSeconds before MPI_Abort).
    serial = {}
    for k in range(1, 80):
        case = f"{SCRATCH}/fail{k}_np0"
        shutil.rmtree(case, ignore_errors=True)
        shutil.copytree(base, case)
        rc, lines, _ = run(case, 0, {"FIELDKIT_FAIL_WRITE": str(k)})
        if rc == 0:
            break
        check(f"write {k} serially: one line", rc == 1 and len(lines) == 1, f"{lines}")
        serial[k] = (lines[0] if lines else "", times(case))
    check("the serial run ends without failure once k exceeds its writes", 1 < k < 79, f"k = {k}")
    rank0 = lambda m: "diagnostics.csv" in m
    chosen = [k for k in serial if k - 1 not in serial or serial[k - 1][0] != serial[k][0]
              or k + 1 not in serial or serial[k + 1][0] != serial[k][0]]
    chosen = [k for k in chosen if not rank0(serial[k][0])] + \
        [next(k for k in serial if rank0(serial[k][0]) and "tmp" not in serial[k][0])]
    for k in chosen:
        message, serial_times = serial[k]
        case = f"{SCRATCH}/fail{k}_np2"
        shutil.rmtree(case, ignore_errors=True)
        shutil.copytree(base, case)
        rc, lines, err = run(case, 2, {"FIELDKIT_FAIL_WRITE": str(k)})
        clean = times(case) == serial_times and not leftovers(case)
        label = f"write {k} ({message}) on 2 ranks"
        if rank0(message):
            expected = message.replace("vortex3d: error:", "vortex3d: error on rank 0:")
            check(label + ": MPI_Abort with rank 0's one line",
                  rc != 0 and lines == [expected] and clean, f"status {rc}, {lines}")
        else:
            check(label + ": every rank stops, one line, the serial times",
                  rc == 1 and lines == [message] and "MPI_ABORT" not in err and clean,
                  f"status {rc}, {lines}, times {times(case)} vs {serial_times}")
    kinds = {re.sub(r".*(fields.h5|xmf|csv).*", r"\1", serial[k][0]) for k in chosen}
    check("fields.h5, commits, the XDMF index and a CSV row all exercised",
          len(chosen) >= 6 and {"fields.h5", "xmf", "csv"} <= kinds, f"writes {chosen}")


def blowup():
    cases = {}
    for ranks in (0, 2):
        cases[ranks] = f"{SCRATCH}/blowup_np{ranks}"
        make_case(cases[ranks], "endTime = 30\ndeltaT = 0.31\nwriteInterval = 1\n",
                  "method = covector\nlagrangianCfl = 2.5\n",
                  "[initial]\ntype = randomSolenoidal\nk0 = 3\n",
                  f"cells = 8 8 8\nlength = {TWO_PI} {TWO_PI} {TWO_PI}\n")
    rc0, lines0, _ = run(cases[0], 0)
    rc, lines, err = run(cases[2], 2)
    check("blow-up serially: one line naming the step", rc0 == 1 and len(lines0) == 1 and
          re.search(r"step \d+.*time step", lines0[0]) is not None, f"{lines0}")
    check("blow-up on 2 ranks: the serial line once, exit 1, no MPI_Abort",
          rc == 1 and lines == lines0 and "MPI_ABORT" not in err, f"status {rc}, {lines}")
    check("blow-up on 2 ranks keeps the serial run's times, no temporary",
          times(cases[2]) == times(cases[0]) and not leftovers(cases[2]),
          f"{times(cases[2])} vs {times(cases[0])}")


os.makedirs(SCRATCH, exist_ok=True)
write_failures()
blowup()
sys.exit(1 if failures else 0)
