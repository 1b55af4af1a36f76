#!/usr/bin/python3
"""Unwritable output: a clear one-line error, no partial time directory, earlier times intact.

- Injected write failure (FIELDKIT_FAIL_WRITE=k: the k-th write fails with ENOSPC), k = 1..12,
  for each solver: exit 1, one stderr line with "No space left on device", 0/ byte-identical,
  no hidden temporary left as a time, every time directory present complete and readable.
- A tiny tmpfs (64 KiB) as the case directory, and a read-only bind mount: the same, or SKIP
  with the reason when mounting is not permitted.
(Blow-ups, which also keep earlier times, are blowups.py.)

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
failures = []


def times(case):
    return sorted((d for d in os.listdir(case) if re.fullmatch(r"[0-9.eE+-]+", d)), key=float)


def digest(path):
    return {f: hashlib.sha256(open(f"{path}/{f}", "rb").read()).hexdigest()
            for f in sorted(os.listdir(path))}


def run(case, binary, args=(), env=None):
    p = subprocess.run([f"{BIN}/{binary}", "-case", case, *args], capture_output=True,
                       env={**os.environ, **(env or {})}, timeout=120)
    return p.returncode, p.stderr.decode("utf-8", "replace").splitlines()


def expect_clean_failure(label, case, rc, lines, pattern, zero_before):
    problems = []
    if rc != 1:
        problems.append(f"exit status {rc}")
    if len(lines) != 1 or not re.search(pattern, lines[0]):
        problems.append(f"stderr {lines!r} is not one line matching /{pattern}/")
    if digest(f"{case}/0") != zero_before:
        problems.append("0/ changed")
    for t in times(case):
        try:
            for name in os.listdir(f"{case}/{t}"):
                with h5py.File(f"{case}/{t}/{name}", "r") as f:
                    for ds in f:
                        if not np.all(np.isfinite(f[ds][()].astype(float))):
                            problems.append(f"time {t}: {name}:{ds} is not finite")
        except OSError as e:
            problems.append(f"time {t} is not readable: {e}")
    print(f"{'ok  ' if not problems else 'FAIL'} {label}: {lines[0] if lines else ''}")
    for p in problems:
        print(f"       - {p}")
        failures.append(label)


def fresh(solver, name, base_dirs):
    case = f"{SCRATCH}/{name}"
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(base_dirs[solver], case, ignore=shutil.ignore_patterns("0.*", "postProcessing"))
    return case


def main():
    os.makedirs(SCRATCH, exist_ok=True)
    base_dirs = {}
    for solver, make in BASES.items():
        base_dirs[solver] = f"{SCRATCH}/base_{solver}"
        shutil.rmtree(base_dirs[solver], ignore_errors=True)
        make(base_dirs[solver])
    ends = {"pic3d": ["--controlDict.endTime=0.3"], "lbm3d": ["--controlDict.endTime=0.15"],
            "vortex3d": ["--controlDict.endTime=0.3"]}

    for solver in BASES:
        for k in range(1, 13):
            case = fresh(solver, f"fail_{solver}_{k}", base_dirs)
            zero = digest(f"{case}/0")
            rc, lines = run(case, solver, ends[solver], {"FIELDKIT_FAIL_WRITE": str(k)})
            if rc == 0:
                continue  # fewer than k writes in this run
            expect_clean_failure(f"{solver} write {k} fails", case, rc, lines,
                                 r"No space left on device", zero)

    mount = f"{SCRATCH}/mnt"
    os.makedirs(mount, exist_ok=True)
    for solver in BASES:
        # A 64 KiB tmpfs holding the case: the first time directory does not fit.
        if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", mount],
                          capture_output=True).returncode != 0:
            print("SKIP tiny tmpfs: mount -t tmpfs is not permitted here")
            break
        try:
            case = f"{mount}/case"
            shutil.copytree(fresh(solver, f"tmpfs_{solver}", base_dirs), case)
            zero = digest(f"{case}/0")
            rc, lines = run(case, solver, ends[solver])
            expect_clean_failure(f"{solver} on a full 64 KiB tmpfs", case, rc, lines,
                                 r"(No space left on device|write)", zero)
        finally:
            subprocess.run(["umount", mount])
    for solver in BASES:
        # A read-only bind mount of a valid case: nothing can be written.
        case = fresh(solver, f"readonly_{solver}", base_dirs)
        if subprocess.run(["mount", "--bind", "-o", "ro", case, mount],
                          capture_output=True).returncode != 0:
            print("SKIP read-only mount: mount --bind is not permitted here")
            break
        try:
            zero = digest(f"{mount}/0")
            rc, lines = run(mount, solver, ends[solver])
            expect_clean_failure(f"{solver} on a read-only mount", mount, rc, lines,
                                 r"(Read-only file system|ermission)", zero)
        finally:
            subprocess.run(["umount", mount])

    print(f"{len(failures)} failures")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
